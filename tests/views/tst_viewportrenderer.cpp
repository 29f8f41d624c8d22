// The ball renderer draws what an impostor quad per ball draws: with point sprites for the
// balls that fit one and the balls off screen skipped, each frame is compared pixel by pixel
// with the same frame drawn the reference way (every ball a quad), over random creatures and a
// dense forest seen framed, close up (to inside a ball) and from off to the side. Needs OpenGL
// 3.3: runs on the real platform under xvfb-run. A creature and a skin far from the world's
// origin look as they do near it.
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
Q_DECLARE_METATYPE(Eigen::Vector3d)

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

/// A sphere of \a radius about \a center as a skin to draw, its positions relative to \a origin:
/// an octahedron whose faces are cut into 8 × 8 and pushed out onto the sphere.
std::shared_ptr<SkinGeometry> sphereSkin(const Eigen::Vector3d &center,
                                         double radius,
                                         const Eigen::Vector3d &origin)
{
    auto skin = std::make_shared<SkinGeometry>();
    skin->origin = origin;
    constexpr int n = 8;
    for (int octant = 0; octant < 8; ++octant) {
        const Eigen::Vector3d sign(octant & 1 ? -1 : 1, octant & 2 ? -1 : 1, octant & 4 ? -1 : 1);
        // Corners x, y, z of the face, counter-clockwise seen from outside.
        Eigen::Vector3d x = sign.x() * Eigen::Vector3d::UnitX(),
                        y = sign.y() * Eigen::Vector3d::UnitY();
        if (sign.prod() < 0)
            std::swap(x, y);
        const Eigen::Vector3d z = sign.z() * Eigen::Vector3d::UnitZ();
        const auto vertex = [&](int i, int j) {
            const Eigen::Vector3d unit = ((n - i - j) * x + i * y + j * z).normalized();
            const Eigen::Vector3d p = center + radius * unit - origin;
            skin->vertices.insert(skin->vertices.end(),
                                  {float(p.x()),
                                   float(p.y()),
                                   float(p.z()),
                                   float(unit.x()),
                                   float(unit.y()),
                                   float(unit.z())});
            return quint32(skin->vertices.size() / 6 - 1);
        };
        for (int i = 0; i < n; ++i)
            for (int j = 0; i + j < n; ++j) {
                const quint32 a = vertex(i, j), b = vertex(i + 1, j), c = vertex(i, j + 1);
                skin->indices.insert(skin->indices.end(), {a, b, c});
                if (i + j + 1 < n) {
                    const quint32 d = vertex(i + 1, j + 1);
                    skin->indices.insert(skin->indices.end(), {b, d, c});
                }
            }
    }
    return skin;
}

/// Sets \a camera to the test's view size and frames the posed balls' centres with it (their box
/// in \a low and \a high); false if there are none.
bool frameCentres(const Scene &scene,
                  ViewCamera &camera,
                  Eigen::Vector3d &low,
                  Eigen::Vector3d &high)
{
    low = Eigen::Vector3d::Constant(1e300);
    high = -low;
    for (int slot : scene.graph().order()) {
        low = low.cwiseMin(scene.pose().centers[slot]);
        high = high.cwiseMax(scene.pose().centers[slot]);
    }
    camera.size = QSize(kWidth, kHeight);
    return camera.frameBox(low, high);
}

/// Empty if \a a and \a b differ in no more pixels than rounding and depth ties explain (one in
/// 5000); else what differs, with both pictures saved under their names for a look.
QString unlike(const QImage &a, const QString &nameA, const QImage &b, const QString &nameB)
{
    const int differing = differingPixels(a, b);
    if (differing <= kWidth * kHeight / 5000)
        return {};
    a.save(nameA);
    b.save(nameB);
    return QStringLiteral("%1 pixels differ (saved %2, %3)").arg(differing).arg(nameA, nameB);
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
    void looksTheSameFarAway_data();
    void looksTheSameFarAway();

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
    ViewCamera camera;
    camera.yaw = yaw;
    camera.pitch = pitch;
    Eigen::Vector3d low, high;
    QVERIFY(frameCentres(scene, camera, low, high));
    const Eigen::Vector3d right = (camera.target - camera.eye()).cross(Eigen::Vector3d::UnitZ());
    camera.target += right.normalized() * sideways * camera.distance;
    camera.distance *= distance;

    const QImage reference = draw(scene, camera, false);
    const QImage fast = draw(scene, camera, true);
    QVERIFY(ballPixels(reference) > kWidth * kHeight / 50);
    // Only ties in depth (where balls meet) may come out either way.
    const QString differ
        = unlike(reference, QStringLiteral("reference.png"), fast, QStringLiteral("fast.png"));
    QVERIFY2(differ.isEmpty(), qPrintable(differ));
}

void TestViewportRenderer::looksTheSameFarAway_data()
{
    QTest::addColumn<int>("seed");
    QTest::addColumn<Eigen::Vector3d>("offset");
    QTest::addColumn<int>("mode");
    // Offsets in whole cells of the ground grid (which follows the target), and level with it.
    for (const double far : {1e5, 1e6, 1e7, 1e9})
        for (int mode : {int(DisplayMode::Balls), int(DisplayMode::Both)})
            QTest::addRow("%g away, %s", far, mode == int(DisplayMode::Balls) ? "balls" : "skin")
                << int(far) % 7 + 3 << Eigen::Vector3d(far, -far, 0) << mode;
}

void TestViewportRenderer::looksTheSameFarAway()
{
    QFETCH(int, seed);
    QFETCH(Eigen::Vector3d, offset);
    QFETCH(int, mode);
    // The reference stands 1000 units off too, so the world's axes show in neither picture.
    const Eigen::Vector3d near(1000, 1000, 0);
    Scene scene(test::randomCreature(std::uint32_t(seed), 60));
    scene.setFrame(5);
    ViewCamera camera;
    Eigen::Vector3d low, high;
    QVERIFY(frameCentres(scene, camera, low, high));
    camera.distance *= 0.5;
    const Eigen::Vector3d middle = (low + high) / 2;
    const double radius = 0.3 * (high - low).norm();
    const auto drawAt = [&](const Eigen::Vector3d &at) {
        Pose moved = scene.pose();
        for (Eigen::Vector3d &c : moved.centers)
            c += at;
        ViewCamera there = camera;
        there.target += at;
        m_renderer.setDisplayMode(DisplayMode(mode));
        m_renderer.setSkin(sphereSkin(middle + at, radius, middle + at));
        m_renderer.setPointSprites(true);
        m_renderer.setBalls(scene.graph(), moved, {});
        m_renderer.render(there);
        return m_fbo->toImage();
    };
    const QImage reference = drawAt(near);
    const QImage far = drawAt(offset);
    m_renderer.setDisplayMode(DisplayMode::Balls);
    m_renderer.setSkin(nullptr);
    QVERIFY(ballPixels(reference) > kWidth * kHeight / 20);
    const QString differ
        = unlike(reference, QStringLiteral("near.png"), far, QStringLiteral("far.png"));
    QVERIFY2(differ.isEmpty(), qPrintable(differ));
}

QTEST_MAIN(TestViewportRenderer)
#include "tst_viewportrenderer.moc"
