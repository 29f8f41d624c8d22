// The skin of every built-in creature (resources/creatures) over its whole cycle: at frames
// spread evenly over the document's range (at most kMaxFrames of them), the skin is
// watertight (checked independently of its own flag, in one piece for each of the solid's) and
// encloses the target volume within 0.1%. Frames are visited in order with the previous frame's
// alpha as the hint, as the editor and `nereid-cli skin --frames` do. NEREID_SKIN_FRAME_STEP
// overrides the frame step.
// On every other frame the further bounds are measured: every vertex, face centre and
// dense point of the exact solid within 5% of the local radius of the other surface, and no
// angle under 5 degrees. They do not hold on every frame yet (all but one or two): the count
// is printed, and held to the floors of the property test (no point further than 0.5 local
// radii, fewer than one triangle in 10 000 under 5 degrees). NEREID_SKIN_VERBOSE says where the
// worst points of each frame that misses lie.

#include "model/documentio.h"
#include "model/kinematics.h"
#include "skin/buildskin.h"
#include "skin/meshchecks.h"
#include "skin/poseinput.h"
#include "tests/skin/skindistance.h"
#include "tests/skin/solidpieces.h"
#include "tests/support/builtincreatures.h"

#include <QElapsedTimer>
#include <QtTest>

#include <cmath>

using namespace nereid;

namespace {

// Frames built per creature at most: every frame of the cycle (about 50 s in all on the 2-core
// machine); under AddressSanitizer, which is about 3x slower, 4 spread evenly over the cycle.
#if defined(__SANITIZE_ADDRESS__)
constexpr int kMaxFrames = 4;
#else
constexpr int kMaxFrames = 100000;
#endif
// The distance to the exact solid is measured on every kDistanceEvery-th frame built (about a
// second per frame on the jellyfish), and held to kWorstDistance local radii.
#if defined(__SANITIZE_ADDRESS__)
constexpr int kDistanceEvery = 1;
#else
constexpr int kDistanceEvery = 2;
#endif
constexpr double kWorstDistance = 0.5;

} // namespace

class TestExampleSkins : public QObject
{
    Q_OBJECT

private slots:
    void everyFrame_data();
    void everyFrame();
    void coarseResolution_data();
    void coarseResolution();
};

void TestExampleSkins::everyFrame_data()
{
    QTest::addColumn<QString>("path");
    const QStringList paths = test::builtInCreatures();
    QVERIFY(paths.size() >= 5);
    for (const QString &path : paths)
        QTest::newRow(qPrintable(QFileInfo(path).completeBaseName())) << path;
}

