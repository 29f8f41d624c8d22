// closeHoles() on a unit sphere with a cap cut out, whose answer is known: the hole closes into a
// watertight sphere again. With a point placer (onto the sphere) a big cap fills with faces of
// the boundary's size lying on the sphere, where ear clipping alone (no placer) spans the hole
// with long flat faces; small holes close by ear clipping either way. (A whole hemisphere is
// beyond it: along a flat boundary every corner's bisector points into the sphere, and the fill
// is ear clipping's. Turning to the surface's tangent there cost meshes on the property test.)
// It reports the hole's rim. A band of triangle-shaped holes whose corners on one ring are
// pinched (each has its own faces and one of the band's) closes into the sphere again, hole by
// hole. removeStrayPieces() drops a piece that holds no ball's centre and keeps one round a ball
// and the largest. crossingsOf() over a list of faces finds the crossings of those.

#include "skin/holeclosing.h"
#include "skin/meshchecks.h"
#include "skin/meshverify.h"

#include "tests/skin/testmeshes.h"

#include <QtTest>

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>
#include <random>
#include <set>

using namespace nereid;
using Vec = Eigen::Vector3d;

Q_DECLARE_METATYPE(Eigen::Vector3d)

namespace {

using testing::TestMesh;

enum FaceOrder { BandFirst, BandLast, Shuffled };

// The unit sphere of testing::uvSphere() with the faces whose centre lies above polar angle
// `capAngle` (radians) from the north pole removed.
TestMesh sphereWithCapCut(int rings, int segments, double capAngle)
{
    TestMesh m = testing::uvSphere(rings, segments);
    const double zCut = std::cos(capAngle);
    std::erase_if(m.faces, [&](const SkinFace &f) {
        const Vec centre
            = (m.points[size_t(f[0])] + m.points[size_t(f[1])] + m.points[size_t(f[2])]) / 3;
        return centre.normalized().z() >= zCut;
    });
    return m;
}

double longestEdge(const std::vector<Vec> &p, const std::vector<SkinFace> &faces, size_t first)
{
    double longest = 0;
    for (size_t f = first; f < faces.size(); ++f)
        for (int k = 0; k < 3; ++k)
            longest = std::max(
                longest,
                (p[size_t(faces[f][size_t(k)])] - p[size_t(faces[f][size_t((k + 1) % 3)])]).norm());
    return longest;
}

// How far the centres of faces `first`.. lie off the unit sphere, at most.
double offSphere(const std::vector<Vec> &p, const std::vector<SkinFace> &faces, size_t first)
{
    double worst = 0;
    for (size_t f = first; f < faces.size(); ++f) {
        const Vec c
            = (p[size_t(faces[f][0])] + p[size_t(faces[f][1])] + p[size_t(faces[f][2])]) / 3;
        worst = std::max(worst, std::abs(c.norm() - 1));
    }
    return worst;
}

} // namespace

class TestHoleClosing : public QObject
{
    Q_OBJECT

private slots:
    void capHole_data();
    void capHole();
    void bandOfTriangleHoles_data();
    void bandOfTriangleHoles();
    void strayPieces_data();
    void strayPieces();
    void crossingsOfListedFaces();
};

void TestHoleClosing::capHole_data()
{
    QTest::addColumn<double>("capDegrees");
    QTest::addColumn<bool>("bigHole"); // its ear-clipped fill would span it with long faces
    QTest::newRow("small cap") << 12.0 << false;
    QTest::newRow("cap of 40 degrees") << 40.0 << true;
    QTest::newRow("cap of 70 degrees") << 70.0 << true;
    QTest::newRow("cap of 80 degrees") << 80.0 << true;
}

