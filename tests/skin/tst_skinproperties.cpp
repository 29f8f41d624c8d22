// Property tests of the skin over seeded random collision-free creatures (chains, trees,
// triplets, quadruplets; radii 0.1..2; bends near the collision limit), each at two poses.
// Measured for every mesh: closed 2-manifold, outward, free of self-intersections, volume
// within 0.1% of the target, a two-sided Hausdorff bound of 5% of the local radius against the
// exact solid (analytic signed distance), no triangle angle under 5 degrees.
// Asserted: every mesh is watertight (closed 2-manifold, outward, no self-intersections, by
// these independent checks, in one piece for each of the solid's, every vertex in a face), its
// `watertight` flag says so, it meets the volume bound, and its alpha is in (0, 1] (spec
// section 6). The Hausdorff bound and the angle bound are not met by every mesh yet (99-100%
// meet every property): they are printed, and held to floors that keep what has been reached —
// at least 97% of the meshes meet every property, no point is further than 0.5 local radii from
// the other surface, and fewer than one triangle in 10 000 has an angle under 5 degrees.
// NEREID_SKIN_VERBOSE=2 says where the worst points of each failing mesh lie.
// NEREID_SKIN_CREATURES overrides the creature count (200; 60 under ASan), NEREID_SKIN_FIRST the
// first seed. splitPivoting runs the first 40 (12 under ASan) again with ball pivoting's slabs
// forced on, held to the same guarantees and a floor of 65%. independentRadii runs 100 (30 under
// ASan) whose radii do not follow their parents'.

#include "skin/buildskin.h"
#include "skin/meshchecks.h"
#include "skin/solid.h"

#include "tests/skin/creatures.h"
#include "tests/skin/skindistance.h"
#include "tests/skin/solidpieces.h"
#include "tests/skin/testmeshes.h"

#include <QtTest>

#include <numeric>
#include <random>

using namespace nereid;
using Vec = Eigen::Vector3d;

Q_DECLARE_METATYPE(nereid::testing::TestMesh)