void TestExampleSkins::everyFrame()
{
    QFETCH(QString, path);
    const LoadResult loaded = loadDocument(path);
    QVERIFY2(loaded.document, qPrintable(loaded.error));
    const DocumentData &data = *loaded.document;
    QVERIFY(data.lastFrame >= data.firstFrame);
    const int wholeFrames = int(std::floor(data.lastFrame) - std::ceil(data.firstFrame)) + 1;
    const int step = qEnvironmentVariableIsSet("NEREID_SKIN_FRAME_STEP")
                         ? std::max(1, qEnvironmentVariableIntValue("NEREID_SKIN_FRAME_STEP"))
                         : std::max(1, (wholeFrames + kMaxFrames - 1) / kMaxFrames);

    QElapsedTimer timer;
    timer.start();
    SkinOptions options;
    Pose pose;
    int frames = 0;
    double worstVolume = 0, totalMs = 0;
    size_t faces = 0;
    int measured = 0, meeting = 0;
    double worstMesh = 0, worstSolid = 0, smallestAngle = 180;
    size_t triangles = 0, thinTriangles = 0;
    // Whole frames of the range, and its last frame even when the step skips it.
    std::vector<double> visit;
    for (double frame = std::ceil(data.firstFrame); frame <= data.lastFrame; frame += step)
        visit.push_back(frame);
    if (visit.empty() || visit.back() < data.lastFrame)
        visit.push_back(data.lastFrame);
    for (double frame : visit) {
        evaluatePoseInto(pose, data.graph, frame);
        const SkinInput in = skinInputFromPose(data.graph, pose);
        const double hint = options.alphaHint;
        const SkinMesh m = buildSkin(in, options);
        options.alphaHint = m.alpha;
        ++frames;
        totalMs += m.ms;
        faces = m.mesh.n_faces();

        std::vector<Eigen::Vector3d> points;
        std::vector<SkinFace> meshFaces;
        meshArrays(m.mesh, &points, &meshFaces);
        const TopologyReport topology = checkTopology(points.size(), meshFaces);
        const bool closed = meshFaces.size() >= 4 && topology.isClosedManifold()
                            && topology.isolatedVertices == 0;
        const bool outward = enclosedVolume(points, meshFaces) > 0;
        const int crossings = countSelfIntersections(points, meshFaces, 10);
        const int pieces = testing::solidPieces(in, m.alpha);
        QVERIFY2(closed && outward && crossings == 0 && topology.components == pieces,
                 qPrintable(QStringLiteral("frame %1: closed manifold without isolated vertices "
                                           "%2, outward %3, %4 crossing pairs, %5 pieces for the "
                                           "solid's %6")
                                .arg(frame)
                                .arg(closed)
                                .arg(outward)
                                .arg(crossings)
                                .arg(topology.components)
                                .arg(pieces)));
        QVERIFY2(m.watertight,
                 qPrintable(QStringLiteral("frame %1: flag says not watertight").arg(frame)));
        const double volumeError = std::abs(m.volume / m.targetVolume - 1);
        worstVolume = std::max(worstVolume, volumeError);
        QVERIFY2(
            volumeError < 1e-3,
            qPrintable(QStringLiteral("frame %1: volume error %2").arg(frame).arg(volumeError)));
        QVERIFY2(
            std::abs(enclosedVolume(points, meshFaces) / m.targetVolume - 1) < 1e-3,
            qPrintable(QStringLiteral("frame %1: the mesh itself misses the volume").arg(frame)));
        if ((frames - 1) % kDistanceEvery != 0)
            continue;
        // The bounds, measured (see the top of the file).
        const SkinSolid solid(in, m.alpha);
        const testing::SkinDistance d = testing::skinDistance(solid, points, meshFaces);
        const AngleStats angles = angleStats(points, meshFaces);
        ++measured;
        triangles += meshFaces.size();
        thinTriangles += size_t(angles.histogram[0]);
        worstMesh = std::max(worstMesh, d.meshToSolid);
        worstSolid = std::max(worstSolid, d.solidToMesh);
        smallestAngle = std::min(smallestAngle, angles.minAngle);
        const bool meets = d.meshToSolid <= 0.05 && d.solidToMesh <= 0.05 && angles.minAngle >= 5;
        meeting += meets ? 1 : 0;
        if (!meets && qEnvironmentVariableIsSet("NEREID_SKIN_VERBOSE"))
            qInfo("frame %g (skinprobe PROBE_FRAME=%g PROBE_HINT=%.17g): distance %.3f / %.3f "
                  "local radii, smallest angle %.1f; worst mesh point %s; worst solid point %s",
                  frame,
                  frame,
                  hint,
                  d.meshToSolid,
                  d.solidToMesh,
                  angles.minAngle,
                  testing::describePoint(solid, in, d.worstMeshPoint).c_str(),
                  testing::describePoint(solid, in, d.worstSolidPoint).c_str());
        QVERIFY2(d.meshToSolid <= kWorstDistance && d.solidToMesh <= kWorstDistance,
                 qPrintable(QStringLiteral("frame %1: %2 / %3 local radii from the solid")
                                .arg(frame)
                                .arg(d.meshToSolid)
                                .arg(d.solidToMesh)));
    }
    qInfo("%s: %d of %d frames measured meet the 5%% distance bound and 5 degrees; worst "
          "distance %.3f (mesh -> solid) / %.3f (solid -> mesh) local radii, smallest angle %.2f, "
          "%zu of %zu triangles under 5 degrees",
          qPrintable(QFileInfo(path).completeBaseName()),
          meeting,
          measured,
          worstMesh,
          worstSolid,
          smallestAngle,
          thinTriangles,
          triangles);
    QVERIFY2(thinTriangles * 10000 < triangles,
             qPrintable(QStringLiteral("%1 of %2 triangles under 5 degrees")
                            .arg(thinTriangles)
                            .arg(triangles)));
    qInfo("%s: %d frames (step %d), %zu faces, mean build %.1f ms, worst volume error %.2e, "
          "%.1f s",
          qPrintable(QFileInfo(path).completeBaseName()),
          frames,
          step,
          faces,
          totalMs / std::max(1, frames),
          worstVolume,
          timer.elapsed() / 1000.0);
}

// At resolution 0.5 the jellyfish's bell, a web of thin cones, misses the scaled bound on every
// sampling, whatever it is perturbed by: its skin goes from the first verified mesh (and one at
// the alpha found) straight to a pass sampled as finely as resolution 1 where that one missed.
// On frames 1 and 4 the perturbed passes had all missed, and the skin ended 0.42 and 0.32 local
// radii off after six passes (5 more than now allowed).
void TestExampleSkins::coarseResolution_data()
{
    QTest::addColumn<double>("frame");
    QTest::newRow("frame 1") << 1.0;
    QTest::newRow("frame 4") << 4.0;
}

void TestExampleSkins::coarseResolution()
{
    QFETCH(double, frame);
    const LoadResult loaded = loadDocument(QStringLiteral(":/creatures/jellyfish.nereid"));
    QVERIFY2(loaded.document, qPrintable(loaded.error));
    const BallGraph &graph = loaded.document->graph;
    const SkinInput in = skinInputFromPose(graph, evaluatePose(graph, frame));
    SkinOptions options;
    options.resolution = 0.5;
    const SkinMesh m = buildSkin(in, options);
    std::vector<Eigen::Vector3d> points;
    std::vector<SkinFace> faces;
    meshArrays(m.mesh, &points, &faces);
    const TopologyReport topology = checkTopology(points.size(), faces);
    QVERIFY(m.watertight);
    QVERIFY(topology.isClosedManifold() && topology.isolatedVertices == 0);
    QCOMPARE(topology.components, testing::solidPieces(in, m.alpha));
    QCOMPARE(countSelfIntersections(points, faces, 10), 0);
    QVERIFY(std::abs(m.volume / m.targetVolume - 1) < 1e-3);
    QVERIFY2(m.remeshes <= 2, qPrintable(QString::number(m.remeshes)));
    const SkinSolid solid(in, m.alpha);
    const testing::SkinDistance d = testing::skinDistance(solid, points, faces);
    const double bound = standOffBoundAt(options.resolution);
    QVERIFY2(d.meshToSolid <= bound && d.solidToMesh <= bound,
             qPrintable(QStringLiteral("%1 / %2 local radii, bound %3")
                            .arg(d.meshToSolid)
                            .arg(d.solidToMesh)
                            .arg(bound)));
    QVERIFY(angleStats(points, faces).minAngle >= kAngleBound);
}

QTEST_GUILESS_MAIN(TestExampleSkins)
#include "tst_exampleskins.moc"
