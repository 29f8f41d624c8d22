// The pipeline's fast checks (skin/meshverify.h) against the reference checks of
// skin/meshchecks.h: the same verdicts and the same crossing pairs, on skins of random creatures
// and on the same skins damaged on purpose (moved vertices, missing, flipped, doubled and
// degenerate faces, pinched vertices). NEREID_MESHVERIFY_SEEDS sets the number of creatures (6).

#include "skin/buildskin.h"
#include "skin/meshchecks.h"
#include "skin/meshverify.h"

#include "tests/skin/creatures.h"

#include <QtTest>

#include <algorithm>
#include <numbers>
#include <random>

using namespace nereid;
using Vec = Eigen::Vector3d;

#if defined(__SANITIZE_THREAD__)
// QtTest's watchdog thread synchronises inside the uninstrumented libQt6Core, which
// ThreadSanitizer cannot see; these reports involve no code of ours (as in tst_skinscheduler).
extern "C" const char *__tsan_default_suppressions()
{
    return "race:QWaitCondition::~QWaitCondition\nrace:QTest::qRun\n";
}
#endif

namespace {

struct Arrays
{
    std::vector<Vec> points;
    std::vector<SkinFace> faces;
};

Arrays skinOf(int seed)
{
    const auto shape = testing::CreatureShape(seed % 4);
    const auto in = testing::evaluate(
        testing::randomCreature(std::uint64_t(5000 + seed), shape, 4 + seed % 7));
    Arrays a;
    if (!in)
        return a;
    SkinOptions options;
    options.resolution = 0.7;
    const SkinMesh m = buildSkin(*in, options);
    meshArrays(m.mesh, &a.points, &a.faces);
    return a;
}

std::vector<std::pair<int, int>> referencePairs(const Arrays &a)
{
    std::vector<std::pair<int, int>> pairs;
    countSelfIntersections(a.points, a.faces, 1000000, &pairs);
    for (auto &[i, j] : pairs)
        if (i > j)
            std::swap(i, j);
    std::sort(pairs.begin(), pairs.end());
    return pairs;
}

enum class Damage { None, Jitter, DropFace, FlipFace, DoubleFace, Degenerate, Pinch, Shrink };

void damage(Arrays &a, Damage kind, std::mt19937_64 &rng)
{
    if (a.faces.empty())
        return;
    std::uniform_int_distribution<size_t> anyFace(0, a.faces.size() - 1);
    std::uniform_int_distribution<size_t> anyVertex(0, a.points.size() - 1);
    switch (kind) {
    case Damage::None:
        break;
    case Damage::Jitter: {
        // Move a tenth of the vertices by a few edge lengths: faces cross.
        const SkinFace &f = a.faces[anyFace(rng)];
        const double edge = (a.points[size_t(f[0])] - a.points[size_t(f[1])]).norm();
        std::normal_distribution<double> offset(0, 3 * edge);
        for (size_t k = 0; k < a.points.size() / 10 + 1; ++k)
            a.points[anyVertex(rng)] += Vec(offset(rng), offset(rng), offset(rng));
        break;
    }
    case Damage::DropFace:
        a.faces.erase(a.faces.begin() + long(anyFace(rng)));
        break;
    case Damage::FlipFace: {
        SkinFace &f = a.faces[anyFace(rng)];
        std::swap(f[1], f[2]);
        break;
    }
    case Damage::DoubleFace:
        a.faces.push_back(a.faces[anyFace(rng)]);
        break;
    case Damage::Degenerate: {
        SkinFace &f = a.faces[anyFace(rng)];
        f[2] = f[0];
        break;
    }
    case Damage::Pinch: {
        // Two vertices far apart in index merged into one: two fans at one vertex.
        const int keep = int(anyVertex(rng));
        const int drop = int(anyVertex(rng));
        for (auto &f : a.faces)
            for (int &v : f)
                if (v == drop)
                    v = keep;
        break;
    }
    case Damage::Shrink:
        // Snap every seventh vertex's height to a coarse grid: faces meet at flat, near-coplanar
        // contacts.
        for (size_t k = 0; k < a.points.size(); k += 7)
            a.points[k].z() = std::round(a.points[k].z() * 4) / 4;
        break;
    }
}

} // namespace