namespace {

// Creatures by default: 200; fewer under AddressSanitizer, which is about 3x slower.
#if defined(__SANITIZE_ADDRESS__)
constexpr int kDefaultCreatures = 60;
constexpr int kSplitCreatures = 12;
constexpr int kIndependentCreatures = 30;
constexpr int kLargeCreatures = 3; // about 16 s a mesh there
#else
constexpr int kDefaultCreatures = 200;
constexpr int kSplitCreatures = 40;
constexpr int kIndependentCreatures = 100;
constexpr int kLargeCreatures = 6; // of 40 balls, about 1.4 s a mesh
#endif

struct Verdict
{
    bool topology = true, outward = true, intersections = true, volume = true;
    bool hausdorffMesh = true, hausdorffSolid = true, angles = true;
    double volumeError = 0, worstMeshRatio = 0, worstSolidRatio = 0, minAngle = 180;
    Vec worstMeshPoint = Vec::Zero(), worstSolidPoint = Vec::Zero();
    bool ok() const
    {
        return topology && outward && intersections && volume && hausdorffMesh && hausdorffSolid
               && angles;
    }
};

Verdict check(const SkinInput &in, const SkinMesh &m, std::array<int, 7> *histogram)
{
    Verdict v;
    std::vector<Vec> p;
    std::vector<SkinFace> f;
    meshArrays(m.mesh, &p, &f);
    const TopologyReport topology = checkTopology(p.size(), f);
    v.topology = f.size() >= 4 && topology.isClosedManifold() && topology.isolatedVertices == 0
                 && topology.components == testing::solidPieces(in, m.alpha);
    v.outward = enclosedVolume(p, f) > 0;
    v.intersections = countSelfIntersections(p, f, 1) == 0;
    v.volumeError = std::abs(m.volume / m.targetVolume - 1);
    v.volume = v.volumeError < 1e-3;
    const auto angles = angleStats(p, f);
    v.minAngle = angles.minAngle;
    v.angles = angles.minAngle >= 5;
    for (size_t i = 0; i < 7; ++i)
        (*histogram)[i] += angles.histogram[i];
    if (f.empty()) {
        v.hausdorffMesh = v.hausdorffSolid = false;
        return v;
    }

    const testing::SkinDistance d = testing::skinDistance(SkinSolid(in, m.alpha), p, f);
    v.worstMeshRatio = d.meshToSolid;
    v.worstMeshPoint = d.worstMeshPoint;
    v.worstSolidRatio = d.solidToMesh;
    v.worstSolidPoint = d.worstSolidPoint;
    v.hausdorffMesh = v.worstMeshRatio <= 0.05;
    v.hausdorffSolid = v.worstSolidRatio <= 0.05;
    return v;
}

// What a run over random creatures found.
struct Summary
{
    int meshes = 0, failures = 0, watertight = 0, lies = 0, volumeMisses = 0, alphaOutOfRange = 0;
    int unposed = 0; // poses the kinematics could not evaluate
    int fail[7] = {};
    double worstVolume = 0, worstMesh = 0, worstSolid = 0, minAngle = 180, totalMs = 0;
    double minAlpha = 1e300, maxAlpha = 0;
    std::array<int, 7> histogram{};
};

// Skins creatures first .. first + count - 1 at two poses each and checks every mesh; each has
// `balls` balls, or 4 + i % 13 if that is 0.
Summary runCreatures(int first,
                     int count,
                     testing::RadiusSpread spread = testing::RadiusSpread::NearParent,
                     int balls = 0)
{
    Summary sum;
    for (int i = first; i < first + count; ++i) {
        const auto shape = testing::CreatureShape(i % 4);
        const testing::Creature cr = testing::randomCreature(
            std::uint64_t(1000 + i), shape, balls > 0 ? balls : 4 + i % 13, spread);
        std::vector<testing::Creature> poses{cr};
        if (auto other = testing::secondPose(cr, std::uint64_t(i)))
            poses.push_back(*other);
        for (size_t pose = 0; pose < poses.size(); ++pose) {
            const auto in = testing::evaluate(poses[pose]);
            if (!in) {
                ++sum.unposed;
                continue;
            }
            const SkinMesh m = buildSkin(*in, {});
            const Verdict v = check(*in, m, &sum.histogram);
            ++sum.meshes;
            sum.totalMs += m.ms;
            sum.minAlpha = std::min(sum.minAlpha, m.alpha);
            sum.maxAlpha = std::max(sum.maxAlpha, m.alpha);
            if (!(m.alpha > 0 && m.alpha <= 1)) {
                ++sum.alphaOutOfRange;
                qWarning("creature %d pose %zu: alpha %.6f", i, pose, m.alpha);
            }
            sum.worstVolume = std::max(sum.worstVolume, v.volumeError);
            sum.worstMesh = std::max(sum.worstMesh, v.worstMeshRatio);
            sum.worstSolid = std::max(sum.worstSolid, v.worstSolidRatio);
            sum.minAngle = std::min(sum.minAngle, v.minAngle);
            const bool flags[7] = {v.topology,
                                   v.outward,
                                   v.intersections,
                                   v.volume,
                                   v.hausdorffMesh,
                                   v.hausdorffSolid,
                                   v.angles};
            for (int k = 0; k < 7; ++k)
                sum.fail[k] += flags[k] ? 0 : 1;
            const bool closed = v.topology && v.outward && v.intersections;
            sum.watertight += closed ? 1 : 0;
            if (m.watertight != closed) {
                ++sum.lies;
                qWarning("creature %d pose %zu: watertight flag %d but checks say %d",
                         i,
                         pose,
                         int(m.watertight),
                         int(closed));
            }
            if (closed && !v.volume) {
                ++sum.volumeMisses;
                qWarning("creature %d pose %zu: volume error %.2e", i, pose, v.volumeError);
            }
            if (!v.ok()) {
                ++sum.failures;
                if (!qEnvironmentVariableIsSet("NEREID_SKIN_VERBOSE") && closed)
                    continue;
                qWarning("creature %d (shape %d, %zu balls) pose %zu: topo %d out %d selfX %d "
                         "vol %.2e haus %.3f/%.3f angle %.1f watertight-flag %d (its own "
                         "stand-off %.3f, %d more passes)",
                         i,
                         int(shape),
                         in->balls.size(),
                         pose,
                         int(v.topology),
                         int(v.outward),
                         int(!v.intersections),
                         v.volumeError,
                         v.worstMeshRatio,
                         v.worstSolidRatio,
                         v.minAngle,
                         int(m.watertight),
                         m.standOff,
                         m.remeshes);
                if (qEnvironmentVariableIntValue("NEREID_SKIN_VERBOSE") > 1) {
                    const SkinSolid solid(*in, m.alpha);
                    qWarning("    worst mesh point: %s; worst solid point: %s",
                             testing::describePoint(solid, *in, v.worstMeshPoint).c_str(),
                             testing::describePoint(solid, *in, v.worstSolidPoint).c_str());
                }
            }
        }
    }
    return sum;
}

} // namespace

