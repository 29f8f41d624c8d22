// Unit tests of the skin's pieces: the solid's distance, the mesh checks, export, and buildSkin
// on small known shapes.

// OpenMesh registers its readers and writers in MeshIO.hh, which must come before the kernel.
#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/System/omstream.hh>

#include "skin/ballpivoting.h"
#include "skin/buildskin.h"
#include "skin/holeclosing.h"
#include "skin/meshchecks.h"
#include "skin/meshexport.h"
#include "skin/meshrefine.h"
#include "skin/meshrepair.h"
#include "skin/meshverify.h"
#include "skin/repulsion.h"
#include "skin/sampling.h"
#include "skin/solid.h"
#include "skin/standoff.h"

#include "tests/skin/creatures.h"
#include "tests/skin/skindistance.h"
#include "tests/skin/solidpieces.h"
#include "tests/skin/testmeshes.h"

#include <QTemporaryDir>
#include <QtTest>

#include <array>
#include <limits>
#include <numbers>
#include <sstream>
#include <thread>

using namespace nereid;
using ThreeBalls = std::array<SkinBall, 3>;

namespace {

// A stream that receives what OpenMesh logs to omlog, for the rest of the run: OpenMesh's
// disconnect() leaks the wrapper that connect() made, and omlog may still write to its targets
// at exit, so it is connected once and never freed.
std::ostringstream *captured(OpenMesh::mostream &stream)
{
    auto *out = new std::ostringstream;
    stream.connect(*out);
    return out;
}

std::ostringstream &openMeshLog()
{
    static std::ostringstream *const log = captured(omlog());
    return *log;
}

std::ostringstream &openMeshErrors()
{
    static std::ostringstream *const log = captured(omerr());
    return *log;
}

} // namespace

Q_DECLARE_METATYPE(nereid::SkinInput)

class TestSkinChecks : public QObject
{
    Q_OBJECT

private slots:
    void solidDistance();
    void cornerOfThreeBalls_data();
    void cornerOfThreeBalls();
    void cornerOfBallAndCones();
    void cornersSampled_data();
    void cornersSampled();
    void topologyOfTetrahedron();
    void detectsHoleAndIntersection();
    void foldedFaces_data();
    void foldedFaces();
    void standOff_data();
    void standOff();
    void missedSamples();
    void manyMissedSamples_data();
    void manyMissedSamples();
    void sampleRadiusOnCreases();
    void creaseGap_data();
    void creaseGap();
    void creaseGapBetweenSparseVertices_data();
    void creaseGapBetweenSparseVertices();
    void creaseGapInParts();
    void mendWhereOff_data();
    void mendWhereOff();
    void refineAroundSettled_data();
    void refineAroundSettled();
    void pivotIntoHoles_data();
    void pivotIntoHoles();
    void patchWhereOff_data();
    void patchWhereOff();
    void flaringConeGap_data();
    void flaringConeGap();
    void flaringConeGapBesideItsBall_data();
    void flaringConeGapBesideItsBall();
    void singleBall();
    void loneBallsKeepTheirVolume_data();
    void loneBallsKeepTheirVolume();
    void pairOfBalls_data();
    void pairOfBalls();
    void noPreserveVolume();
    void coarserResolution_data();
    void coarserResolution();
    void coarsestResolution_data();
    void coarsestResolution();
    void bigBallsAmongTinyOnes();
    void piecesOfTheSolid_data();
    void piecesOfTheSolid();
    void coneSpacingAsSampled_data();
    void coneSpacingAsSampled();
    void finerBesideThinPrimitive_data();
    void finerBesideThinPrimitive();
    void finerWhereMissed_data();
    void finerWhereMissed();
    void noLiftedSampleOverSeam_data();
    void noLiftedSampleOverSeam();
    void mendedMisses_data();
    void mendedMisses();
    void mendsKeepTheMeshSmall();
    void cancelled();
    void provisionalMeshes();
    void exportFormats_data();
    void exportFormats();
    void exportErrors();
    void exportKeepsTheDigits_data();
    void exportKeepsTheDigits();
    void volumeFarFromTheOrigin_data();
    void volumeFarFromTheOrigin();
    void skinFarFromTheOrigin_data();
    void skinFarFromTheOrigin();
    void octopusIsValid();
};

void TestSkinChecks::solidDistance()
{
    SkinInput in;
    in.balls = {{Eigen::Vector3d(0, 0, 0), 1.0}, {Eigen::Vector3d(1.5, 0, 0), 0.5}};
    in.links = {{0, 1}};
    SkinSolid solid(in, 1.0);
    QCOMPARE(solid.primitiveCount(), 3);
    // On the far side of the big ball.
    QVERIFY(std::abs(solid.primitiveDistance(2, Eigen::Vector3d(-2, 0, 0)) - 1.0) < 1e-12);
    QVERIFY(std::abs(solid.primitiveDistance(2, Eigen::Vector3d(2.5, 0, 0)) - 0.5) < 1e-12);
    // The cone side: tangent points are on both spheres; the distance there is zero.
    const Eigen::Vector3d w(0, 1, 0);
    for (double t : {0.0, 0.3, 0.7, 1.0}) {
        Eigen::Vector3d n;
        const Eigen::Vector3d p = solid.conePoint(2, t, w, &n);
        QVERIFY(std::abs(solid.primitiveDistance(2, p)) < 1e-12);
        QVERIFY(std::abs(solid.primitiveDistance(2, p + 0.1 * n) - 0.1) < 1e-12);
    }
    QVERIFY(solid.distance(Eigen::Vector3d(0.5, 0, 0)) < 0);
    // Shrunk.
    solid.setAlpha(0.5);
    QVERIFY(std::abs(solid.primitiveDistance(0, Eigen::Vector3d(2, 0, 0)) - 1.5) < 1e-12);
    QVERIFY(std::abs(solid.targetVolume() - 4.0 / 3.0 * std::numbers::pi * (1 + 0.125)) < 1e-12);
}

// The points where three spheres meet, by trilateration: the two planes where pairs of spheres
// meet cut a line, and that line meets the first sphere at the corners. Empty if they do not meet
// in points.
std::vector<Eigen::Vector3d> sphereCorners(const ThreeBalls &b)
{
    const Eigen::Vector3d &c0 = b[0].center, &c1 = b[1].center, &c2 = b[2].center;
    const Eigen::Vector3d n = (c1 - c0).cross(c2 - c0);
    if (n.squaredNorm() < 1e-12)
        return {};
    // Planes 2 (ci - c0) . x = |ci|^2 - |c0|^2 - ri^2 + r0^2, and n . x = n . c0.
    Eigen::Matrix3d m;
    m.row(0) = 2 * (c1 - c0).transpose();
    m.row(1) = 2 * (c2 - c0).transpose();
    m.row(2) = n.transpose();
    const Eigen::Vector3d rhs(
        c1.squaredNorm() - c0.squaredNorm() - b[1].radius * b[1].radius + b[0].radius * b[0].radius,
        c2.squaredNorm() - c0.squaredNorm() - b[2].radius * b[2].radius + b[0].radius * b[0].radius,
        n.dot(c0));
    const Eigen::Vector3d foot = m.fullPivLu().solve(rhs);
    const double h2 = b[0].radius * b[0].radius - (foot - c0).squaredNorm();
    if (h2 <= 0)
        return {};
    const Eigen::Vector3d up = std::sqrt(h2) * n.normalized();
    return {foot + up, foot - up};
}

void TestSkinChecks::cornerOfThreeBalls_data()
{
    QTest::addColumn<ThreeBalls>("balls");
    QTest::addColumn<double>("alpha");
    QTest::addColumn<Eigen::Vector3d>("start");
    QTest::addColumn<bool>("meets");
    using V = Eigen::Vector3d;
    const ThreeBalls equal{
        SkinBall{V(0, 0, 0), 1}, SkinBall{V(1.5, 0, 0), 1}, SkinBall{V(0.75, 1.2, 0), 1}};
    QTest::newRow("equal balls, above") << equal << 1.0 << V(0.7, 0.4, 0.8) << true;
    QTest::newRow("equal balls, below") << equal << 1.0 << V(0.7, 0.4, -0.8) << true;
    QTest::newRow("equal balls, shrunk") << equal << 0.85 << V(0.7, 0.4, 0.5) << true;
    const ThreeBalls mixed{
        SkinBall{V(0, 0, 0), 2}, SkinBall{V(2.2, 0.3, 0), 0.9}, SkinBall{V(1.1, 1.9, 0.4), 1.2}};
    QTest::newRow("mixed radii") << mixed << 1.0 << V(1.4, 0.9, 1.2) << true;
    QTest::newRow("mixed radii, far start") << mixed << 1.0 << V(1.0, 0.5, 2.5) << true;
    // Centres on a line: the three spheres meet in a circle or not at all, never in a corner.
    const ThreeBalls inLine{
        SkinBall{V(0, 0, 0), 1}, SkinBall{V(1, 0, 0), 1}, SkinBall{V(2, 0, 0), 1}};
    QTest::newRow("centres in a line") << inLine << 1.0 << V(1, 0.6, 0.3) << false;
    // Apart: the third ball does not reach the crease of the first two.
    const ThreeBalls apart{
        SkinBall{V(0, 0, 0), 1}, SkinBall{V(1.5, 0, 0), 1}, SkinBall{V(0.75, 4, 0), 1}};
    QTest::newRow("third ball apart") << apart << 1.0 << V(0.75, 1.5, 0.3) << false;
}

void TestSkinChecks::cornerOfThreeBalls()
{
    QFETCH(const ThreeBalls, balls);
    QFETCH(double, alpha);
    QFETCH(Eigen::Vector3d, start);
    QFETCH(bool, meets);
    SkinInput in;
    in.balls.assign(balls.begin(), balls.end());
    const SkinSolid solid(in, alpha);
    Eigen::Vector3d p = start;
    const bool found = projectToCorner(solid, 0, 1, 2, p, 3.0);
    QCOMPARE(found, meets);
    if (!meets) {
        QCOMPARE(p, start); // left alone
        return;
    }
    ThreeBalls shrunk = balls;
    for (auto &b : shrunk)
        b.radius *= alpha;
    const auto corners = sphereCorners(shrunk);
    QCOMPARE(corners.size(), size_t(2));
    const Eigen::Vector3d &nearer
        = (corners[0] - start).norm() < (corners[1] - start).norm() ? corners[0] : corners[1];
    QVERIFY2((p - nearer).norm() < 1e-9,
             qPrintable(QStringLiteral("off the corner by %1").arg((p - nearer).norm())));
}

void TestSkinChecks::cornerOfBallAndCones()
{
    // A chain of three balls bent at the middle one, and a fourth ball crossing both cones: its
    // sphere meets the two cones' sides in a corner, on all three surfaces. Between a cone and
    // the balls it joins (tangent surfaces) there is no corner.
    SkinInput in;
    in.balls = {{{-1.8, 0, 0}, 1}, {{0, 0, 0}, 0.8}, {{1.2, 1.3, 0}, 1}, {{0, 0.9, 0.6}, 0.5}};
    in.links = {{0, 1}, {1, 2}};
    const SkinSolid solid(in, 1.0);
    const int coneA = solid.ballCount(), coneB = solid.ballCount() + 1;
    Eigen::Vector3d p(0.1, 0.9, 0.9);
    QVERIFY(projectToCorner(solid, coneA, coneB, 3, p, 2.0));
    for (int prim : {coneA, coneB, 3})
        QVERIFY(std::abs(solid.primitiveDistance(prim, p)) < 1e-9);
    Eigen::Vector3d q(0.2, 0.9, 0.5);
    QVERIFY(!projectToCorner(solid, 1, coneA, 3, q, 2.0));
}

void TestSkinChecks::cornersSampled_data()
{
    QTest::addColumn<ThreeBalls>("balls");
    QTest::addColumn<double>("alpha");
    QTest::addColumn<int>("corners"); // where the three spheres meet, on the solid's surface
    using V = Eigen::Vector3d;
    const ThreeBalls equal{
        SkinBall{V(0, 0, 0), 1}, SkinBall{V(1.5, 0, 0), 1}, SkinBall{V(0.75, 1.2, 0), 1}};
    QTest::newRow("equal balls") << equal << 1.0 << 2;
    QTest::newRow("equal balls, shrunk") << equal << 0.85 << 2;
    const ThreeBalls mixed{
        SkinBall{V(0, 0, 0), 2}, SkinBall{V(2.2, 0.3, 0), 0.9}, SkinBall{V(1.1, 1.9, 0.4), 1.2}};
    QTest::newRow("mixed radii") << mixed << 1.0 << 2;
    const ThreeBalls apart{
        SkinBall{V(0, 0, 0), 1}, SkinBall{V(1.5, 0, 0), 1}, SkinBall{V(0.75, 4, 0), 1}};
    QTest::newRow("third ball apart") << apart << 1.0 << 0;
}