class TestMeshVerify : public QObject
{
    Q_OBJECT

private slots:
    void handmade();
    void woundFans_data();
    void woundFans();
    void agreesWithReference_data();
    void agreesWithReference();
};

void TestMeshVerify::handmade()
{
    const std::vector<Vec> p
        = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0.2, 0.2, -0.5}, {0.3, 0.2, 0.5}};
    const std::vector<SkinFace> tetra = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}};
    QVERIFY(isClosedManifold(p.size(), tetra));
    QVERIFY(verifyWatertight(p, tetra));
    QVERIFY(findSelfIntersections(p, tetra).empty());
    // Points 4 and 5 are in no face: not a fault of the manifold, but counted.
    QVERIFY(checkTopology(p.size(), tetra).isClosedManifold());
    QCOMPARE(checkTopology(p.size(), tetra).isolatedVertices, 2);
    QCOMPARE(checkTopology(4, tetra).isolatedVertices, 0);
    std::vector<SkinFace> inverted = tetra;
    for (auto &f : inverted)
        std::swap(f[1], f[2]);
    QVERIFY(isClosedManifold(p.size(), inverted));
    QVERIFY(!verifyWatertight(p, inverted));
    std::vector<SkinFace> open(tetra.begin(), tetra.end() - 1);
    QVERIFY(!isClosedManifold(p.size(), open));
    QVERIFY(!verifyWatertight(p, open));
    // A flat doubled triangle beside the tetrahedron: every edge has its twin, every vertex one
    // fan, yet it encloses nothing (the skin once carried such a piece).
    std::vector<SkinFace> doubled = tetra;
    doubled.push_back({4, 5, 1});
    doubled.push_back({4, 1, 5});
    QVERIFY(!isClosedManifold(p.size(), doubled));
    QVERIFY(!checkTopology(p.size(), doubled).isClosedManifold());
    // Vertices 4 and 5 (1 is in the tetrahedron's faces too).
    QCOMPARE(checkTopology(p.size(), doubled).twoFaceVertices, 2);
    QVERIFY(!verifyWatertight(p, doubled));
    // A face through the bottom of the tetrahedron (vertex 4 below it, 5 inside).
    std::vector<SkinFace> crossing = tetra;
    crossing.push_back({4, 5, 3});
    const auto pairs = findSelfIntersections(p, crossing);
    QCOMPARE(pairs.size(), size_t(1));
    QCOMPARE(pairs.front(), std::make_pair(0, 4));
    QVERIFY(findSelfIntersections(p, crossing, 0).empty());

    // A needle (two vertices 1e-8 apart, from a split pinch) against a face whose edge it
    // nearly repeats: the reference predicate reports a crossing, decided by rounding; the fast
    // scan must report the same, not skip the pair by a plane test.
    const std::vector<Vec> q = {{-1.6952998821386727, 0.2988028727700513, -1.5127587639954652},
                                {-1.7988832288178003, 0.15540317626874858, -1.4127892307181065},
                                {-1.6952998876068275, 0.29880287061704713, -1.5127587581427264},
                                {-1.7988832251851514, 0.15540317766486136, -1.4127892342559036},
                                {-1.6952998807802628, 0.29880287330694405, -1.5127587654515655},
                                {-1.6229939293620079, 0.39079588751277156, -1.6609611196121912}};
    const std::vector<SkinFace> needle = {{0, 1, 2}, {3, 4, 5}};
    QCOMPARE(findSelfIntersections(q, needle).size(), size_t(countSelfIntersections(q, needle)));
}