void TestHoleClosing::capHole()
{
    QFETCH(double, capDegrees);
    QFETCH(bool, bigHole);
    const TestMesh cut = sphereWithCapCut(24, 48, capDegrees * std::numbers::pi / 180);
    QVERIFY(checkTopology(cut.points.size(), cut.faces).boundaryEdges > 0);
    // The loop's mean edge, from the cut mesh's boundary (each boundary edge lacks its twin).
    double boundaryLength = 0;
    int boundaryEdges = 0;
    std::set<std::pair<int, int>> directed;
    for (const SkinFace &f : cut.faces)
        for (int k = 0; k < 3; ++k)
            directed.emplace(f[size_t(k)], f[size_t((k + 1) % 3)]);
    for (const auto &[a, b] : directed)
        if (!directed.count({b, a})) {
            boundaryLength += (cut.points[size_t(a)] - cut.points[size_t(b)]).norm();
            ++boundaryEdges;
        }
    const double meanEdge = boundaryLength / boundaryEdges;

    const auto normalsOf = [](const std::vector<Vec> &p) {
        std::vector<Vec> n;
        for (const Vec &x : p)
            n.push_back(x.normalized());
        return n;
    };
    const auto onSphere = [](const Vec &a, const Vec &b, const Vec &c) {
        return std::abs(((a + b + c) / 3).norm() - 1) < 0.04;
    };

    // Ear clipping alone.
    TestMesh clipped = cut;
    const std::vector<Vec> clippedNormals = normalsOf(clipped.points);
    const HoleStats earStats
        = closeHoles(clipped.points, clipped.faces, 8, &clippedNormals, onSphere);
    QCOMPARE(earStats.unclosed, 0);
    QVERIFY(isWatertight(clipped.points, clipped.faces));
    QCOMPARE(clipped.points.size(), cut.points.size());

    // With new points placed on the sphere.
    TestMesh advanced = cut;
    const std::vector<Vec> advancedNormals = normalsOf(advanced.points);
    const auto toSphere = [](const Vec &x) { return Vec(x.normalized()); };
    const HoleStats stats
        = closeHoles(advanced.points, advanced.faces, 8, &advancedNormals, onSphere, toSphere);
    QCOMPARE(stats.unclosed, 0);
    QCOMPARE(stats.removedPieces, 0);
    QVERIFY(isWatertight(advanced.points, advanced.faces));
    // The rims it reports are the hole's boundary.
    std::set<int> boundary;
    for (const auto &[a, b] : directed)
        if (!directed.count({b, a}))
            boundary.insert({a, b});
    QCOMPARE(std::set<int>(stats.rims.begin(), stats.rims.end()), boundary);
    for (size_t v = cut.points.size(); v < advanced.points.size(); ++v)
        QVERIFY(std::abs(advanced.points[v].norm() - 1) < 1e-12);

    const double earLongest = longestEdge(clipped.points, clipped.faces, cut.faces.size());
    const double longest = longestEdge(advanced.points, advanced.faces, cut.faces.size());
    const double earOff = offSphere(clipped.points, clipped.faces, cut.faces.size());
    const double off = offSphere(advanced.points, advanced.faces, cut.faces.size());
    qInfo("cap %.0f deg: %d boundary edges (mean %.3f); ear clipping: longest edge %.3f, %.3f off "
          "the sphere; advancing: %zu points added, longest edge %.3f, %.3f off",
          capDegrees,
          boundaryEdges,
          meanEdge,
          earLongest,
          earOff,
          advanced.points.size() - cut.points.size(),
          longest,
          off);
    if (bigHole) {
        // Ear clipping spans the hole; the advancing fill keeps to the boundary's scale and to
        // the sphere.
        QVERIFY(earLongest > 4 * meanEdge);
        QVERIFY(advanced.points.size() > cut.points.size());
        QVERIFY2(longest < 0.6 * earLongest, qPrintable(QString::number(longest)));
        QVERIFY2(off < 0.5 * earOff, qPrintable(QString::number(off)));
    } else {
        QVERIFY(earLongest <= 2.5 * meanEdge);
        QCOMPARE(advanced.faces, clipped.faces);
    }
}