// Where the crease of two balls ends in a third (the bottom of a pit between three), the
// sampling puts a sample exactly there, and every corner sample lies on its three surfaces.
void TestSkinChecks::cornersSampled()
{
    QFETCH(const ThreeBalls, balls);
    QFETCH(double, alpha);
    QFETCH(int, corners);
    SkinInput in;
    in.balls.assign(balls.begin(), balls.end());
    const SkinSolid solid(in, alpha);
    const std::vector<SkinSample> samples = sampleSurface(solid, 1.0);
    ThreeBalls shrunk = balls;
    for (auto &b : shrunk)
        b.radius *= alpha;
    const auto exact = sphereCorners(shrunk);
    int found = 0;
    for (const Eigen::Vector3d &corner : exact) {
        const bool sampled = std::any_of(samples.begin(), samples.end(), [&](const SkinSample &s) {
            return s.kind == SampleKind::Corner && (s.position - corner).norm() < 1e-9;
        });
        found += sampled && std::abs(solid.distance(corner)) < 1e-9;
    }
    QCOMPARE(found, corners);
    for (const SkinSample &s : samples) {
        if (s.kind != SampleKind::Corner)
            continue;
        for (int prim : {s.prim, s.prim2, s.prim3})
            QVERIFY(std::abs(solid.primitiveDistance(prim, s.position)) < 1e-9);
        QVERIFY(std::abs(solid.distance(s.position)) < 1e-9);
    }
}

void TestSkinChecks::topologyOfTetrahedron()
{
    const std::vector<Eigen::Vector3d> p = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    const std::vector<SkinFace> f = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}};
    const auto r = checkTopology(p.size(), f);
    QVERIFY(r.isClosedManifold());
    QCOMPARE(r.components, 1);
    QVERIFY(std::abs(enclosedVolume(p, f) - 1.0 / 6) < 1e-12);
    QCOMPARE(countSelfIntersections(p, f), 0);
    QVERIFY(isWatertight(p, f));
    // Inverted orientation is closed but not outward.
    std::vector<SkinFace> inv = f;
    for (auto &face : inv)
        std::swap(face[1], face[2]);
    QVERIFY(checkTopology(p.size(), inv).isClosedManifold());
    QVERIFY(!isWatertight(p, inv));
}

void TestSkinChecks::detectsHoleAndIntersection()
{
    const std::vector<Eigen::Vector3d> p = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    std::vector<SkinFace> f = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}};
    const auto r = checkTopology(p.size(), f);
    QCOMPARE(r.boundaryEdges, 3);
    QVERIFY(!isWatertight(p, f));
    // Two triangles crossing each other.
    const std::vector<Eigen::Vector3d> q
        = {{0, 0, 0}, {2, 0, 0}, {0, 2, 0}, {0.5, 0.5, -1}, {0.5, 0.5, 1}, {3, 3, 0}};
    const std::vector<SkinFace> g = {{0, 1, 2}, {3, 4, 5}};
    QCOMPARE(countSelfIntersections(q, g), 1);
}

void TestSkinChecks::foldedFaces_data()
{
    QTest::addColumn<double>("opening"); // degrees between the two faces, about their edge
    QTest::addColumn<double>("height");  // of the first face over the edge, which is 1 long
    QTest::addColumn<bool>("crossing");
    QTest::newRow("folded flat") << 0.0 << 1.0 << true;
    QTest::newRow("folded to 1 degree") << 1.0 << 1.0 << true;
    QTest::newRow("folded to 10 degrees") << 10.0 << 1.0 << false;
    QTest::newRow("at a right angle") << 90.0 << 1.0 << false;
    QTest::newRow("flat, unfolded") << 180.0 << 1.0 << false;
    QTest::newRow("a needle folded flat") << 0.0 << 0.004 << false;
}

// Two faces across an edge that fold flat onto each other overlap: the crossing tests count
// them (hole closing made such fins, which passed before); an open fold does not count, nor a
// needle, whose plane is not defined well enough to tell.
void TestSkinChecks::foldedFaces()
{
    QFETCH(double, opening);
    QFETCH(double, height);
    QFETCH(bool, crossing);
    const double a = opening * std::numbers::pi / 180;
    const std::vector<Eigen::Vector3d> p
        = {{0, 0, 0}, {1, 0, 0}, {0.5, height, 0}, {0.5, std::cos(a), std::sin(a)}};
    const std::vector<SkinFace> f = {{0, 1, 2}, {1, 0, 3}};
    QCOMPARE(trianglesIntersect(p, f[0], f[1]), crossing);
    QCOMPARE(countSelfIntersections(p, f), crossing ? 1 : 0);
    QCOMPARE(findSelfIntersections(p, f, 10).size(), crossing ? size_t(1) : size_t(0));
}

namespace {
// A UV sphere of `rings` rings and twice as many segments, inscribed in a ball of radius 2 at
// the origin.
testing::TestMesh sphereOfRadius2(int rings)
{
    testing::TestMesh sphere = testing::uvSphere(rings, 2 * rings);
    for (Eigen::Vector3d &p : sphere.points)
        p *= 2;
    return sphere;
}
} // namespace

void TestSkinChecks::standOff_data()
{
    QTest::addColumn<int>("rings");
    QTest::addColumn<double>("pushOut"); // how far one vertex is moved out, in radii
    QTest::newRow("coarse sphere") << 6 << 0.0;
    QTest::newRow("fine sphere") << 24 << 0.0;
    QTest::newRow("fine sphere, a vertex 10% out") << 24 << 0.1;
    QTest::newRow("coarse sphere, a vertex 3% out") << 6 << 0.03;
}

// worstStandOff() is the largest distance of a vertex or a face's centre from the solid, in local
// radii: on a ball of radius 2 and a UV sphere inscribed in it, the faces' centres sag inside by
// an amount known in closed form, and a vertex pushed out stands off by its push. A point no
// face uses does not count.
void TestSkinChecks::standOff()
{
    QFETCH(int, rings);
    QFETCH(double, pushOut);
    SkinInput in;
    in.balls = {{Eigen::Vector3d(0, 0, 0), 2.0}};
    const SkinSolid solid(in, 1.0);
    testing::TestMesh sphere = sphereOfRadius2(rings);
    sphere.points[1] *= 1 + pushOut;
    sphere.points.push_back(Eigen::Vector3d(9, 9, 9)); // used by no face
    // What it asks: the faces' centres, then the vertices the faces use.
    std::vector<Eigen::Vector3d> asked;
    for (const SkinFace &f : sphere.faces)
        asked.push_back((sphere.points[size_t(f[0])] + sphere.points[size_t(f[1])]
                         + sphere.points[size_t(f[2])])
                        / 3);
    const size_t centres = asked.size();
    for (size_t v = 0; v + 1 < sphere.points.size(); ++v)
        asked.push_back(sphere.points[v]);
    double expected = pushOut;
    for (size_t i = 0; i < centres; ++i)
        expected = std::max(expected, std::abs(asked[i].norm() - 2) / 2);
    QVERIFY(expected > 0);
    QCOMPARE(worstStandOff(solid, sphere.points, sphere.faces), expected);
    // With a bound, exactly the used vertices and the centres further off than it are kept.
    for (const double bound : {0.5 * expected, 0.99 * expected, expected}) {
        size_t beyond = 0;
        for (const Eigen::Vector3d &p : asked)
            beyond += std::abs(p.norm() - 2) / 2 > bound ? 1 : 0;
        OffBound off{bound, {}};
        QCOMPARE(worstStandOff(solid, sphere.points, sphere.faces, &off), expected);
        QCOMPARE(off.points.size(), beyond);
        for (const Eigen::Vector3d &p : off.points)
            QVERIFY(std::abs(p.norm() - 2) / 2 > bound);
    }
}

namespace {
// The distance from q to the nearest of the faces, searched one by one.
double distanceToFaces(const Eigen::Vector3d &q,
                       const std::vector<Eigen::Vector3d> &points,
                       const std::vector<SkinFace> &faces)
{
    double nearest = std::numeric_limits<double>::infinity();
    for (const SkinFace &f : faces)
        nearest = std::min(nearest,
                           (testing::closestOnTriangle(
                                q, points[size_t(f[0])], points[size_t(f[1])], points[size_t(f[2])])
                            - q)
                               .norm());
    return nearest;
}

// A sample on ball 0 in `direction`, placed on the solid.
SkinSample sampleOnFirstBall(const SkinSolid &solid, const Eigen::Vector3d &direction)
{
    SkinSample s;
    s.kind = SampleKind::Ball;
    s.prim = 0;
    s.dir = direction.normalized();
    s.spacing = 0.5;
    placeSample(solid, s);
    return s;
}
} // namespace

// worstMissedSample() is the largest distance from a sample no face uses to the mesh, in local
// radii, for the samples still on the solid's surface: against a coarse UV sphere inscribed in a
// ball, a sample on the ball halfway between two rings stands off by a known amount, and one
// inside a second ball is not asked.
void TestSkinChecks::missedSamples()
{
    SkinInput in;
    in.balls = {{Eigen::Vector3d(0, 0, 0), 2.0}, {Eigen::Vector3d(0, 0, -3.5), 2.0}};
    const SkinSolid solid(in, 1.0);
    const testing::TestMesh sphere = sphereOfRadius2(6);
    const auto onBall
        = [&](const Eigen::Vector3d &direction) { return sampleOnFirstBall(solid, direction); };
    const SkinSample free = onBall(Eigen::Vector3d(0.3, 0.2, 1.0));
    const SkinSample covered = onBall(Eigen::Vector3d(0.1, 0.1, -1.0));
    QVERIFY(isCovered(solid, covered));
    const double expected = distanceToFaces(free.position, sphere.points, sphere.faces) / 2;
    QVERIFY(expected > 0.01);
    QCOMPARE(worstMissedSample(solid, {free, covered}, sphere.points, sphere.faces), expected);
    // With a bound under its distance the free sample is kept, over it nothing.
    OffBound under{0.9 * expected, {}}, over{1.1 * expected, {}};
    worstMissedSample(solid, {free, covered}, sphere.points, sphere.faces, &under);
    worstMissedSample(solid, {free, covered}, sphere.points, sphere.faces, &over);
    QCOMPARE(under.points.size(), size_t(1));
    QVERIFY(under.points.front().isApprox(free.position));
    QVERIFY(over.points.empty());
    QCOMPARE(worstMissedSample(solid, {covered}, sphere.points, sphere.faces), 0.0);
    QCOMPARE(worstMissedSample(solid, {}, sphere.points, sphere.faces), 0.0);
}

void TestSkinChecks::manyMissedSamples_data()
{
    QTest::addColumn<int>("count");
    QTest::addColumn<int>("far"); // which of them stands off most
    for (int count : {65, 300, 1000})
        for (int far : {1, count / 2 + 1, count - 2})
            QTest::addRow("%d samples, the far one %d", count, far) << count << far;
}

// Of many missed samples, the one that stands off most is found wherever it comes (taking a share
// of them evenly would pass it over): samples on a ball of radius 2 beside the vertices of a
// coarse UV sphere inscribed in it, all but one, which lies over the middle of a face. With a
// bound between, the far one is the only one collected.
void TestSkinChecks::manyMissedSamples()
{
    QFETCH(int, count);
    QFETCH(int, far);
    SkinInput in;
    in.balls = {{Eigen::Vector3d(0, 0, 0), 2.0}};
    const SkinSolid solid(in, 1.0);
    const testing::TestMesh sphere = sphereOfRadius2(6);
    const auto onBall
        = [&](const Eigen::Vector3d &direction) { return sampleOnFirstBall(solid, direction); };
    std::vector<SkinSample> missed;
    double nearWorst = 0;
    for (int i = 0; i < count; ++i) {
        const Eigen::Vector3d &vertex = sphere.points[size_t(i) % sphere.points.size()];
        const Eigen::Vector3d nudge(
            0.01 * std::sin(i), 0.01 * std::cos(3 * i), 0.01 * std::sin(7 * i));
        missed.push_back(onBall(vertex + nudge));
        nearWorst = std::max(
            nearWorst, distanceToFaces(missed.back().position, sphere.points, sphere.faces) / 2);
    }
    const SkinFace &face = sphere.faces[sphere.faces.size() / 3];
    missed[size_t(far)] = onBall(sphere.points[size_t(face[0])] + sphere.points[size_t(face[1])]
                                 + sphere.points[size_t(face[2])]);
    const double expected
        = distanceToFaces(missed[size_t(far)].position, sphere.points, sphere.faces) / 2;
    QVERIFY(expected > 3 * nearWorst);
    QCOMPARE(worstMissedSample(solid, missed, sphere.points, sphere.faces), expected);
    OffBound off{0.5 * (expected + nearWorst), {}};
    QCOMPARE(worstMissedSample(solid, missed, sphere.points, sphere.faces, &off), expected);
    QCOMPARE(off.points.size(), size_t(1));
    QVERIFY(off.points.front().isApprox(missed[size_t(far)].position));
}