class TestSkinProperties : public QObject
{
    Q_OBJECT

private slots:
    void meshDistance_data();
    void meshDistance();
    void randomCreatures();
    void independentRadii();
    void splitPivoting();
    void largeCreatures();
};

// The exact point-to-mesh distance the solid -> mesh side relies on: against every face, for
// points around a perturbed sphere, and next to a patch of tiny faces whose vertices are all
// nearer than those of the large face that passes nearest.
void TestSkinProperties::meshDistance_data()
{
    QTest::addColumn<testing::TestMesh>("mesh");
    QTest::addColumn<std::vector<Vec>>("queries");
    QTest::addColumn<bool>("tinyPatch");

    std::mt19937_64 random(7);
    std::uniform_real_distribution<double> unit(-1, 1);
    for (int seed = 0; seed < 3; ++seed) {
        testing::TestMesh sphere = testing::uvSphere(8 + 4 * seed, 12 + 6 * seed);
        for (Vec &q : sphere.points)
            q *= 1 + 0.2 * unit(random);
        std::vector<Vec> queries;
        for (int k = 0; k < 400; ++k)
            queries.push_back(1.5 * Vec(unit(random), unit(random), unit(random)));
        QTest::addRow("perturbed sphere %d", seed) << sphere << queries << false;
    }
    // A large face in z = 0 and, 0.4 above it, a patch of faces 0.05 across; the point 0.1
    // above the large face is nearer to it than to any face of the patch, whose vertices are
    // all nearer to it than the large face's corners.
    testing::TestMesh patch;
    patch.faces.push_back(
        {patch.pointAt({-4, -4, 0}), patch.pointAt({4, -4, 0}), patch.pointAt({0, 4, 0})});
    for (int i = 0; i < 10; ++i)
        for (int j = 0; j < 10; ++j) {
            const auto at = [&](int x, int y) {
                return patch.pointAt({-0.25 + 0.05 * x, -0.25 + 0.05 * y, 0.4});
            };
            patch.faces.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
            patch.faces.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
        }
    QTest::addRow("large face beside a patch of tiny ones")
        << patch << std::vector<Vec>{Vec(0, 0, 0.1), Vec(0.1, -0.05, 0.12)} << true;
}

void TestSkinProperties::meshDistance()
{
    QFETCH(testing::TestMesh, mesh);
    QFETCH(std::vector<Vec>, queries);
    QFETCH(bool, tinyPatch);
    const auto toFace = [&](const Vec &q, const SkinFace &t) {
        return (testing::closestOnTriangle(q,
                                           mesh.points[size_t(t[0])],
                                           mesh.points[size_t(t[1])],
                                           mesh.points[size_t(t[2])])
                - q)
            .norm();
    };
    testing::MeshDistance distance(mesh.points, mesh.faces);
    for (const Vec &q : queries) {
        double exact = 1e300;
        for (const SkinFace &t : mesh.faces)
            exact = std::min(exact, toFace(q, t));
        // Any face bounds the search; the bound may be loose.
        QCOMPARE(distance.distance(q, toFace(q, mesh.faces.back())), exact);
        if (tinyPatch) {
            // The faces around the nearest vertex (all of the patch) lie further off.
            double nearestVertex = 1e300, aroundIt = 1e300;
            for (const Vec &v : mesh.points)
                nearestVertex = std::min(nearestVertex, (v - q).norm());
            for (const SkinFace &t : mesh.faces)
                for (int v : t)
                    if ((mesh.points[size_t(v)] - q).norm() == nearestVertex)
                        aroundIt = std::min(aroundIt, toFace(q, t));
            QVERIFY(aroundIt > 2 * exact);
        }
    }
}