void TestHoleClosing::bandOfTriangleHoles_data()
{
    QTest::addColumn<int>("segments");
    QTest::addColumn<int>("ring"); // the band lies between this ring and the next
    // The order of the faces: the walk's choice at a pinched corner used to follow it. The
    // band's faces first or last (where that choice went wrong at every corner), or shuffled.
    QTest::addColumn<int>("order");
    QTest::addColumn<unsigned>("seed"); // of the shuffle
    const struct
    {
        const char *name;
        int segments, ring;
    } bands[] = {{"11 segments by the pole", 11, 2},
                 {"11 segments at the equator", 11, 6},
                 {"8 segments", 8, 5},
                 {"24 segments", 24, 8}};
    for (const auto &band : bands) {
        QTest::addRow("%s, band first", band.name)
            << band.segments << band.ring << int(BandFirst) << 0u;
        QTest::addRow("%s, band last", band.name)
            << band.segments << band.ring << int(BandLast) << 0u;
        for (unsigned seed = 1; seed <= 3; ++seed)
            QTest::addRow("%s, shuffle %u", band.name, seed)
                << band.segments << band.ring << int(Shuffled) << seed;
    }
}

// Where pivoting left every other triangle of a band round a thin tentacle, each corner on the
// upper ring has two fans: its own faces above and one triangle of the band. A walk along the
// holes that went on along the ring there filled a cap across the tube and another below it,
// cutting the tube off; each hole is a triangle, and filling those gives the sphere back.
void TestHoleClosing::bandOfTriangleHoles()
{
    QFETCH(int, segments);
    QFETCH(int, ring);
    QFETCH(int, order);
    QFETCH(unsigned, seed);
    const int rings = 12;
    const TestMesh sphere = testing::uvSphere(rings, segments);
    const auto at = [&](int r, int s) { return 1 + (r - 1) * segments + (s % segments); };
    // A face as its corners from the smallest on, so a face and its fill compare equal.
    const auto canonical = [](SkinFace f) {
        std::rotate(f.begin(), std::min_element(f.begin(), f.end()), f.end());
        return f;
    };
    std::set<SkinFace> removed;
    for (int s = 0; s < segments; ++s)
        removed.insert(canonical({at(ring, s), at(ring + 1, s + 1), at(ring, s + 1)}));
    TestMesh cut = sphere;
    std::erase_if(cut.faces, [&](const SkinFace &f) { return removed.count(canonical(f)) > 0; });
    const auto inBand = [&](const SkinFace &f) {
        return std::all_of(
            f.begin(), f.end(), [&](int v) { return v >= at(ring, 0) && v < at(ring + 2, 0); });
    };
    if (order == BandFirst)
        std::stable_partition(cut.faces.begin(), cut.faces.end(), inBand);
    else if (order == BandLast)
        std::stable_partition(cut.faces.begin(), cut.faces.end(), std::not_fn(inBand));
    else {
        std::mt19937 random(seed);
        std::shuffle(cut.faces.begin(), cut.faces.end(), random);
    }
    QCOMPARE(cut.faces.size(), sphere.faces.size() - size_t(segments));
    QCOMPARE(checkTopology(cut.points.size(), cut.faces).nonManifoldVertices, segments);

    std::vector<Vec> normals;
    for (const Vec &x : cut.points)
        normals.push_back(x.normalized());
    const auto onSphere = [](const Vec &a, const Vec &b, const Vec &c) {
        return std::abs(((a + b + c) / 3).norm() - 1) < 0.04;
    };
    const auto toSphere = [](const Vec &x) { return Vec(x.normalized()); };
    const size_t before = cut.faces.size();
    const HoleStats stats = closeHoles(cut.points, cut.faces, 8, &normals, onSphere, toSphere);
    QCOMPARE(stats.loops, segments);
    QCOMPARE(stats.unclosed, 0);
    QCOMPARE(stats.fans, 0);
    QCOMPARE(cut.points.size(), sphere.points.size());
    std::set<SkinFace> filled;
    for (size_t f = before; f < cut.faces.size(); ++f)
        filled.insert(canonical(cut.faces[f]));
    QCOMPARE(filled, removed);
    QVERIFY(isWatertight(cut.points, cut.faces));
    QCOMPARE(checkTopology(cut.points.size(), cut.faces).components, 1);
}