// On a crease or a corner a sample stands for the thinnest of its primitives' radii, as the points
// beside it on that primitive do (the nearest primitive at the crease itself may be the other);
// elsewhere for the solid's local radius.
void TestSkinChecks::sampleRadiusOnCreases()
{
    SkinInput in;
    in.balls = {{Eigen::Vector3d(0, 0, 0), 2.0},
                {Eigen::Vector3d(2.5, 0, 0), 1.0},
                {Eigen::Vector3d(1.6, 1.5, 0), 1.5}};
    const SkinSolid solid(in, 0.9);
    Eigen::Vector3d q(1.5, 0.8, 0.5);
    QVERIFY(projectToCrease(solid, 0, 1, q, 2.0));
    QCOMPARE(sampleRadius(solid, creaseSample(solid, 0, 1, q, 0.3)), 0.9);
    QVERIFY(std::abs(solid.primitiveDistance(1, q)) < 1e-9);
    Eigen::Vector3d corner(1.6, 0.9, 0.6);
    QVERIFY(projectToCorner(solid, 0, 1, 2, corner, 2.0));
    QCOMPARE(sampleRadius(solid, cornerSample(solid, 0, 1, 2, corner, 0.3)), 0.9);
    Eigen::Vector3d crease02 = corner + Eigen::Vector3d(-0.3, 0.4, 0.3);
    QVERIFY(projectToCrease(solid, 0, 2, crease02, 2.0));
    QVERIFY(solid.coveringPrimitive(crease02, 0, 2) < 0);
    QCOMPARE(sampleRadius(solid, creaseSample(solid, 0, 2, crease02, 0.3)), 0.9 * 1.5);
    SkinSample onBall;
    onBall.kind = SampleKind::Ball;
    onBall.prim = 0;
    onBall.dir = Eigen::Vector3d(-1, 0, 0);
    placeSample(solid, onBall);
    QCOMPARE(sampleRadius(solid, onBall), solid.localRadius(onBall.position));
}

namespace {
// Two unit balls at x = -0.6 and 0.6, meshed by hand: on each, rings of `segments` vertices at
// even polar angles from its far pole to the crease (the circle of radius 0.8 at x = 0), the
// crease ring shared, pushed out from the axis by `push`. The samples say where each vertex
// lies (the crease ring's are crease samples of balls 0 and 1), spaced as the crease ring.
struct TwoBalls
{
    testing::TestMesh mesh;
    std::vector<SkinSample> samples;
};
// The two balls twoBallsMeshed() meshes.
SkinInput twoOverlappingBalls()
{
    SkinInput in;
    in.balls = {{Eigen::Vector3d(-0.6, 0, 0), 1.0}, {Eigen::Vector3d(0.6, 0, 0), 1.0}};
    return in;
}

TwoBalls twoBallsMeshed(int segments, int rings, double push)
{
    TwoBalls out;
    const double creaseAngle = std::acos(-0.6); // polar angle of the crease from either pole
    const double spacing = 2 * 0.8 * std::sin(std::numbers::pi / segments);
    const auto add = [&](const Eigen::Vector3d &p, int ball, bool crease) {
        SkinSample s;
        s.position = p;
        s.spacing = spacing;
        s.prim = ball;
        if (crease) {
            s.kind = SampleKind::Crease;
            s.prim = 0;
            s.prim2 = 1;
        } else {
            s.kind = SampleKind::Ball;
            s.dir = (p - Eigen::Vector3d(ball == 0 ? -0.6 : 0.6, 0, 0)).normalized();
        }
        out.mesh.points.push_back(p);
        out.samples.push_back(s);
        return int(out.mesh.points.size()) - 1;
    };
    std::vector<int> crease(static_cast<size_t>(segments));
    for (int k = 0; k < segments; ++k) {
        const double theta = 2 * std::numbers::pi * k / segments;
        crease[size_t(k)]
            = add((0.8 + push) * Eigen::Vector3d(0, std::cos(theta), std::sin(theta)), 0, true);
    }
    for (int ball = 0; ball < 2; ++ball) {
        const double side = ball == 0 ? -1 : 1; // the pole's side
        const Eigen::Vector3d centre(0.6 * side, 0, 0);
        const int pole = add(centre + Eigen::Vector3d(side, 0, 0), ball, false);
        std::vector<int> previous;
        for (int j = 1; j <= rings; ++j) {
            std::vector<int> ring(static_cast<size_t>(segments));
            for (int k = 0; k < segments; ++k) {
                if (j == rings) {
                    ring[size_t(k)] = crease[size_t(k)];
                    continue;
                }
                const double phi = creaseAngle * j / rings;
                const double theta = 2 * std::numbers::pi * k / segments;
                ring[size_t(k)] = add(centre
                                          + Eigen::Vector3d(side * std::cos(phi),
                                                            std::sin(phi) * std::cos(theta),
                                                            std::sin(phi) * std::sin(theta)),
                                      ball,
                                      false);
            }
            for (int k = 0; k < segments; ++k) {
                const int k1 = (k + 1) % segments;
                if (j == 1) {
                    out.mesh.faces.push_back({pole, ring[size_t(k)], ring[size_t(k1)]});
                } else {
                    out.mesh.faces.push_back(
                        {previous[size_t(k)], ring[size_t(k)], ring[size_t(k1)]});
                    out.mesh.faces.push_back(
                        {previous[size_t(k)], ring[size_t(k1)], previous[size_t(k1)]});
                }
            }
            previous = ring;
        }
        // The far pole of ball 0 lies on -x: its faces wind the other way round.
        if (ball == 0)
            for (size_t f = out.mesh.faces.size() - size_t(segments * (2 * rings - 1));
                 f < out.mesh.faces.size();
                 ++f)
                std::swap(out.mesh.faces[f][1], out.mesh.faces[f][2]);
    }
    return out;
}
} // namespace

void TestSkinChecks::creaseGap_data()
{
    QTest::addColumn<int>("segments");
    QTest::addColumn<double>("push"); // the crease ring's, out from the axis
    QTest::newRow("on the crease, coarse") << 24 << 0.0;
    QTest::newRow("on the crease, fine") << 64 << 0.0;
    QTest::newRow("crease ring 0.03 out") << 48 << 0.03;
    QTest::newRow("crease ring 0.08 out") << 48 << 0.08;
}

// worstCreaseGap() measures the solid beside its creases against the mesh: on two overlapping
// unit balls meshed with their crease ring on the crease, only the faces' sag (at most that of
// the balls' widest ring round the axis, 1 - cos(pi / segments), and that of 12 rings from the
// pole to the crease, 1 - cos(acos(-0.6) / 24), together); with the ring pushed out, the mesh
// bridges the valley as a ridge, and the crease lies under the ridge by the push, less the sag of
// the ridge's edges between the probes (the unit balls' local radius is 1). A floor above the gap
// is returned as it is.
void TestSkinChecks::creaseGap()
{
    QFETCH(int, segments);
    QFETCH(double, push);
    const SkinSolid solid(twoOverlappingBalls(), 1.0);
    const TwoBalls two = twoBallsMeshed(segments, 12, push);
    QVERIFY(verifyWatertight(two.mesh.points, two.mesh.faces, true));
    const double gap = worstCreaseGap(solid, two.samples, two.mesh.points, two.mesh.faces);
    if (push == 0) {
        const double sag
            = 2 - std::cos(std::numbers::pi / segments) - std::cos(std::acos(-0.6) / 24);
        QVERIFY2(gap < sag, qPrintable(QStringLiteral("%1, sag %2").arg(gap).arg(sag)));
    } else {
        QVERIFY2(gap > 0.9 * push && gap <= push, qPrintable(QString::number(gap)));
    }
    QCOMPARE(worstCreaseGap(solid, two.samples, two.mesh.points, two.mesh.faces, 0.5), 0.5);
    // With a bound of 0.05, the points it asked further from the mesh than that are kept: some
    // where the ring stands out by more, none where it stands out by less. Each is on the solid
    // and as far from the mesh as said (every face asked).
    OffBound off{0.05, {}};
    QCOMPARE(worstCreaseGap(solid, two.samples, two.mesh.points, two.mesh.faces, 0, &off), gap);
    QCOMPARE(!off.points.empty(), push > 0.05);
    for (const Eigen::Vector3d &q : off.points) {
        QVERIFY(std::abs(solid.distance(q)) < 1e-6);
        const double nearest = distanceToFaces(q, two.mesh.points, two.mesh.faces);
        QVERIFY2(nearest > 0.05 * 0.999, qPrintable(QString::number(nearest)));
    }
}

void TestSkinChecks::creaseGapBetweenSparseVertices_data()
{
    QTest::addColumn<int>("segments");
    QTest::addColumn<double>("apart"); // the crease vertices, in their samples' spacings
    QTest::newRow("8 segments, vertices a spacing apart") << 8 << 1.0;
    QTest::newRow("8 segments, vertices 3 spacings apart") << 8 << 3.0;
    QTest::newRow("12 segments, vertices 5 spacings apart") << 12 << 5.0;
}

// A mesh may keep fewer crease vertices than its spacing says (pivoting passed some over, or a
// sliver's collapse took them out): worstCreaseGap() walks along the crease from each crease
// vertex until nearer the next, so it finds the chord's sag half way between them. On two
// overlapping unit balls whose crease ring (radius 0.8) is meshed with n segments, that sag is
// 0.8 (1 - cos(pi / n)); the faces beside the crease sag no more than the balls' widest ring
// does, 1 - cos(pi / n).
void TestSkinChecks::creaseGapBetweenSparseVertices()
{
    QFETCH(int, segments);
    QFETCH(double, apart);
    const SkinSolid solid(twoOverlappingBalls(), 1.0);
    TwoBalls two = twoBallsMeshed(segments, 12, 0);
    for (SkinSample &s : two.samples)
        s.spacing /= apart;
    const double sag = 0.8 * (1 - std::cos(std::numbers::pi / segments));
    const double gap = worstCreaseGap(solid, two.samples, two.mesh.points, two.mesh.faces);
    QVERIFY2(gap > 0.95 * sag && gap <= (1 - std::cos(std::numbers::pi / segments)),
             qPrintable(QStringLiteral("%1 against a sag of %2").arg(gap).arg(sag)));
}

// CreaseGapMeasure's parts, measured in any order or side by side, give worstCreaseGap()'s worst
// and its points beyond the bound, in the same order: on two balls whose crease ring of 400
// vertices (several parts) is pushed out a little, more in some places than others.
void TestSkinChecks::creaseGapInParts()
{
    const SkinSolid solid(twoOverlappingBalls(), 1.0);
    TwoBalls two = twoBallsMeshed(400, 12, 0);
    for (size_t v = 0; v < two.samples.size(); ++v)
        if (two.samples[v].kind == SampleKind::Crease)
            two.mesh.points[v] *= 1 + 0.1 * std::max(0.0, std::sin(0.05 * double(v)));
    OffBound serialOff{0.05, {}};
    const double serial
        = worstCreaseGap(solid, two.samples, two.mesh.points, two.mesh.faces, 0, &serialOff);
    QVERIFY(serial > 0.05);
    QVERIFY(!serialOff.points.empty());

    CreaseGapMeasure measure(solid, two.samples, two.mesh.points, two.mesh.faces);
    const size_t parts = measure.partCount();
    QVERIFY(parts > 2);
    std::vector<double> worst(parts, 0);
    std::vector<OffBound> off(parts, OffBound{0.05, {}});
    std::vector<std::thread> threads;
    // The parts from last to first, two at a time.
    for (size_t k = 0; k < parts; ++k) {
        const size_t part = parts - 1 - k;
        threads.emplace_back([&, part] { worst[part] = measure.measure(part, 0, &off[part]); });
        if (threads.size() == 2) {
            for (std::thread &t : threads)
                t.join();
            threads.clear();
        }
    }
    for (std::thread &t : threads)
        t.join();
    std::vector<Eigen::Vector3d> points;
    for (const OffBound &o : off)
        points.insert(points.end(), o.points.begin(), o.points.end());
    QCOMPARE(*std::max_element(worst.begin(), worst.end()), serial);
    QCOMPARE(points, serialOff.points);
}

void TestSkinChecks::mendWhereOff_data()
{
    QTest::addColumn<int>("segments");
    QTest::addColumn<double>("push"); // the crease ring's, out from the axis
    QTest::newRow("coarse, ring 0.08 out") << 24 << 0.08;
    QTest::newRow("fine, ring 0.08 out") << 48 << 0.08;
    QTest::newRow("fine, ring 0.15 out") << 48 << 0.15;
}

