// The ball renderer draws what an impostor quad per ball draws: with point sprites for the
// balls that fit one and the balls off screen skipped, each frame is compared pixel by pixel
// with the same frame drawn the reference way (every ball a quad), over random creatures and a
// dense forest seen framed, close up (to inside a ball) and from off to the side. Needs OpenGL
// 3.3: runs on the real platform under xvfb-run.
#include "model/scene.h"
#include "tests/support/randomcreature.h"
#include "views/offscreengl.h"
#include "views/viewportrenderer.h"

#include <QGuiApplication>
#include <QImage>
#include <QOpenGLFramebufferObject>
#include <QOpenGLFunctions>
#include <QTest>

using namespace nereid;

Q_DECLARE_METATYPE(std::shared_ptr<const BallGraph>)

namespace {

constexpr int kWidth = 480;
constexpr int kHeight = 300;

/// Pixels of \a a and \a b whose colours differ by more than rounding.
int differingPixels(const QImage &a, const QImage &b)
{
    int count = 0;
    for (int y = 0; y < a.height(); ++y)
        for (int x = 0; x < a.width(); ++x) {
            const QRgb p = a.pixel(x, y), q = b.pixel(x, y);
            if (std::abs(qRed(p) - qRed(q)) + std::abs(qGreen(p) - qGreen(q))
                    + std::abs(qBlue(p) - qBlue(q))
                > 6)
                ++count;
        }
    return count;
}

int ballPixels(const QImage &image)
{
    const QRgb background = image.pixel(0, 0);
    int count = 0;
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x)
            count += image.pixel(x, y) != background;
    return count;
}

} // namespace

class TestViewportRenderer : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase();
    void cleanupTestCase();
    void matchesTheReference_data();
    void matchesTheReference();

private:
    QImage draw(const Scene &scene, const ViewCamera &camera, bool fast);

    OffscreenGL m_gl;
    std::unique_ptr<QOpenGLFramebufferObject> m_fbo;
    ViewportRenderer m_renderer;
};

void TestViewportRenderer::initTestCase()
{
    QVERIFY2(m_gl.create(24), "no OpenGL 3.3 core context: run under xvfb-run -a");
    QOpenGLFramebufferObjectFormat format;
    format.setAttachment(QOpenGLFramebufferObject::CombinedDepthStencil);
    m_fbo = std::make_unique<QOpenGLFramebufferObject>(kWidth, kHeight, format);
    QVERIFY(m_fbo->bind());
    m_gl.context().functions()->glViewport(0, 0, kWidth, kHeight);
    QString error;
    QVERIFY2(m_renderer.initialize(&error), qPrintable(error));
}

void TestViewportRenderer::cleanupTestCase()
{
    if (m_gl.makeCurrent()) {
        m_renderer.release();
        m_fbo.reset();
        m_gl.doneCurrent();
    }
}

QImage TestViewportRenderer::draw(const Scene &scene, const ViewCamera &camera, bool fast)
{
    m_renderer.setPointSprites(fast);
    m_renderer.setBalls(scene.graph(), scene.pose(), {});
    m_renderer.render(camera);
    return m_fbo->toImage();
}

void TestViewportRenderer::matchesTheReference_data()
{
    QTest::addColumn<std::shared_ptr<const BallGraph>>("graph");
    QTest::addColumn<double>("distance"); ///< of the framed distance
    QTest::addColumn<double>("yaw");
    QTest::addColumn<double>("pitch");
    QTest::addColumn<double>("sideways"); ///< target moved right, in framed distances
    const auto forest = std::make_shared<const BallGraph>(test::forest(36, 40, {6.0, 4.0, true}));
    for (double distance : {1.0, 0.5, 0.25, 0.1, 0.03})
        for (double yaw : {-60.0, 30.0})
            QTest::addRow("forest at %.2f, yaw %.0f", distance, yaw)
                << forest << distance << yaw << 20.0 << 0.0;
    QTest::newRow("forest from above") << forest << 0.4 << 0.0 << 85.0 << 0.0;
    QTest::newRow("forest off to the side") << forest << 0.3 << -60.0 << 10.0 << 0.35;
    for (std::uint32_t seed = 1; seed <= 12; ++seed) {
        const auto creature = std::make_shared<const BallGraph>(test::randomCreature(seed, 60));
        const double distance = std::array{1.0, 0.4, 0.15, 0.05}[seed % 4];
        QTest::addRow("creature %u at %.2f", seed, distance)
            << creature << distance << -60.0 + 25.0 * seed << 20.0 + 3.0 * seed << 0.1 * (seed % 3);
    }
}

void TestViewportRenderer::matchesTheReference()
{
    QFETCH(std::shared_ptr<const BallGraph>, graph);
    QFETCH(double, distance);
    QFETCH(double, yaw);
    QFETCH(double, pitch);
    QFETCH(double, sideways);
    Scene scene(*graph);
    scene.setFrame(5);
    Eigen::Vector3d low = Eigen::Vector3d::Constant(1e300), high = -low;
    for (int slot : scene.graph().order()) {
        low = low.cwiseMin(scene.pose().centers[slot]);
        high = high.cwiseMax(scene.pose().centers[slot]);
    }
    ViewCamera camera;
    camera.size = QSize(kWidth, kHeight);
    camera.yaw = yaw;
    camera.pitch = pitch;
    QVERIFY(camera.frameBox(low, high));
    const Eigen::Vector3d right = (camera.target - camera.eye()).cross(Eigen::Vector3d::UnitZ());
    camera.target += right.normalized() * sideways * camera.distance;
    camera.distance *= distance;

    const QImage reference = draw(scene, camera, false);
    const QImage fast = draw(scene, camera, true);
    QVERIFY(ballPixels(reference) > kWidth * kHeight / 50);
    // Only ties in depth (where balls meet) may come out either way.
    const int differing = differingPixels(reference, fast);
    if (differing > kWidth * kHeight / 5000) {
        reference.save(QStringLiteral("reference.png"));
        fast.save(QStringLiteral("fast.png"));
    }
    QVERIFY2(
        differing <= kWidth * kHeight / 5000,
        qPrintable(
            QStringLiteral("%1 pixels differ (saved reference.png, fast.png)").arg(differing)));
}

QTEST_MAIN(TestViewportRenderer)
#include "tst_viewportrenderer.moc"
