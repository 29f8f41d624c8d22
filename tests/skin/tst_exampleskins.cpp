// The skin of every built-in creature (resources/creatures) over its whole cycle: at frames
// spread evenly over the document's range (at most kMaxFrames of them), the skin is
// watertight (checked independently of its own flag) and encloses the target volume within
// 0.1%. Frames are visited in order with the previous frame's alpha as the hint, as the editor
// and `nereid-cli skin --frames` do. NEREID_SKIN_FRAME_STEP overrides the frame step.

#include "model/documentio.h"
#include "model/kinematics.h"
#include "skin/buildskin.h"
#include "skin/meshchecks.h"
#include "skin/poseinput.h"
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

} // namespace

class TestExampleSkins : public QObject
{
    Q_OBJECT

private slots:
    void everyFrame_data();
    void everyFrame();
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
    // Whole frames of the range, and its last frame even when the step skips it.
    std::vector<double> visit;
    for (double frame = std::ceil(data.firstFrame); frame <= data.lastFrame; frame += step)
        visit.push_back(frame);
    if (visit.empty() || visit.back() < data.lastFrame)
        visit.push_back(data.lastFrame);
    for (double frame : visit) {
        evaluatePoseInto(pose, data.graph, frame);
        const SkinInput in = skinInputFromPose(data.graph, pose);
        const SkinMesh m = buildSkin(in, options);
        options.alphaHint = m.alpha;
        ++frames;
        totalMs += m.ms;
        faces = m.mesh.n_faces();

        std::vector<Eigen::Vector3d> points;
        std::vector<SkinFace> meshFaces;
        meshArrays(m.mesh, &points, &meshFaces);
        const bool closed
            = meshFaces.size() >= 4 && checkTopology(points.size(), meshFaces).isClosedManifold();
        const bool outward = enclosedVolume(points, meshFaces) > 0;
        const int crossings = countSelfIntersections(points, meshFaces, 10);
        QVERIFY2(closed && outward && crossings == 0,
                 qPrintable(QStringLiteral("frame %1: closed manifold %2, outward %3, %4 crossing "
                                           "pairs")
                                .arg(frame)
                                .arg(closed)
                                .arg(outward)
                                .arg(crossings)));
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
    }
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

QTEST_GUILESS_MAIN(TestExampleSkins)
#include "tst_exampleskins.moc"