// refineWhereOff() mends a mesh where its measures found it beyond the bound: on two balls meshed
// with their crease ring pushed out (a ridge bridging the valley), the points beside the crease
// that the crease measure found beyond 0.05 (the balls' local radius is 1) come within it, and the
// mesh stays a closed, oriented 2-manifold that does not cross itself. Given no points it leaves
// the mesh as it was.
void TestSkinChecks::mendWhereOff()
{
    QFETCH(int, segments);
    QFETCH(double, push);
    const SkinSolid solid(twoOverlappingBalls(), 1.0);
    const TwoBalls two = twoBallsMeshed(segments, 12, push);
    OffBound off{0.05, {}};
    const double before
        = worstCreaseGap(solid, two.samples, two.mesh.points, two.mesh.faces, 0, &off);
    QVERIFY(!off.points.empty());

    std::vector<SkinSample> samples = two.samples;
    std::vector<Eigen::Vector3d> points = two.mesh.points;
    std::vector<SkinFace> faces = two.mesh.faces;
    refineWhereOff(solid, samples, points, faces, {}, 1.0);
    QCOMPARE(points, two.mesh.points);
    QCOMPARE(faces, two.mesh.faces);

    const RefineStats stats = refineWhereOff(solid, samples, points, faces, off.points, 1.0);
    QVERIFY(stats.splits + stats.inserted + stats.moves > 0);
    QCOMPARE(samples.size(), points.size());
    QVERIFY(verifyWatertight(points, faces, true));
    double worst = 0;
    for (const Eigen::Vector3d &q : off.points)
        worst = std::max(worst, distanceToFaces(q, points, faces));
    QVERIFY2(worst <= 0.05, qPrintable(QStringLiteral("%1 of %2").arg(worst).arg(before)));
    const double after = worstCreaseGap(solid, samples, points, faces);
    QVERIFY2(after < before, qPrintable(QStringLiteral("%1 -> %2").arg(before).arg(after)));
}

void TestSkinChecks::refineAroundSettled_data()
{
    QTest::addColumn<int>("segments");
    QTest::addColumn<double>("push");        // the crease ring's, out from the axis
    QTest::addColumn<bool>("bumpLeftAlone"); // settled, the bump gets no vertex at all
    QTest::newRow("coarse, ring 0.08 out") << 24 << 0.08 << true;
    QTest::newRow("fine, ring 0.08 out") << 48 << 0.08 << false;
    QTest::newRow("fine, ring 0.15 out") << 48 << 0.15 << false;
}

// Faces refineMesh() is told are settled are passed over in its first round of splits unless a
// change next to them reaches them: two balls meshed with their crease ring pushed out (a ridge
// over the valley, which refinement splits down onto the crease) and the first ball's pole
// pushed out too (a bump). With the faces round the pole settled, the ridge is refined as before
// and the bump less (on the coarse mesh not at all; on the fine ones the evening out of patches
// off the solid, after the splits, still refines it); with none settled, both are refined.
// Either way the mesh stays a closed, oriented 2-manifold that does not cross itself.
void TestSkinChecks::refineAroundSettled()
{
    QFETCH(int, segments);
    QFETCH(double, push);
    QFETCH(bool, bumpLeftAlone);
    const SkinSolid solid(twoOverlappingBalls(), 1.0);
    TwoBalls two = twoBallsMeshed(segments, 12, push);
    const Eigen::Vector3d pole(-1.6, 0, 0);
    std::size_t poleVertex = 0;
    for (std::size_t v = 0; v < two.mesh.points.size(); ++v)
        if ((two.mesh.points[v] - pole).norm() < (two.mesh.points[poleVertex] - pole).norm())
            poleVertex = v;
    QVERIFY((two.mesh.points[poleVertex] - pole).norm() < 1e-9);
    two.mesh.points[poleVertex] = two.samples[poleVertex].position
        = pole - Eigen::Vector3d(0.12, 0, 0);
    // Vertices the refinement added near the pole (x < -1) and near the ridge (|x| < 0.5).
    const auto refined = [&](const std::vector<char> *settled, int *nearPole, int *nearRidge) {
        std::vector<SkinSample> samples = two.samples;
        std::vector<Eigen::Vector3d> points = two.mesh.points;
        std::vector<SkinFace> faces = two.mesh.faces;
        refineMesh(solid, samples, points, faces, 1.0, nullptr, settled);
        QVERIFY(verifyWatertight(points, faces, true));
        *nearPole = *nearRidge = 0;
        for (std::size_t v = two.mesh.points.size(); v < points.size(); ++v) {
            *nearPole += points[v].x() < -1;
            *nearRidge += std::abs(points[v].x()) < 0.5;
        }
    };
    int poleAlone = 0, ridgeAlone = 0;
    refined(nullptr, &poleAlone, &ridgeAlone);
    std::vector<char> settled(two.mesh.faces.size(), 0);
    for (std::size_t f = 0; f < settled.size(); ++f) {
        const SkinFace &t = two.mesh.faces[f];
        settled[f] = two.mesh.points[size_t(t[0])].x() < -1
                     && two.mesh.points[size_t(t[1])].x() < -1
                     && two.mesh.points[size_t(t[2])].x() < -1;
    }
    int poleSettled = 0, ridgeSettled = 0;
    refined(&settled, &poleSettled, &ridgeSettled);
    QVERIFY(poleAlone > 0 && ridgeAlone > 0);
    QVERIFY2(poleSettled < poleAlone,
             qPrintable(QStringLiteral("%1 -> %2 near the pole").arg(poleAlone).arg(poleSettled)));
    if (bumpLeftAlone)
        QCOMPARE(poleSettled, 0);
    QCOMPARE(ridgeSettled, ridgeAlone);
}

void TestSkinChecks::pivotIntoHoles_data()
{
    QTest::addColumn<std::vector<Eigen::Vector3d>>("centres"); // of the holes, on the ball
    QTest::addColumn<double>("reach"); // faces with a corner this near a centre are cut
    const Eigen::Vector3d top(0, 0, 1), side(1, 0, 0);
    QTest::newRow("small hole at the top") << std::vector<Eigen::Vector3d>{top} << 0.3;
    QTest::newRow("wide hole at the side") << std::vector<Eigen::Vector3d>{side} << 0.9;
    QTest::newRow("two holes, opposite") << std::vector<Eigen::Vector3d>{side, -side} << 0.5;
    QTest::newRow("two holes that meet")
        << std::vector<Eigen::Vector3d>{top, Eigen::Vector3d(0.6, 0, 0.8)} << 0.45;
}

// pivotIntoHoles() pivots on from the rims of holes cut in a closed mesh of a ball's samples:
// over the same samples it closes them again, every sample used, so the faces are as many as
// before (2 V - 4 of a closed mesh of V vertices), and the mesh is a closed, oriented
// 2-manifold that does not cross itself.
void TestSkinChecks::pivotIntoHoles()
{
    QFETCH(std::vector<Eigen::Vector3d>, centres);
    QFETCH(double, reach);
    SkinInput in;
    in.balls = {{Eigen::Vector3d::Zero(), 1.0}};
    const SkinSolid solid(in, 1.0);
    std::vector<SkinSample> samples = sampleSurface(solid, 1.0);
    relaxSamples(solid, samples, kRepulsionRounds);
    std::vector<Eigen::Vector3d> points;
    for (const SkinSample &sample : samples)
        points.push_back(sample.position);
    const NeighbourLists neighbours = pivotNeighbours(samples, points, 1.3);
    const std::vector<SkinFace> whole = pivotBall(samples, points, neighbours, solid, 1.3);
    QVERIFY(verifyWatertight(points, whole, true));
    QCOMPARE(whole.size(), 2 * points.size() - 4);

    std::vector<SkinFace> kept;
    for (const SkinFace &f : whole)
        if (std::none_of(centres.begin(), centres.end(), [&](const Eigen::Vector3d &c) {
                return std::any_of(f.begin(), f.end(), [&](int v) {
                    return (points[size_t(v)] - c).norm() < reach;
                });
            }))
            kept.push_back(f);
    QVERIFY(kept.size() + 10 < whole.size());
    QVERIFY(!verifyWatertight(points, kept, false));
    const std::vector<SkinFace> made
        = nereid::pivotIntoHoles(samples, points, neighbours, solid, 1.3, kept);
    std::vector<SkinFace> faces = kept;
    faces.insert(faces.end(), made.begin(), made.end());
    QVERIFY(verifyWatertight(points, faces, true));
    QCOMPARE(faces.size(), whole.size());
}

void TestSkinChecks::patchWhereOff_data()
{
    mendWhereOff_data();
}

// cutPatches() and pivotIntoHoles() mend a mesh where its measures found it beyond the bound, by
// meshing it again there: on two balls meshed with their crease ring pushed out (as for
// mendWhereOff()), holes are cut round the points beside the crease that the crease measure
// found beyond 0.05, and the balls pivot into them over fresh samples of the solid, which lie in
// the holes only, half their spacing clear of the faces kept. The faces that no corner puts near
// a point stay as they were; holes the pivoting leaves are closed as after a pass, and the
// surface is closed again. (Where the new faces cross, the build opens and closes them again as
// after a pass, and its judge decides whether the patch brought the mesh nearer the solid: the
// mendedMisses() rows.) Given no points, every face is kept.
void TestSkinChecks::patchWhereOff()
{
    QFETCH(int, segments);
    QFETCH(double, push);
    SkinSolid solid(twoOverlappingBalls(), 1.0);
    TwoBalls two = twoBallsMeshed(segments, 12, push);
    for (SkinSample &sample : two.samples) // the solid's normals (the crease ring's: its own)
        sample.normal
            = sample.kind == SampleKind::Crease
                  ? Eigen::Vector3d(0, sample.position.y(), sample.position.z()).normalized()
                  : sample.dir;
    OffBound off{0.05, {}};
    worstCreaseGap(solid, two.samples, two.mesh.points, two.mesh.faces, 0, &off);
    QVERIFY(!off.points.empty());

    const PatchCut none = cutPatches(solid, two.samples, two.mesh.points, two.mesh.faces, {}, 1.0);
    QCOMPARE(none.kept, two.mesh.faces);
    QVERIFY(none.fresh.empty());
    const PatchCut cut
        = cutPatches(solid, two.samples, two.mesh.points, two.mesh.faces, off.points, 1.0);
    QVERIFY(!cut.fresh.empty());
    QVERIFY(cut.kept.size() < two.mesh.faces.size());
    for (const SkinFace &f : cut.kept) // each kept face was there
        QVERIFY(std::find(two.mesh.faces.begin(), two.mesh.faces.end(), f) != two.mesh.faces.end());
    // The fresh samples lie on the solid (lifted a little) in the holes: the mesh's vertex
    // nearest each is one no kept face uses.
    std::vector<char> keptVertex(two.mesh.points.size(), 0);
    for (const SkinFace &f : cut.kept)
        for (int v : f)
            keptVertex[size_t(v)] = 1;
    for (const SkinSample &sample : cut.fresh) {
        QVERIFY(std::abs(solid.distance(sample.position)) < 0.02);
        size_t nearest = 0;
        for (size_t v = 1; v < two.mesh.points.size(); ++v)
            if ((two.mesh.points[v] - sample.position).squaredNorm()
                < (two.mesh.points[nearest] - sample.position).squaredNorm())
                nearest = v;
        QVERIFY(!keptVertex[nearest]);
        QVERIFY(distanceToFaces(sample.position, two.mesh.points, cut.kept)
                >= 0.5 * sample.spacing);
    }

    std::vector<SkinSample> samples = two.samples;
    samples.insert(samples.end(), cut.fresh.begin(), cut.fresh.end());
    std::vector<Eigen::Vector3d> points, normals;
    for (const SkinSample &sample : samples) {
        points.push_back(sample.position);
        normals.push_back(sample.normal);
    }
    const std::vector<SkinFace> made = nereid::pivotIntoHoles(
        samples, points, pivotNeighbours(samples, points, 1.3), solid, 1.3, cut.kept);
    QVERIFY(!made.empty());
    std::vector<SkinFace> faces = cut.kept;
    faces.insert(faces.end(), made.begin(), made.end());
    // A stuck hole is closed round a centre put on the nearer ball's surface (off the other).
    const auto onNearerBall = [](const Eigen::Vector3d &p) {
        const Eigen::Vector3d centre(p.x() < 0 ? -0.6 : 0.6, 0, 0);
        return Eigen::Vector3d(centre + (p - centre).normalized());
    };
    const HoleStats holes = closeHoles(points, faces, 8, &normals, {}, onNearerBall);
    QCOMPARE(holes.unclosed, 0);
    QCOMPARE(checkTopology(points.size(), faces).boundaryEdges, 0);
}