void TestHoleClosing::strayPieces_data()
{
    QTest::addColumn<Vec>("centre"); // of the small sphere beside the unit sphere
    QTest::addColumn<double>("radius");
    QTest::addColumn<bool>("inverted");
    QTest::addColumn<bool>("withBall"); // a ball's centre is given at the small sphere's
    QTest::addColumn<bool>("removed");
    QTest::newRow("bubble inside") << Vec(0, 0.8, 0) << 0.05 << true << false << true;
    QTest::newRow("bubble straddling the surface")
        << Vec(0.7, 0, 0) << 0.1 << true << false << true;
    QTest::newRow("blob outside") << Vec(0, 1.05, 0) << 0.05 << false << false << true;
    QTest::newRow("a big piece without a ball") << Vec(2.5, 0, 0) << 0.8 << false << false << true;
    QTest::newRow("a second ball") << Vec(2, 0, 0) << 0.3 << false << true << false;
    QTest::newRow("a tiny second ball") << Vec(2, 0, 0) << 0.01 << false << true << false;
    // Inside out, it holds the centre -1 times.
    QTest::newRow("a second ball inside out") << Vec(2, 0, 0) << 0.3 << true << true << true;
}

// A piece that holds no ball's centre goes, whatever its size and either way out; a piece
// round a ball stays, and so does the largest (the unit sphere round the first ball), unchanged.
void TestHoleClosing::strayPieces()
{
    QFETCH(Vec, centre);
    QFETCH(double, radius);
    QFETCH(bool, inverted);
    QFETCH(bool, withBall);
    QFETCH(bool, removed);
    TestMesh m = testing::uvSphere(12, 24);
    const TestMesh small = testing::uvSphere(6, 12);
    const size_t outer = m.faces.size();
    const int offset = testing::appendMesh(m, small, centre, radius, inverted);
    std::vector<Vec> balls{Vec(0, 0, 0), Vec(-0.5, 0.2, 0.1)};
    if (withBall)
        balls.push_back(centre);
    const size_t before = m.faces.size();
    std::vector<int> leftOut;
    QCOMPARE(removeStrayPieces(m.points, m.faces, balls, &leftOut), removed ? 1 : 0);
    QCOMPARE(m.faces.size(), removed ? outer : before);
    QCOMPARE(leftOut.size(), removed ? small.points.size() : size_t(0));
    for (int v : leftOut)
        QVERIFY(v >= offset);
    const TestMesh sphere = testing::uvSphere(12, 24);
    QVERIFY(std::equal(sphere.faces.begin(), sphere.faces.end(), m.faces.begin()));
}

// Two spheres through each other: every pair of crossing faces has a face of the second, so
// listing its faces finds every pair the full search finds, and listing none, or only its faces
// far from the first sphere, finds none.
void TestHoleClosing::crossingsOfListedFaces()
{
    TestMesh both = testing::uvSphere(12, 24);
    const size_t firstOfSecond = both.faces.size();
    testing::appendMesh(both, testing::uvSphere(12, 24), Vec(1.2, 0, 0));
    std::vector<int> all, far;
    for (size_t f = firstOfSecond; f < both.faces.size(); ++f) {
        all.push_back(int(f));
        const SkinFace &t = both.faces[f];
        const double x
            = (both.points[size_t(t[0])] + both.points[size_t(t[1])] + both.points[size_t(t[2])])
                  .x()
              / 3;
        if (x > 1.6)
            far.push_back(int(f));
    }
    const auto full = findSelfIntersections(both.points, both.faces, 100000);
    QVERIFY(!full.empty());
    const auto listed = crossingsOf(both.points, both.faces, all);
    std::set<std::pair<int, int>> found;
    for (const auto &[f, g] : listed) {
        QVERIFY(size_t(f) >= firstOfSecond); // the listed face first
        found.insert({std::min(f, g), std::max(f, g)});
    }
    for (const auto &pair : full)
        QVERIFY(found.count(pair));
    QCOMPARE(found.size(), full.size());
    QVERIFY(crossingsOf(both.points, both.faces, far).empty());
    QVERIFY(crossingsOf(both.points, both.faces, std::vector<int>{}).empty());
}

QTEST_APPLESS_MAIN(TestHoleClosing)
#include "tst_holeclosing.moc"