// A bipyramid over a ring of n points taken `step` points round at a time: with step 1 a closed,
// embedded surface; with more, the fans of both apexes wind round them several times, every
// face turned the same way, and faces meeting only at an apex cross. The fast scan must see it
// as the reference does (it passes over pairs of faces at a vertex whose fan it finds embedded).
void TestMeshVerify::woundFans_data()
{
    QTest::addColumn<int>("n");
    QTest::addColumn<int>("step");
    QTest::addColumn<bool>("crossing");
    QTest::newRow("pentagon") << 5 << 1 << false;
    QTest::newRow("pentagram") << 5 << 2 << true;
    QTest::newRow("heptagon") << 7 << 1 << false;
    QTest::newRow("heptagram 2") << 7 << 2 << true;
    QTest::newRow("heptagram 3") << 7 << 3 << true;
    QTest::newRow("octagram 3") << 8 << 3 << true;
    QTest::newRow("24-gon") << 24 << 1 << false;
    QTest::newRow("25-gon, step 2") << 25 << 2 << true;
}

void TestMeshVerify::woundFans()
{
    QFETCH(int, n);
    QFETCH(int, step);
    QFETCH(bool, crossing);
    std::vector<Vec> p = {{0, 0, 1}, {0, 0, -1}};
    for (int i = 0; i < n; ++i) {
        const double angle = 2 * std::numbers::pi * double((i * step) % n) / n;
        // Off the plane a little, unevenly, so that no two faces are coplanar.
        p.emplace_back(std::cos(angle), std::sin(angle), 0.05 * std::sin(3.0 * i + 1));
    }
    std::vector<SkinFace> faces;
    for (int i = 0; i < n; ++i) {
        const int a = 2 + i, b = 2 + (i + 1) % n;
        faces.push_back({0, a, b});
        faces.push_back({1, b, a});
    }
    QVERIFY(isClosedManifold(p.size(), faces));
    Arrays arrays{p, faces};
    std::vector<std::pair<int, int>> fast = findSelfIntersections(p, faces, 1000000);
    std::sort(fast.begin(), fast.end());
    const auto reference = referencePairs(arrays);
    QCOMPARE(fast, reference);
    QCOMPARE(!fast.empty(), crossing);
}

void TestMeshVerify::agreesWithReference_data()
{
    QTest::addColumn<int>("seed");
    QTest::addColumn<int>("damage");
    const char *names[]
        = {"none", "jitter", "drop", "flip", "double", "degenerate", "pinch", "shrink"};
    const int seeds = qEnvironmentVariableIsSet("NEREID_MESHVERIFY_SEEDS")
                          ? qEnvironmentVariableIntValue("NEREID_MESHVERIFY_SEEDS")
                          : 6;
    for (int seed = 0; seed < seeds; ++seed)
        for (int d = 0; d < 8; ++d)
            QTest::addRow("seed %d %s", seed, names[d]) << seed << d;
}

void TestMeshVerify::agreesWithReference()
{
    QFETCH(int, seed);
    QFETCH(int, damage);
    static std::map<int, Arrays> skins;
    if (!skins.count(seed))
        skins[seed] = skinOf(seed);
    Arrays a = skins[seed];
    QVERIFY(!a.faces.empty());
    std::mt19937_64 rng(std::uint64_t(seed * 31 + damage));
    ::damage(a, Damage(damage), rng);

    QCOMPARE(isClosedManifold(a.points.size(), a.faces),
             checkTopology(a.points.size(), a.faces).isClosedManifold());
    for (bool intersections : {false, true})
        QCOMPARE(verifyWatertight(a.points, a.faces, intersections),
                 isWatertight(a.points, a.faces, intersections));
    auto fast = findSelfIntersections(a.points, a.faces);
    std::sort(fast.begin(), fast.end());
    const auto reference = referencePairs(a);
    QCOMPARE(fast.size(), reference.size());
    QVERIFY(fast == reference);
    if (Damage(damage) == Damage::Jitter)
        QVERIFY(!reference.empty()); // the damage is real
    QCOMPARE(findSelfIntersections(a.points, a.faces, 1).size(),
             std::min<size_t>(1, reference.size()));
}

QTEST_GUILESS_MAIN(TestMeshVerify)
#include "tst_meshverify.moc"