// A mesh of a ball of radius 1 at the origin linked to one of radius r1 at (3, 0, 0), with every
// vertex on the solid: rings round the x axis along its outline (the big ball's arc, the cone's
// straight side, the small ball's arc), `segments` round each, faces outward.
testing::TestMesh linkedPairMeshed(double r1, int segments)
{
    constexpr double r0 = 1, d = 3;
    const double beta = std::asin((r0 - r1) / d); // the cone side's slope
    std::vector<Eigen::Vector2d> outline;         // (x, distance from the axis), pole to pole
    const double tangent = std::numbers::pi / 2 - beta;
    for (int k = 0; k <= 40; ++k) {
        const double a = std::numbers::pi - k * (std::numbers::pi - tangent) / 40;
        outline.emplace_back(r0 * std::cos(a), r0 * std::sin(a));
    }
    const Eigen::Vector2d from = outline.back(), to(d + r1 * std::sin(beta), r1 * std::cos(beta));
    for (int k = 1; k < 30; ++k)
        outline.push_back(from + (to - from) * (k / 30.0));
    for (int k = 0; k <= 20; ++k) {
        const double a = tangent - k * tangent / 20;
        outline.emplace_back(d + r1 * std::cos(a), r1 * std::sin(a));
    }
    testing::TestMesh m;
    const int first = m.pointAt({outline.front().x(), 0, 0});
    const int rings = int(outline.size()) - 2;
    for (int i = 1; i <= rings; ++i)
        for (int j = 0; j < segments; ++j) {
            const double phi = 2 * std::numbers::pi * j / segments;
            const Eigen::Vector2d &o = outline[size_t(i)];
            m.pointAt({o.x(), o.y() * std::cos(phi), o.y() * std::sin(phi)});
        }
    const int last = m.pointAt({outline.back().x(), 0, 0});
    const auto at
        = [&](int ring, int j) { return first + 1 + (ring - 1) * segments + j % segments; };
    for (int j = 0; j < segments; ++j) {
        m.faces.push_back({first, at(1, j + 1), at(1, j)});
        for (int i = 1; i < rings; ++i) {
            m.faces.push_back({at(i, j), at(i, j + 1), at(i + 1, j + 1)});
            m.faces.push_back({at(i, j), at(i + 1, j + 1), at(i + 1, j)});
        }
        m.faces.push_back({last, at(rings, j), at(rings, j + 1)});
    }
    if (enclosedVolume(m.points, m.faces) < 0)
        for (SkinFace &f : m.faces)
            std::swap(f[1], f[2]);
    return m;
}

void TestSkinChecks::flaringConeGap_data()
{
    QTest::addColumn<double>("r1");
    QTest::addColumn<int>("segments");
    QTest::newRow("radii 4 apart, 96 segments") << 0.25 << 96;
    QTest::newRow("radii 4 apart, 8 segments") << 0.25 << 8;
    QTest::newRow("radii 1.7 apart, 8 segments") << 0.6 << 8;
}

// worstFlaringConeGap() measures the wide end of a cone whose radii are 2 or more apart against
// the mesh, in the cone's local radius (the smaller one). Round the wide end of a mesh of few
// segments the faces cut the chords' sag under the side, 1 - cos(pi / segments) of its radius,
// which is many local radii; finely meshed, the gap is small. A cone whose radii are nearer is
// not asked, whatever the mesh: the floor comes back.
void TestSkinChecks::flaringConeGap()
{
    QFETCH(double, r1);
    QFETCH(int, segments);
    SkinInput in;
    in.balls = {{Eigen::Vector3d::Zero(), 1.0}, {Eigen::Vector3d(3, 0, 0), r1}};
    in.links = {{0, 1}};
    const SkinSolid solid(in, 1.0);
    const testing::TestMesh m = linkedPairMeshed(r1, segments);
    QVERIFY(verifyWatertight(m.points, m.faces, true));
    OffBound off{0.05, {}};
    const double gap = worstFlaringConeGap(solid, m.points, m.faces, 0.01, &off);
    const double sag = (1 - std::cos(std::numbers::pi / segments)) / r1; // at radius 1
    if (r1 * 2 > 1) {
        QCOMPARE(gap, 0.01);
    } else if (segments > 16) {
        QVERIFY2(gap < 0.05, qPrintable(QString::number(gap)));
    } else {
        // Rings are asked up to 1/200 of the way along, all but radius 1 across.
        QVERIFY2(gap > 0.5 * sag && gap <= 1.01 * sag,
                 qPrintable(QStringLiteral("%1 against a sag of %2").arg(gap).arg(sag)));
    }
    // The points further off than the bound: on the solid, and that far from every face.
    QCOMPARE(!off.points.empty(), gap > 0.05);
    for (const Eigen::Vector3d &q : off.points) {
        QVERIFY(std::abs(solid.distance(q)) < 1e-9);
        QVERIFY(distanceToFaces(q, m.points, m.faces) > 0.05 * r1 * 0.999);
    }
}

void TestSkinChecks::flaringConeGapBesideItsBall_data()
{
    QTest::addColumn<double>("depth"); // of the dent, in local radii
    QTest::newRow("dent of 0.02 local radii") << 0.02;
    QTest::newRow("dent of 0.15 local radii") << 0.15;
    QTest::newRow("dent of 0.3 local radii") << 0.3;
}

// Where a flaring cone's wide end meets its ball, the bound is still the cone's small radius's.
// The first ring of the mesh's cone side (1/30 of the way along) is pushed towards the axis:
// the measure sees the dent from the rings it asks near the ball (up to 0.8 of its depth at
// 1/25 of the way along), where the lattice alone, whose first ring lies 1/16 of the way along,
// saw an eighth of it. A shallow dent stays within the bound.
void TestSkinChecks::flaringConeGapBesideItsBall()
{
    QFETCH(double, depth);
    constexpr double r1 = 0.25;
    SkinInput in;
    in.balls = {{Eigen::Vector3d::Zero(), 1.0}, {Eigen::Vector3d(3, 0, 0), r1}};
    in.links = {{0, 1}};
    const SkinSolid solid(in, 1.0);
    testing::TestMesh m = linkedPairMeshed(r1, 96);
    // The cone's side starts at the big ball's tangent circle, x = sin(beta), and runs 30 rings.
    const double beta = std::asin((1 - r1) / 3);
    const double step = (3 + r1 * std::sin(beta) - std::sin(beta)) / 30;
    int dented = 0;
    for (Eigen::Vector3d &p : m.points)
        if (std::abs(p.x() - (std::sin(beta) + step)) < 0.25 * step) {
            const Eigen::Vector2d across(p.y(), p.z());
            const Eigen::Vector2d in2 = across * (1 - depth * r1 / across.norm());
            p.y() = in2.x();
            p.z() = in2.y();
            ++dented;
        }
    QCOMPARE(dented, 96);
    OffBound off{0.05, {}};
    const double gap = worstFlaringConeGap(solid, m.points, m.faces, 0, &off);
    QVERIFY2(gap > 0.6 * depth && gap < depth,
             qPrintable(QStringLiteral("%1 for a dent of %2").arg(gap).arg(depth)));
    QCOMPARE(!off.points.empty(), gap > 0.05);
    for (const Eigen::Vector3d &q : off.points) {
        QVERIFY(std::abs(solid.distance(q)) < 1e-9);
        QVERIFY(q.x() < std::sin(beta) + 2 * step); // beside the dent
    }
}

void TestSkinChecks::singleBall()
{
    SkinInput in;
    in.balls = {{Eigen::Vector3d(1, 2, 3), 0.7}};
    const SkinMesh m = buildSkin(in, {});
    QVERIFY(m.watertight);
    // Nothing to pay for but the chords: alpha stays at most 1 (spec), and close to it.
    QVERIFY2(m.alpha <= 1.0 && m.alpha > 0.98, qPrintable(QString::number(m.alpha)));
    QVERIFY(m.mesh.n_faces() > 100);
    QVERIFY(std::abs(m.volume / m.targetVolume - 1) < 1e-3);
    QVERIFY(std::abs(enclosedVolume(m.mesh) - m.volume) < 1e-9);
    QVERIFY(isWatertight(m.mesh));
}

void TestSkinChecks::loneBallsKeepTheirVolume_data()
{
    QTest::addColumn<int>("balls"); // unlinked, 10 apart
    QTest::addColumn<double>("resolution");
    for (const double resolution : {0.5, 0.6, 0.7, 1.0})
        for (const int balls : {1, 2})
            QTest::addRow("%d ball(s), resolution %g", balls, resolution) << balls << resolution;
}

// A lone ball's coarse mesh, its chords cutting inside the sphere, still encloses the ball's
// volume with alpha at most 1 (spec 6): at resolution 0.5 it came out 0.34% short at alpha 1
// before the samples' lift was raised where alpha alone cannot reach it (volumesearch.h).
void TestSkinChecks::loneBallsKeepTheirVolume()
{
    QFETCH(int, balls);
    QFETCH(double, resolution);
    SkinInput in;
    for (int i = 0; i < balls; ++i)
        in.balls.push_back({Eigen::Vector3d(10.0 * i, 0, 0), 1.0 - 0.5 * i});
    SkinOptions options;
    options.resolution = resolution;
    const SkinMesh m = buildSkin(in, options);
    QVERIFY(m.watertight);
    QVERIFY(m.alpha > 0 && m.alpha <= 1);
    QVERIFY2(std::abs(m.volume / m.targetVolume - 1) < 1e-3,
             qPrintable(QString::number(m.volume / m.targetVolume - 1)));
    QVERIFY(std::abs(enclosedVolume(m.mesh) - m.volume) < 1e-9 * m.targetVolume);
    QCOMPARE(int(m.mesh.n_faces()), 2 * int(m.mesh.n_vertices()) - 4 * balls);
}

void TestSkinChecks::pairOfBalls_data()
{
    QTest::addColumn<double>("r0");
    QTest::addColumn<double>("r1");
    QTest::newRow("equal") << 1.0 << 1.0;
    QTest::newRow("taper") << 1.0 << 0.3;
    QTest::newRow("extreme") << 2.0 << 0.1;
}

void TestSkinChecks::pairOfBalls()
{
    QFETCH(double, r0);
    QFETCH(double, r1);
    SkinInput in;
    in.balls = {{Eigen::Vector3d(0, 0, 0), r0}, {Eigen::Vector3d(r0 + r1, 0, 0), r1}};
    in.links = {{0, 1}};
    const SkinMesh m = buildSkin(in, {});
    QVERIFY(m.watertight);
    QVERIFY2(std::abs(m.volume / m.targetVolume - 1) < 1e-3,
             qPrintable(QString::number(m.volume / m.targetVolume)));
    // Alpha shrinks the balls to pay for the hulls' volume (spec: 0 < alpha <= 1).
    QVERIFY(m.alpha > 0.5 && m.alpha < 1.0);
}

// Ten big balls in a chain and eleven tiny ones apart: the tiny ones' median set the solid's
// grid cell, and each big ball covered over a hundred million cells of it (a build ran for
// minutes and took 10 GB before the cell was widened). The skin is made and sound.
void TestSkinChecks::bigBallsAmongTinyOnes()
{
    SkinInput in;
    for (int i = 0; i < 10; ++i) {
        in.balls.push_back({Eigen::Vector3d(4.0 * i, 0, 0), 2.0});
        if (i > 0)
            in.links.push_back({i - 1, i});
    }
    for (int k = 0; k < 11; ++k)
        in.balls.push_back({Eigen::Vector3d(10.0 + 0.1 * k, 30, 0), 0.01});
    const SkinSolid solid(in, 1.0);
    QVERIFY(solid.distance(Eigen::Vector3d(0, 0, 0)) < -1.9);
    QVERIFY(std::abs(solid.distance(Eigen::Vector3d(10.3, 30, 0.01))) < 1e-12);
    const SkinMesh m = buildSkin(in, {});
    QVERIFY(m.watertight);
    QVERIFY2(std::abs(m.volume / m.targetVolume - 1) < 1e-3,
             qPrintable(QString::number(m.volume / m.targetVolume)));
}

void TestSkinChecks::piecesOfTheSolid_data()
{
    QTest::addColumn<SkinInput>("input");
    QTest::addColumn<int>("pieces"); // of the solid at the alpha the build finds
    const auto chain = [](SkinInput &in, const Eigen::Vector3d &from, std::vector<double> radii) {
        Eigen::Vector3d centre = from;
        for (size_t i = 0; i < radii.size(); ++i) {
            if (i > 0) {
                centre.x() += radii[i - 1] + radii[i];
                in.links.push_back({int(in.balls.size()) - 1, int(in.balls.size())});
            }
            in.balls.push_back({centre, radii[i]});
        }
    };
    SkinInput apart;
    chain(apart, Eigen::Vector3d(0, 0, 0), {1.0, 0.6, 0.4});
    chain(apart, Eigen::Vector3d(6, 0, 0), {0.5, 0.3});
    QTest::newRow("two creatures apart") << apart << 2;
    // A file may arrive with unlinked balls that overlap (spec section 5): one piece.
    SkinInput overlapping;
    chain(overlapping, Eigen::Vector3d(0, 0, 0), {1.0, 0.6, 0.4});
    overlapping.balls.push_back({Eigen::Vector3d(1.2, 0.6, 0.2), 0.7});
    QTest::newRow("an unlinked ball through a chain") << overlapping << 1;
    SkinInput inside;
    chain(inside, Eigen::Vector3d(0, 0, 0), {1.0, 0.6});
    inside.balls.push_back({Eigen::Vector3d(0.1, 0.1, 0), 0.3});
    QTest::newRow("a ball inside another") << inside << 1;
    SkinInput beads;
    chain(beads, Eigen::Vector3d(0, 0, 0), {0.8, 0.8, 0.8});
    for (int k = 0; k < 4; ++k)
        beads.balls.push_back({Eigen::Vector3d(0.5 * k, 3, 0), 0.1});
    QTest::newRow("small beads beside a chain") << beads << 5;
}