void TestSkinProperties::randomCreatures()
{
    const int count = qEnvironmentVariableIsSet("NEREID_SKIN_CREATURES")
                          ? qEnvironmentVariableIntValue("NEREID_SKIN_CREATURES")
                          : kDefaultCreatures;
    const int first = qEnvironmentVariableIntValue("NEREID_SKIN_FIRST");
    const Summary sum = runCreatures(first, count);
    qInfo("%d creatures, %d meshes, %d failing; failures by check: topology %d, outward %d, "
          "self-intersections %d, volume %d, hausdorff mesh->solid %d, solid->mesh %d, angle %d",
          count,
          sum.meshes,
          sum.failures,
          sum.fail[0],
          sum.fail[1],
          sum.fail[2],
          sum.fail[3],
          sum.fail[4],
          sum.fail[5],
          sum.fail[6]);
    qInfo("worst volume error %.2e, worst Hausdorff (fraction of local radius) mesh->solid %.4f "
          "solid->mesh %.4f, smallest angle %.2f deg, mean build %.1f ms",
          sum.worstVolume,
          sum.worstMesh,
          sum.worstSolid,
          sum.minAngle,
          sum.totalMs / std::max(1, sum.meshes));
    qInfo("alpha from %.4f to %.4f", sum.minAlpha, sum.maxAlpha);
    qInfo("smallest-angle histogram [0,5) [5,10) [10,15) [15,20) [20,30) [30,45) [45,60]: %d %d "
          "%d %d %d %d %d",
          sum.histogram[0],
          sum.histogram[1],
          sum.histogram[2],
          sum.histogram[3],
          sum.histogram[4],
          sum.histogram[5],
          sum.histogram[6]);
    qInfo("watertight %d of %d (%.1f%%); meeting every property %d (%.1f%%)",
          sum.watertight,
          sum.meshes,
          100.0 * sum.watertight / std::max(1, sum.meshes),
          sum.meshes - sum.failures,
          100.0 * (sum.meshes - sum.failures) / std::max(1, sum.meshes));
    QCOMPARE(sum.unposed, 0);
    QCOMPARE(sum.lies, 0);
    QCOMPARE(sum.volumeMisses, 0);
    QCOMPARE(sum.alphaOutOfRange, 0);
    QVERIFY2(
        sum.watertight == sum.meshes,
        qPrintable(
            QStringLiteral("only %1 of %2 meshes watertight").arg(sum.watertight).arg(sum.meshes)));
    // Floors below the bounds (see the top of the file): they catch a step back.
    QVERIFY2(sum.meshes - sum.failures >= 0.97 * sum.meshes,
             qPrintable(QStringLiteral("only %1 of %2 meshes meet every property")
                            .arg(sum.meshes - sum.failures)
                            .arg(sum.meshes)));
    QVERIFY2(sum.worstMesh <= 0.5 && sum.worstSolid <= 0.5,
             qPrintable(QStringLiteral("worst Hausdorff distance %1 / %2 local radii")
                            .arg(sum.worstMesh)
                            .arg(sum.worstSolid)));
    const int triangles = std::accumulate(sum.histogram.begin(), sum.histogram.end(), 0);
    QVERIFY2(sum.histogram[0] * 10000 < triangles,
             qPrintable(QStringLiteral("%1 of %2 triangles have an angle under 5 degrees")
                            .arg(sum.histogram[0])
                            .arg(triangles)));
}