// A skin has one piece for each piece of the solid: separate creatures stay separate, however
// small, and overlapping balls that no link joins are one piece (stray pieces go, tests/skin's
// solidPieces() counts the solid's).
void TestSkinChecks::piecesOfTheSolid()
{
    QFETCH(SkinInput, input);
    QFETCH(int, pieces);
    const SkinMesh m = buildSkin(input, {});
    QVERIFY(m.watertight);
    QVERIFY2(std::abs(m.volume / m.targetVolume - 1) < 1e-3,
             qPrintable(QString::number(m.volume / m.targetVolume)));
    QCOMPARE(testing::solidPieces(input, m.alpha), pieces);
    std::vector<Eigen::Vector3d> p;
    std::vector<SkinFace> f;
    meshArrays(m.mesh, &p, &f);
    const TopologyReport topology = checkTopology(p.size(), f);
    QVERIFY(topology.isClosedManifold());
    QCOMPARE(topology.isolatedVertices, 0);
    QCOMPARE(topology.components, pieces);
}

void TestSkinChecks::noPreserveVolume()
{
    SkinInput in;
    in.balls = {{Eigen::Vector3d(0, 0, 0), 1.0}, {Eigen::Vector3d(1.8, 0, 0), 0.8}};
    in.links = {{0, 1}};
    SkinOptions o;
    o.preserveVolume = false;
    o.alpha = 0.8;
    const SkinMesh m = buildSkin(in, o);
    QVERIFY(m.watertight);
    QCOMPARE(m.alpha, 0.8);
    QVERIFY(m.volume < m.targetVolume);
}

// A coarser resolution trades detail for speed: fewer faces (at least in proportion to the
// resolution), still watertight and of the target volume, and within the stand-off bound for its
// resolution (standOffBoundAt(), which grows as the chords' sag does). Held to the bound of
// resolution 1, a coarse mesh missed on every pass and came out about as fine as at 1.
void TestSkinChecks::coarserResolution_data()
{
    QTest::addColumn<int>("seed"); // -1: the octopus
    QTest::addColumn<int>("shape");
    QTest::addColumn<int>("balls");
    QTest::addColumn<bool>("independent");
    QTest::newRow("octopus") << -1 << 0 << 0 << false;
    QTest::newRow("chain") << 2000 << 0 << 18 << false;
    QTest::newRow("chain, independent radii") << 2004 << 0 << 9 << true;
    QTest::newRow("triplets, independent radii") << 2046 << 2 << 7 << true;
    QTest::newRow("quadruplets") << 7 << 3 << 12 << false;
}

void TestSkinChecks::coarserResolution()
{
    QFETCH(int, seed);
    QFETCH(int, shape);
    QFETCH(int, balls);
    QFETCH(bool, independent);
    std::optional<SkinInput> in = testing::octopus();
    if (seed >= 0)
        in = testing::evaluate(testing::randomCreature(
            std::uint64_t(seed),
            testing::CreatureShape(shape),
            balls,
            independent ? testing::RadiusSpread::Independent : testing::RadiusSpread::NearParent));
    QVERIFY(in);
    size_t atOne = 0, finer = 0; // faces at resolution 1, and at the one before
    for (const double resolution : {1.0, 0.7, 0.5}) {
        SkinOptions options;
        options.resolution = resolution;
        const SkinMesh m = buildSkin(*in, options);
        const QByteArray where = "resolution " + QByteArray::number(resolution);
        QVERIFY2(m.watertight, where);
        QVERIFY2(std::abs(m.volume / m.targetVolume - 1) < 1e-3, where);
        QVERIFY2(m.standOff <= standOffBoundAt(resolution), where);
        QVERIFY2(m.minAngle >= kAngleBound, where);
        const size_t faces = m.mesh.n_faces();
        if (atOne == 0) {
            atOne = faces;
        } else {
            QVERIFY2(faces < finer, where);
            // At least in proportion to the resolution (about its square on a large creature;
            // a small one keeps the samples of its creases and corners).
            QVERIFY2(double(faces) < 1.2 * resolution * double(atOne), where);
        }
        finer = faces;
    }
}

void TestSkinChecks::coarsestResolution_data()
{
    QTest::addColumn<double>("resolution");
    QTest::newRow("0.1") << 0.1;
    QTest::newRow("0.2") << 0.2;
    QTest::newRow("0.4") << 0.4;
}

// Asked for coarser than kCoarsestResolution, the skin is the one built at it: closed and of the
// right volume, where at 0.1 the octopus's used to have no faces and at 0.2 to enclose 3% too
// little at alpha 1.
void TestSkinChecks::coarsestResolution()
{
    QFETCH(double, resolution);
    const SkinInput in = testing::octopus();
    SkinOptions options;
    options.resolution = resolution;
    const SkinMesh m = buildSkin(in, options);
    QVERIFY(m.watertight);
    QVERIFY(isWatertight(m.mesh));
    QVERIFY2(std::abs(m.volume / m.targetVolume - 1) < 1e-3, qPrintable(QString::number(m.volume)));
    QCOMPARE(m.resolution, kCoarsestResolution);
    options.resolution = kCoarsestResolution;
    QCOMPARE(m.mesh.n_faces(), buildSkin(in, options).mesh.n_faces());
}

void TestSkinChecks::cancelled()
{
    std::atomic<bool> cancel{true};
    const SkinMesh m = buildSkin(testing::octopus(), {}, &cancel);
    QVERIFY(m.cancelled);
    QCOMPARE(int(m.mesh.n_faces()), 0);
}

// buildSkin's provisional meshes: while it samples again for a mesh that meets the bounds, it
// hands out each verified mesh that misses them by less than the ones before, complete; the
// result stays the one a build without the callback gives.
void TestSkinChecks::provisionalMeshes()
{
    // Creatures with independent radii: a thin part straight out of a big one, where the first
    // mesh misses the bound more often (seeds 1, 2, 4 and 7 of these needed another pass when
    // this was written).
    int withProvisional = 0;
    for (int i = 0; i < 8; ++i) {
        const auto cr = testing::randomCreature(1000 + std::uint64_t(i),
                                                testing::CreatureShape(i % 4),
                                                4 + i % 13,
                                                testing::RadiusSpread::Independent);
        const auto in = testing::evaluate(cr);
        QVERIFY(in);
        std::vector<SkinMesh> shown;
        const SkinMesh m
            = buildSkin(*in, {}, nullptr, [&](SkinMesh s) { shown.push_back(std::move(s)); });
        QVERIFY(!m.provisional);
        QVERIFY(int(shown.size()) <= m.remeshes); // each is followed by another pass
        double previous = std::numeric_limits<double>::infinity();
        for (const SkinMesh &s : shown) {
            QVERIFY(s.provisional);
            QVERIFY(s.watertight);
            const double miss = boundsMiss(s.standOff, s.minAngle);
            QVERIFY(miss < previous); // each misses the bounds by less than the one before
            previous = miss;
            std::vector<Eigen::Vector3d> p;
            std::vector<SkinFace> f;
            meshArrays(s.mesh, &p, &f);
            QVERIFY(verifyWatertight(p, f, true));
            QCOMPARE(qsizetype(p.size()), qsizetype(s.sampleCount));
            QVERIFY(std::abs(enclosedVolume(p, f) - s.volume) <= 1e-9 * s.volume);
            QVERIFY(std::abs(s.volume / s.targetVolume - 1) < 1e-3);
            QVERIFY(std::abs(s.minAngle - angleStats(p, f).minAngle) < 1e-6);
            // Its stand-off covers every vertex and face centre of the mesh handed out.
            const SkinSolid solid(*in, s.alpha);
            double worst = 0;
            const auto note = [&](const Eigen::Vector3d &q) {
                worst = std::max(worst, std::abs(solid.distance(q)) / solid.localRadius(q));
            };
            for (const Eigen::Vector3d &q : p)
                note(q);
            for (const SkinFace &t : f)
                note((p[size_t(t[0])] + p[size_t(t[1])] + p[size_t(t[2])]) / 3);
            QVERIFY2(worst <= s.standOff * (1 + 1e-9),
                     qPrintable(
                         QStringLiteral("creature %1: %2 > %3").arg(i).arg(worst).arg(s.standOff)));
        }
        if (!shown.empty()) {
            ++withProvisional;
            QVERIFY(m.watertight);
            // The one that misses least is returned.
            QVERIFY(boundsMiss(m.standOff, m.minAngle)
                    <= boundsMiss(shown.back().standOff, shown.back().minAngle));
        }
        const SkinMesh plain = buildSkin(*in, {});
        QCOMPARE(plain.mesh.n_faces(), m.mesh.n_faces());
        QCOMPARE(plain.alpha, m.alpha);
        QCOMPARE(plain.standOff, m.standOff);
        QCOMPARE(plain.minAngle, m.minAngle);
    }
    qInfo("%d of 8 creatures showed a provisional mesh", withProvisional);
    QVERIFY(withProvisional >= 2);
}

void TestSkinChecks::coneSpacingAsSampled_data()
{
    QTest::addColumn<double>("smallRadius");
    QTest::addColumn<double>("t");
    QTest::newRow("thin cone, fat end") << 0.1 << 0.1;
    QTest::newRow("thin cone, middle") << 0.1 << 0.5;
    QTest::newRow("thin cone, thin end") << 0.1 << 0.9;
    QTest::newRow("thick cone, middle") << 0.8 << 0.5;
}

// spacingOn() on a cone is the spacing its lattice was laid at there (the chord bound included,
// which sets it on a cone that tapers hard).
void TestSkinChecks::coneSpacingAsSampled()
{
    QFETCH(double, smallRadius);
    QFETCH(double, t);
    SkinInput in;
    in.balls = {{Eigen::Vector3d(0, 0, 0), 1.0}, {Eigen::Vector3d(3, 0, 0), smallRadius}};
    in.links = {{0, 1}};
    SkinSolid solid(in, 1.0);
    const int cone = solid.ballCount();
    QVERIFY(solid.isCone(cone));
    const std::vector<SkinSample> samples = sampleSurface(solid, 1.0);
    // The cone's lattice sample nearest its generatrix at parameter t.
    const SkinSample *nearest = nullptr;
    for (const SkinSample &sample : samples)
        if (sample.kind == SampleKind::Cone && sample.prim == cone
            && (!nearest || std::abs(sample.t - t) < std::abs(nearest->t - t)))
            nearest = &sample;
    QVERIFY(nearest);
    const double expected = spacingOn(solid, cone, nearest->position, 1.0);
    QVERIFY2(
        std::abs(nearest->spacing - expected) <= 1e-6 * expected,
        qPrintable(
            QStringLiteral("sampled at %1, spacingOn %2").arg(nearest->spacing).arg(expected)));
}

void TestSkinChecks::finerBesideThinPrimitive_data()
{
    QTest::addColumn<double>("crossingRadius");
    QTest::addColumn<bool>("finer");
    QTest::newRow("thin cone across the ball") << 0.08 << true;
    QTest::newRow("thick cone across the ball") << 0.6 << false;
}

// Where a thin primitive crosses a big ball's surface, the ball's lattice is halved near it (the
// local radius there is the thin one's); a thick one leaves it alone.
void TestSkinChecks::finerBesideThinPrimitive()
{
    QFETCH(double, crossingRadius);
    QFETCH(bool, finer);
    SkinInput in;
    // A cone between two balls, not linked to the big one, piercing its surface at (1, 0, 0).
    in.balls = {{Eigen::Vector3d(0, 0, 0), 1.0},
                {Eigen::Vector3d(0.6, 0, 0), crossingRadius},
                {Eigen::Vector3d(1.6, 0, 0), crossingRadius}};
    in.links = {{1, 2}};
    SkinSolid solid(in, 1.0);
    const double ballSpacing = spacingOn(solid, 0, Eigen::Vector3d(1, 0, 0), 1.0);
    const int cone = solid.ballCount();
    int near = 0, nearFiner = 0, farFiner = 0;
    double worstLift = 0; // a sample's lift off the ball against the lift its spacing calls for
    for (const SkinSample &sample : sampleSurface(solid, 1.0)) {
        if (sample.kind != SampleKind::Ball || sample.prim != 0)
            continue;
        const double lift = solid.primitiveDistance(0, sample.position);
        const double radius = solid.primitiveRadius(0);
        worstLift
            = std::max(worstLift, lift * radius / (kBallLift * sample.spacing * sample.spacing));
        const double gap = std::abs(solid.primitiveDistance(cone, sample.position));
        const bool halved = sample.spacing < 0.75 * ballSpacing;
        if (gap < ballSpacing) {
            ++near;
            nearFiner += halved;
        } else if (gap > 3 * ballSpacing) {
            farFiner += halved;
        }
    }
    QVERIFY(near > 0);
    QCOMPARE(farFiner, 0);
    // The lift balances the chord error, which goes as the spacing squared: a finer sample
    // stands as far off as its own spacing calls for, not its parent's (the lattice's actual
    // area per point makes it a few percent more than the nominal spacing says).
    QVERIFY2(worstLift < 1.1,
             qPrintable(QStringLiteral("lift %1 of its spacing's").arg(worstLift)));
    // Near a thin one, the samples are the finer ones (a lattice point and its middle child
    // coincide, and the thinning may keep either).
    if (finer)
        QVERIFY2(nearFiner >= 0.8 * near,
                 qPrintable(QStringLiteral("%1 of %2 finer").arg(nearFiner).arg(near)));
    else
        QCOMPARE(nearFiner, 0);
}

void TestSkinChecks::finerWhereMissed_data()
{
    QTest::addColumn<int>("calls");
    QTest::addColumn<double>("detail");
    QTest::newRow("once") << 1 << kDetailStep;
    QTest::newRow("twice") << 2 << kDetailStep * kDetailStep;
    QTest::newRow("four times: no finer than the most") << 4 << kMostDetail;
}

// sampleFinerNear() makes the primitives near a miss finer, and only those: of two balls far
// apart, the one a point on its surface lies on is sampled at its detail's times the resolution
// (spacing over the detail, samples by its square) and the other as before.
void TestSkinChecks::finerWhereMissed()
{
    QFETCH(int, calls);
    QFETCH(double, detail);
    SkinInput in;
    in.balls = {{Eigen::Vector3d(0, 0, 0), 1.0}, {Eigen::Vector3d(5, 0, 0), 0.5}};
    SkinSolid solid(in, 1.0);
    const auto perBall = [&](int ball, double *spacing) {
        int count = 0;
        for (const SkinSample &sample : sampleSurface(solid, 1.0))
            if (sample.prim == ball) {
                ++count;
                *spacing = sample.spacing;
            }
        return count;
    };
    double spacing0 = 0, spacing1 = 0;
    const int before0 = perBall(0, &spacing0), before1 = perBall(1, &spacing1);
    for (int k = 0; k < calls; ++k)
        sampleFinerNear(solid, {Eigen::Vector3d(0, 1, 0)});
    QCOMPARE(solid.detail(0), detail);
    QCOMPARE(solid.detail(1), 1.0);
    double finer0 = 0, finer1 = 0;
    const int after0 = perBall(0, &finer0), after1 = perBall(1, &finer1);
    QCOMPARE(after1, before1);
    QCOMPARE(finer1, spacing1);
    QVERIFY(std::abs(finer0 * detail / spacing0 - 1) < 1e-9);
    QVERIFY(std::abs(spacingOn(solid, 0, Eigen::Vector3d(0, 1, 0), 1.0) - finer0) < 1e-12);
    const double ratio = double(after0) / before0;
    QVERIFY2(std::abs(ratio / (detail * detail) - 1) < 0.1,
             qPrintable(QStringLiteral("%1 -> %2 samples").arg(before0).arg(after0)));
}

void TestSkinChecks::noLiftedSampleOverSeam_data()
{
    QTest::addColumn<double>("thinRadius");
    QTest::newRow("cone 7 times thinner") << 0.15;
    QTest::newRow("cone 3 times thinner") << 0.33;
    QTest::newRow("cone as thick") << 1.0;
}

// A big ball's samples stand on its surface only where no neighbour covers it: past the circle
// where a thin linked cone leaves the ball, the ball's surface is inside the cone, and a sample
// there lifted off the ball would sit off the solid by the ball's lift (several of the cone's
// local radii). Asked of the sampling and of repulsion.
void TestSkinChecks::noLiftedSampleOverSeam()
{
    QFETCH(double, thinRadius);
    const int cone = 2;
    // The cone in a dozen directions, each crossing the ball's lattice differently.
    for (int k = 0; k < 12; ++k) {
        const double z = 1 - (2 * k + 1) / 12.0;
        const double rho = std::sqrt(1 - z * z);
        const Eigen::Vector3d dir(rho * std::cos(2.4 * k), rho * std::sin(2.4 * k), z);
        SkinInput in;
        in.balls = {{Eigen::Vector3d(0, 0, 0), 1.0}, {(1.0 + thinRadius) * dir, thinRadius}};
        in.links = {{0, 1}};
        const double alpha = 1.0 - 0.015 * k;
        SkinSolid solid(in, alpha);
        std::vector<SkinSample> samples = sampleSurface(solid, 1.0);
        int checked = 0;
        const auto overSeam = [&] {
            int over = 0;
            for (const SkinSample &s : samples) {
                if (s.kind != SampleKind::Ball || s.prim != 0)
                    continue;
                ++checked;
                const double lift = s.lift * solid.primitiveRadius(0);
                const Eigen::Vector3d base = s.position - lift * s.normal;
                over += solid.primitiveDistance(cone, base) < -1e-9;
            }
            return over;
        };
        QCOMPARE(overSeam(), 0);
        relaxSamples(solid, samples, kRepulsionRounds);
        QCOMPARE(overSeam(), 0);
        QVERIFY(checked > 100);
    }
}

// What mendedMisses()' creatures missed.
constexpr int kSolidToMesh = 0, kMeshToSolid = 1, kAngle = 2;

void TestSkinChecks::mendedMisses_data()
{
    QTest::addColumn<int>("seed");
    QTest::addColumn<int>("shape");
    QTest::addColumn<int>("balls");
    QTest::addColumn<int>("missed");      // what missed: kSolidToMesh, kMeshToSolid or kAngle
    QTest::addColumn<bool>("nearParent"); // radii near their parents' (else independent)
    QTest::addColumn<int>("pose");        // the property tests' pose: 0, or 1 (reposed)
    // Where two sheets of the mesh touch in one vertex, each keeps its own copy, pulled a little
    // into its own fan. A fan of long edges round a thin cone's vertex has its centre well inside
    // the solid, and the pull keeps to the surface's tangent plane. A tiny ball on a big one
    // (0.12 against 1.78): a copy was pulled 0.085 local radii off the solid.
    QTest::newRow("pinch: tiny ball on a big one") << 2405 << 1 << 5 << kMeshToSolid << false << 0;
    // A cone 0.22 -> 1.38: the same beside its wide end, 0.057.
    QTest::newRow("pinch: flaring cone") << 2375 << 3 << 14 << kMeshToSolid << false << 0;
    // worstCreaseGap() asks beside a crease half way between its vertices too, where the mesh
    // bridged a notch unseen by the build: 0.065 and 0.051 local radii.
    QTest::newRow("crease notch between vertices") << 1025 << 1 << 16 << kSolidToMesh << false << 0;
    QTest::newRow("crease notch beside a ball's seam")
        << 2354 << 2 << 6 << kSolidToMesh << false << 0;
    // A mesh still beyond the bounds after the passes is meshed again round where it misses
    // (cutPatches(), pivotIntoHoles()) before it is refined there: 0.081, 0.063 and 0.099 local
    // radii before.
    QTest::newRow("patch: pit among three cones") << 2455 << 3 << 16 << kMeshToSolid << false << 0;
    QTest::newRow("patch: beside a flaring cone") << 2659 << 3 << 12 << kMeshToSolid << false << 0;
    QTest::newRow("patch: crease of a thin cone") << 1097 << 1 << 10 << kSolidToMesh << false << 0;
    // worstCreaseGap() walks along the crease to the next crease vertex: the mesh cut across
    // the valley between two crease vertices far apart, unseen by the build (0.078 and 0.077
    // local radii).
    QTest::newRow("crease gap between sparse vertices")
        << 5081 << 1 << 15 << kSolidToMesh << false << 0;
    QTest::newRow("crease gap by a flaring cone") << 1581 << 1 << 12 << kSolidToMesh << false << 0;
    // worstCreaseGap() asks across a crease from a fifth of the thinner primitive's spacing
    // (0.067 local radii beside a cone 0.27 -> 0.71), and half way between two steps of its walk
    // where either found the mesh near the worst so far (0.060 beside a cone 0.19 -> 1.60).
    QTest::newRow("across a flaring cone's crease")
        << 2649 << 1 << 15 << kSolidToMesh << false << 0;
    QTest::newRow("crease gap between two steps") << 1233 << 1 << 16 << kSolidToMesh << false << 0;
    // worstFlaringConeGap() asks close to a flaring cone's wide end: 0.054 beside its big ball.
    QTest::newRow("flaring cone beside its ball") << 2596 << 0 << 14 << kSolidToMesh << false << 0;
    // worstCreaseGap() asks the corner where a crease walk meets a third primitive, the bottom of
    // a pit: 0.060 there, among three cones of a triplet (random creature 1379 at its second pose).
    QTest::newRow("pit at a crease's corner") << 2379 << 3 << 6 << kSolidToMesh << true << 1;
    // Where every other mend fails, patches sampled several times finer: a 30-ball creature's
    // mesh bridged a gap of 0.1 between two cones that share no ball, 0.070 local radii out.
    QTest::newRow("finer patch: gap between parts")
        << 1023 << 3 << 30 << kMeshToSolid << false << 0;
    // Where only angles miss, a mend patches round the slivers: a 60-ball creature kept a
    // triangle of 4.5 degrees.
    QTest::newRow("sliver patch") << 1009 << 1 << 60 << kAngle << false << 0;
    // So is a pass whose angles alone miss: its detail pass met the distance bound but for a
    // triangle of 3.2 degrees, and the build kept another pass's mesh, 0.068 local radii out.
    QTest::newRow("sliver patch in a pass") << 4113 << 1 << 10 << kMeshToSolid << false << 0;
    // Where the thinnest triangle misses by more than the distance does, mends go to the slivers
    // too: every mend of a 60-ball creature, each only where it stood off (0.082 local radii at
    // worst), was taken back, since none could mend its triangle of 1.15 degrees.
    QTest::newRow("mends at the slivers too") << 1025 << 1 << 60 << kAngle << false << 0;
    // Where every mend is taken back, a patch kept and mended again where it misses: 0.083 local
    // radii out before; its first patch missed by more (0.27), and a patch of that met the bound.
    QTest::newRow("patch mended again") << 4170 << 2 << 15 << kMeshToSolid << false << 0;
    // The same, the first step a refining mend: 0.056 local radii out before.
    QTest::newRow("refined, then patched") << 1201 << 1 << 10 << kMeshToSolid << false << 0;
    // Its refining mends bounded, it meets the bound with 25 030 faces: 0.066 local radii out
    // before (and 0.035 with 355 226 faces, unbounded: see mendsKeepTheMeshSmall()).
    QTest::newRow("bounded refining") << 1278 << 2 << 9 << kMeshToSolid << false << 1;
    // A refining mend gives the solid's point nearest its centre to a face off the solid that
    // is too long for its spacing too: faces bridging a gap of about 0.1 local radii between a
    // thin cone and a big one that share no ball stood 0.055 local radii off (at pose 1).
    QTest::newRow("refining mend: long face off") << 2385 << 1 << 11 << kMeshToSolid << false << 1;
    // Six rounds of mends, not four: the fourth met the distance bound and left a triangle of
    // 4.8 degrees, which a fifth patched round.
    QTest::newRow("a fifth round of mends") << 2478 << 2 << 13 << kAngle << false << 0;
}

// Creatures (most with independent radii) whose mesh missed one of the bounds, by a
// mechanism since mended: that bound is met now, measured by the tests' own exact distance.
void TestSkinChecks::mendedMisses()
{
    QFETCH(int, seed);
    QFETCH(int, shape);
    QFETCH(int, balls);
    QFETCH(int, missed);
    QFETCH(bool, nearParent);
    QFETCH(int, pose);
    testing::Creature cr = testing::randomCreature(std::uint64_t(seed),
                                                   testing::CreatureShape(shape),
                                                   balls,
                                                   nearParent ? testing::RadiusSpread::NearParent
                                                              : testing::RadiusSpread::Independent);
    if (pose == 1)
        if (auto other = testing::secondPose(cr, std::uint64_t(seed - 1000)))
            cr = *other;
    const std::optional<SkinInput> in = testing::evaluate(cr);
    QVERIFY(in);
    const SkinMesh m = buildSkin(*in, {});
    QVERIFY(m.watertight);
    std::vector<Eigen::Vector3d> points;
    std::vector<SkinFace> faces;
    meshArrays(m.mesh, &points, &faces);
    if (missed == kAngle) {
        const double smallest = angleStats(points, faces).minAngle;
        QVERIFY2(smallest >= 5, qPrintable(QString::number(smallest)));
        return;
    }
    const testing::SkinDistance d = testing::skinDistance(SkinSolid(*in, m.alpha), points, faces);
    const double side = missed == kMeshToSolid ? d.meshToSolid : d.solidToMesh;
    QVERIFY2(side <= 0.05, qPrintable(QString::number(side)));
}