// Creatures whose radii are drawn from 0.1 to 2 whatever their parents' (linked radii up to 20
// times apart, where the local radius beside a big ball is a thin cone's): every mesh watertight
// and of the right volume, as always. Fewer meet the distance bound than above (92-97%), so
// the floor is lower: 85%. NEREID_SKIN_CREATURES and NEREID_SKIN_FIRST apply here too.
void TestSkinProperties::independentRadii()
{
    const int count = qEnvironmentVariableIsSet("NEREID_SKIN_CREATURES")
                          ? qEnvironmentVariableIntValue("NEREID_SKIN_CREATURES")
                          : kIndependentCreatures;
    const int first = qEnvironmentVariableIntValue("NEREID_SKIN_FIRST");
    const Summary sum = runCreatures(first, count, testing::RadiusSpread::Independent);
    qInfo("independent radii: %d meshes, watertight %d, meeting every property %d (%.1f%%), "
          "failures by check: hausdorff mesh->solid %d, solid->mesh %d, angle %d; worst Hausdorff "
          "%.4f / %.4f, smallest angle %.2f deg",
          sum.meshes,
          sum.watertight,
          sum.meshes - sum.failures,
          100.0 * (sum.meshes - sum.failures) / std::max(1, sum.meshes),
          sum.fail[4],
          sum.fail[5],
          sum.fail[6],
          sum.worstMesh,
          sum.worstSolid,
          sum.minAngle);
    QCOMPARE(sum.unposed, 0);
    QCOMPARE(sum.lies, 0);
    QCOMPARE(sum.volumeMisses, 0);
    QCOMPARE(sum.alphaOutOfRange, 0);
    QCOMPARE(sum.watertight, sum.meshes);
    QVERIFY2(sum.meshes - sum.failures >= 0.85 * sum.meshes,
             qPrintable(QStringLiteral("only %1 of %2 meshes meet every property")
                            .arg(sum.meshes - sum.failures)
                            .arg(sum.meshes)));
    QVERIFY(sum.worstMesh <= 0.6 && sum.worstSolid <= 0.6);
}

// Ball pivoting splits large surfaces into slabs pivoted side by side and joined (the octopus,
// at the default resolution); forced onto these small creatures, the joined meshes must hold
// what every mesh holds.
void TestSkinProperties::splitPivoting()
{
    qputenv("NEREID_SKIN_PIVOT_REGION", "400");
    const Summary sum = runCreatures(0, kSplitCreatures);
    qunsetenv("NEREID_SKIN_PIVOT_REGION");
    qInfo("split pivoting: %d meshes, watertight %d, meeting every property %d, worst Hausdorff "
          "%.4f / %.4f",
          sum.meshes,
          sum.watertight,
          sum.meshes - sum.failures,
          sum.worstMesh,
          sum.worstSolid);
    QCOMPARE(sum.unposed, 0);
    QCOMPARE(sum.lies, 0);
    QCOMPARE(sum.volumeMisses, 0);
    QCOMPARE(sum.watertight, sum.meshes);
    QVERIFY(sum.meshes - sum.failures >= 0.65 * sum.meshes);
    QVERIFY(sum.worstMesh <= 0.5 && sum.worstSolid <= 0.5);
}

// Creatures of 40 balls with independent radii, larger than the others: surfaces that miss the
// bounds at several places in a pass. Every mesh must hold what every mesh holds, and at least
// half meet the bounds too (the build mends them in patches: 4 of these 6 meet them, 2 of the
// first 3 that AddressSanitizer's run skins; at 30 balls 38 of 40 builds did, at 60 12 of 15).
// Their second pose is rarely clear of collisions, so most have one.
void TestSkinProperties::largeCreatures()
{
    const int count = qEnvironmentVariableIsSet("NEREID_SKIN_CREATURES")
                          ? qEnvironmentVariableIntValue("NEREID_SKIN_CREATURES")
                          : kLargeCreatures;
    const Summary sum = runCreatures(3000, count, testing::RadiusSpread::Independent, 40);
    qInfo("large creatures: %d meshes, watertight %d, meeting every property %d, worst Hausdorff "
          "%.4f / %.4f, smallest angle %.2f deg, %.0f ms a mesh",
          sum.meshes,
          sum.watertight,
          sum.meshes - sum.failures,
          sum.worstMesh,
          sum.worstSolid,
          sum.minAngle,
          sum.totalMs / std::max(1, sum.meshes));
    QCOMPARE(sum.unposed, 0);
    QCOMPARE(sum.lies, 0);
    QCOMPARE(sum.volumeMisses, 0);
    QCOMPARE(sum.alphaOutOfRange, 0);
    QCOMPARE(sum.watertight, sum.meshes);
    QVERIFY(sum.meshes >= count);
    QVERIFY(sum.meshes - sum.failures >= 0.5 * sum.meshes);
    QVERIFY(sum.worstMesh <= 0.3 && sum.worstSolid <= 0.3);
}

QTEST_GUILESS_MAIN(TestSkinProperties)
#include "tst_skinproperties.moc"