// A refining mend refines the whole mesh again, and a creature of 9 balls (278 of the independent
// radii, at its second pose) was left 355 226 faces by two-step mends begun by one, before
// kMostMendGrowth bounded them. Its first verified mesh has 3 538; the mended one is held to ten
// times that.
void TestSkinChecks::mendsKeepTheMeshSmall()
{
    testing::Creature cr = testing::randomCreature(
        1278, testing::CreatureShape(2), 9, testing::RadiusSpread::Independent);
    if (auto other = testing::secondPose(cr, 278))
        cr = *other;
    const std::optional<SkinInput> in = testing::evaluate(cr);
    QVERIFY(in);
    SkinOptions once;
    once.retryForBounds = false;
    const SkinMesh first = buildSkin(*in, once);
    const SkinMesh mended = buildSkin(*in, {});
    QVERIFY(first.watertight && mended.watertight);
    QVERIFY(mended.mends > 0);
    QVERIFY2(mended.mesh.n_faces() <= 10 * first.mesh.n_faces(),
             qPrintable(QStringLiteral("%1 faces, first %2")
                            .arg(mended.mesh.n_faces())
                            .arg(first.mesh.n_faces())));
}

void TestSkinChecks::exportFormats_data()
{
    QTest::addColumn<QString>("suffix");
    QTest::addColumn<bool>("openMeshLogs"); // does OpenMesh's own writer log its progress?
    QTest::newRow("obj") << QStringLiteral("obj") << true;
    QTest::newRow("ply") << QStringLiteral("ply") << false;
    QTest::newRow("stl") << QStringLiteral("stl") << true;
    QTest::newRow("off") << QStringLiteral("off") << false;
}

void TestSkinChecks::exportFormats()
{
    QFETCH(QString, suffix);
    QFETCH(bool, openMeshLogs);
    SkinInput in;
    in.balls = {{Eigen::Vector3d(0, 0, 0), 1.0}};
    const SkinMesh m = buildSkin(in, {});
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("skin.") + suffix);
    // OpenMesh's writers log their progress to omlog ("[OBJWriter] : write file"), which would
    // reach the terminal beside nereid-cli's own messages; the export keeps it quiet.
    std::ostringstream &log = openMeshLog();
    log.str({});
    OpenMesh::IO::write_mesh(m.mesh,
                             dir.filePath(QStringLiteral("direct.") + suffix).toStdString());
    QCOMPARE(!log.str().empty(), openMeshLogs);
    log.str({});
    QString error;
    const bool written = exportMesh(m.mesh, path, &error);
    QVERIFY2(written, qPrintable(error));
    QVERIFY(QFileInfo(path).size() > 1000);
    QCOMPARE(log.str(), std::string());
    QVERIFY(omlog().is_enabled()); // and leaves it as it was
}

void TestSkinChecks::exportErrors()
{
    SkinInput in;
    in.balls = {{Eigen::Vector3d(0, 0, 0), 1.0}};
    const SkinMesh m = buildSkin(in, {});
    QString error;
    QVERIFY(!exportMesh(m.mesh, QStringLiteral("/tmp/skin.xyz"), &error));
    QVERIFY(error.contains(QStringLiteral("skin.xyz")));
    QVERIFY(!exportMesh(m.mesh, QStringLiteral("/nonexistent-folder/skin.obj"), &error));
    QVERIFY(error.contains(QStringLiteral("/nonexistent-folder")));
    QTemporaryDir dir;
    const QString folder = dir.filePath(QStringLiteral("folder.obj"));
    QVERIFY(QDir().mkdir(folder));
    QVERIFY(!exportMesh(m.mesh, folder, &error));
    QVERIFY(error.contains(folder) && error.contains(QStringLiteral("folder;")));
    // Where OpenMesh's writer itself fails (nothing can be created in /proc, not even by root),
    // its own line stays off the terminal: the error says it once.
    std::ostringstream &errors = openMeshErrors();
    errors.str({});
    QVERIFY(!exportMesh(m.mesh, QStringLiteral("/proc/skin.obj"), &error));
    QVERIFY(error.contains(QStringLiteral("/proc/skin.obj")));
    QCOMPARE(errors.str(), std::string());
    QVERIFY(omerr().is_enabled());
}

// The text formats keep every point as the binary ones do (a float's worth), at any size: the
// OFF writer printed 6 significant digits and the OBJ writer 6 decimals, which moved the octopus's
// points by up to 5e-6 and kept 3 or 4 digits of a creature a hundredth of a unit long.
void TestSkinChecks::exportKeepsTheDigits_data()
{
    QTest::addColumn<QString>("suffix");
    QTest::addColumn<double>("scale");
    QTest::addColumn<double>("offset");
    for (const char *suffix : {"obj", "off", "ply", "stl"}) {
        const QString format = QString::fromLatin1(suffix);
        QTest::addRow("%s, octopus-sized", suffix) << format << 7.0 << 0.0;
        QTest::addRow("%s, a hundredth", suffix) << format << 0.01 << 0.0;
        QTest::addRow("%s, a thousand", suffix) << format << 1000.0 << 0.0;
        QTest::addRow("%s, far away", suffix) << format << 1.0 << 300.0;
    }
}

void TestSkinChecks::exportKeepsTheDigits()
{
    QFETCH(QString, suffix);
    QFETCH(double, scale);
    QFETCH(double, offset);
    SkinInput in;
    in.balls = {{Eigen::Vector3d(offset, -offset, 0.5 * offset), 0.6 * scale},
                {Eigen::Vector3d(offset + scale, -offset, 0.5 * offset), 0.4 * scale}};
    in.links = {{0, 1}};
    const SkinMesh m = buildSkin(in, {});
    QVERIFY(m.watertight);
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("skin.") + suffix);
    QString error;
    QVERIFY2(exportMesh(m.mesh, path, &error), qPrintable(error));
    SkinTriMesh back;
    QVERIFY(OpenMesh::IO::read_mesh(back, path.toStdString()));
    QCOMPARE(back.n_faces(), m.mesh.n_faces());
    double size = 0;
    for (const auto v : m.mesh.vertices())
        size = std::max(size, m.mesh.point(v).max_abs());
    // A float's rounding of the largest coordinate, and a little more for the digits printed.
    const double tolerance = 2.0 * size * std::numeric_limits<float>::epsilon();
    double worst = 0;
    for (const auto f : m.mesh.faces()) {
        auto written = m.mesh.cfv_begin(f);
        for (const auto v : back.fv_range(back.face_handle(f.idx()))) {
            worst = std::max(worst, (back.point(v) - m.mesh.point(*written)).max_abs());
            ++written;
        }
    }
    QVERIFY2(worst <= tolerance,
             qPrintable(QStringLiteral("a point moved %1, against %2").arg(worst).arg(tolerance)));
}

// The enclosed volume of a closed mesh does not depend on where it lies: summed from the origin,
// the tetrahedra of a sphere 10^6 away were products of 10^12 that cancelled to its volume of
// about 4, losing all but a few of its digits.
void TestSkinChecks::volumeFarFromTheOrigin_data()
{
    QTest::addColumn<double>("offset");
    QTest::newRow("at the origin") << 0.0;
    QTest::newRow("10^3 away") << 1e3;
    QTest::newRow("10^6 away") << 1e6;
    QTest::newRow("10^9 away") << 1e9;
}

void TestSkinChecks::volumeFarFromTheOrigin()
{
    QFETCH(double, offset);
    testing::TestMesh sphere = testing::uvSphere(24, 48);
    const double volume = enclosedVolume(sphere.points, sphere.faces);
    QVERIFY(volume > 4.0);
    for (Eigen::Vector3d &p : sphere.points)
        p += Eigen::Vector3d(offset, -2 * offset, 3 * offset);
    // Moving the points rounds them to the spacing of doubles there: 1e-7 at 10^9.
    const double rounding = 1e-15 * std::max(1.0, offset) * 100;
    QVERIFY2(std::abs(enclosedVolume(sphere.points, sphere.faces) - volume)
                 <= 1e-12 * volume + rounding,
             qPrintable(QString::number(enclosedVolume(sphere.points, sphere.faces) - volume)));
}

// A creature far from the origin gets the skin it gets at the origin, moved there: watertight,
// of the target volume, on the solid. 10^5 away the build found alpha 3% off, for a mesh
// enclosing 0.4% too little (the octopus), and pivoting left twice the holes.
void TestSkinChecks::skinFarFromTheOrigin_data()
{
    QTest::addColumn<double>("offset");
    QTest::newRow("10^3 away") << 1e3;
    QTest::newRow("10^5 away") << 1e5;
    QTest::newRow("10^7 away") << 1e7;
}

void TestSkinChecks::skinFarFromTheOrigin()
{
    QFETCH(double, offset);
    const auto near = testing::evaluate(testing::randomCreature(
        1002, testing::CreatureShape(2), 10, testing::RadiusSpread::Independent));
    QVERIFY(near);
    const SkinMesh here = buildSkin(*near, {});
    QVERIFY(here.watertight);
    SkinInput far = *near;
    const Eigen::Vector3d by(offset, -0.5 * offset, 0.25 * offset);
    for (SkinBall &b : far.balls)
        b.center += by;
    std::vector<SkinMesh> shown;
    const SkinMesh there
        = buildSkin(far, {}, nullptr, [&](SkinMesh s) { shown.push_back(std::move(s)); });
    QVERIFY(there.watertight);
    QVERIFY2(std::abs(there.volume / there.targetVolume - 1) < 1e-3,
             qPrintable(QString::number(there.volume / there.targetVolume - 1)));
    // Not the same mesh (the points differ in their last bits, and so do the samples), so not
    // quite the same alpha either.
    QVERIFY2(std::abs(there.alpha - here.alpha) < 2e-3,
             qPrintable(QStringLiteral("%1 against %2").arg(there.alpha).arg(here.alpha)));
    std::vector<Eigen::Vector3d> p;
    std::vector<SkinFace> f;
    meshArrays(there.mesh, &p, &f);
    QVERIFY(verifyWatertight(p, f, true));
    QVERIFY(std::abs(enclosedVolume(p, f) - there.volume) <= 1e-6 * there.volume);
    // Every vertex of it, and of each mesh shown while it was built, lies where the creature
    const auto worstOff = [&](const SkinMesh &m) {
        const SkinSolid solid(far, m.alpha);
        double worst = 0;
        for (const auto v : m.mesh.vertices()) {
            const auto &q = m.mesh.point(v);
            const Eigen::Vector3d x(q[0], q[1], q[2]);
            worst = std::max(worst, std::abs(solid.distance(x)) / solid.localRadius(x));
        }
        return worst;
    };
    // is, on its solid: as near as the build's own measure says, which covers every vertex.
    QVERIFY2(worstOff(there) <= there.standOff + 1e-6,
             qPrintable(QStringLiteral("%1 against %2").arg(worstOff(there)).arg(there.standOff)));
    for (const SkinMesh &s : shown)
        QVERIFY(worstOff(s) <= s.standOff + 1e-6);
}

void TestSkinChecks::octopusIsValid()
{
    const SkinInput in = testing::octopus();
    // The generator itself must be collision-free.
    for (size_t i = 0; i < in.balls.size(); ++i)
        for (size_t j = i + 1; j < in.balls.size(); ++j) {
            bool linked = false;
            for (const auto &[a, b] : in.links)
                linked = linked || (size_t(a) == i && size_t(b) == j)
                         || (size_t(a) == j && size_t(b) == i);
            const double d = (in.balls[i].center - in.balls[j].center).norm();
            const double rr = in.balls[i].radius + in.balls[j].radius;
            if (linked)
                QVERIFY(std::abs(d - rr) < 1e-9);
            else
                QVERIFY2(d >= rr - 1e-4 * std::min(in.balls[i].radius, in.balls[j].radius),
                         qPrintable(QStringLiteral("%1 %2").arg(i).arg(j)));
        }
    const SkinMesh m = buildSkin(in, {});
    qInfo("octopus: %zu balls, %zu vertices, %zu faces, %.1f ms, alpha %.4f, volume error %.2e, "
          "watertight %d, holes %d, remeshes %d",
          in.balls.size(),
          m.mesh.n_vertices(),
          m.mesh.n_faces(),
          m.ms,
          m.alpha,
          m.volume / m.targetVolume - 1,
          int(m.watertight),
          m.holesClosed,
          m.remeshes);
    QVERIFY(m.watertight);
    QVERIFY(std::abs(m.volume / m.targetVolume - 1) < 1e-3);
}

QTEST_GUILESS_MAIN(TestSkinChecks)
#include "tst_skinchecks.moc"
