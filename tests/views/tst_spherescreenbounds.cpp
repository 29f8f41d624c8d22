// The screen geometry behind the viewport's impostors, against sampled silhouettes: the square
// a sphere's point sprite needs holds its whole silhouette and is tight; a sphere called hidden
// has no part on screen; one given to the points fits a point wholly on screen.
#include "views/spherescreenbounds.h"

#include <Eigen/Geometry>

#include <QTest>

#include <cmath>
#include <random>

using namespace nereid;

namespace {

constexpr int kSilhouetteSamples = 720;

/// A frame like the viewport's: 40° vertical field of view, the given viewport, near plane.
ScreenProjection projectionFor(float width, float height, float nearPlane)
{
    const float p11 = 1 / std::tan(float(M_PI) / 9); // cot(20°)
    const float p00 = p11 * height / width;
    ScreenProjection projection;
    projection.pixelScale = {width / 2 * p00, height / 2 * p11};
    projection.viewportSize = {width, height};
    projection.nearPlane = nearPlane;
    return projection;
}

/// Points of the sphere's silhouette circle seen from the eye at the origin.
std::vector<Eigen::Vector3f> silhouette(const Eigen::Vector3f &center, float radius)
{
    const float d = center.norm();
    const Eigen::Vector3f axis = center / d;
    const Eigen::Vector3f circleCenter = center * (1 - radius * radius / (d * d));
    const float circleRadius = radius * std::sqrt(d * d - radius * radius) / d;
    const Eigen::Vector3f u = axis.unitOrthogonal();
    const Eigen::Vector3f v = axis.cross(u);
    std::vector<Eigen::Vector3f> points;
    for (int i = 0; i < kSilhouetteSamples; ++i) {
        const float angle = 2 * float(M_PI) * float(i) / kSilhouetteSamples;
        points.push_back(circleCenter + circleRadius * (std::cos(angle) * u + std::sin(angle) * v));
    }
    return points;
}

/// Pixel position (from the viewport's corner) of an eye-space point in front of the eye.
Eigen::Vector2f pixelOf(const Eigen::Vector3f &p, const ScreenProjection &projection)
{
    return projection.viewportSize / 2 + (p.head<2>() / -p.z()).cwiseProduct(projection.pixelScale);
}

/// A random sphere somewhere around the view: in front, to the sides, behind, near the eye.
std::pair<Eigen::Vector3f, float> randomSphere(std::mt19937 &random)
{
    std::uniform_real_distribution<float> unit(0, 1);
    const float depth = std::exp(std::log(0.05f) + unit(random) * std::log(2000.0f)) - 2;
    const float spread = std::max(std::abs(depth), 1.0f) * 0.9f;
    const Eigen::Vector3f center(
        (2 * unit(random) - 1) * spread, (2 * unit(random) - 1) * spread, -depth);
    const float radius = std::exp(std::log(0.001f) + unit(random) * std::log(3000.0f));
    return {center, radius};
}

} // namespace

class TestSphereScreenBounds : public QObject
{
    Q_OBJECT

private slots:
    void squareHoldsTheSilhouette_data();
    void squareHoldsTheSilhouette();
    void impostorKinds_data();
    void impostorKinds();
};

void TestSphereScreenBounds::squareHoldsTheSilhouette_data()
{
    QTest::addColumn<Eigen::Vector3f>("center");
    QTest::addColumn<float>("radius");
    QTest::newRow("on the axis") << Eigen::Vector3f(0, 0, -10) << 1.0f;
    QTest::newRow("to the right") << Eigen::Vector3f(3, 0, -10) << 1.0f;
    QTest::newRow("up and left, large") << Eigen::Vector3f(-4, 5, -10) << 4.0f;
    QTest::newRow("far off the axis") << Eigen::Vector3f(25, -20, -10) << 2.0f;
    QTest::newRow("nearly touching the eye") << Eigen::Vector3f(0.2f, 0.1f, -1.01f) << 1.0f;
    QTest::newRow("tiny and far") << Eigen::Vector3f(100, 50, -900) << 0.01f;
    std::mt19937 random(7);
    for (int i = 0; i < 300; ++i) {
        auto [center, radius] = randomSphere(random);
        // Only spheres wholly in front of the eye have a bounded silhouette.
        if (-center.z() - radius > 0.01f)
            QTest::addRow("random %d", i) << center << radius;
    }
}

void TestSphereScreenBounds::squareHoldsTheSilhouette()
{
    QFETCH(Eigen::Vector3f, center);
    QFETCH(float, radius);
    const ScreenProjection projection = projectionFor(1280, 800, 0.1f);
    const float halfSize = sphereScreenHalfSize(center, radius, projection.pixelScale);
    const Eigen::Vector2f middle = pixelOf(center, projection);
    float reach = 0;
    for (const Eigen::Vector3f &p : silhouette(center, radius)) {
        QVERIFY(p.z() < 0);
        const Eigen::Vector2f offset = (pixelOf(p, projection) - middle).cwiseAbs();
        reach = std::max(reach, offset.maxCoeff());
    }
    // Holds every point of the silhouette, and is no larger than it must be.
    QVERIFY2(reach <= halfSize * 1.0001f + 1e-3f,
             qPrintable(QStringLiteral("reach %1 > %2").arg(reach).arg(halfSize)));
    QVERIFY2(reach >= halfSize * 0.999f - 1e-3f,
             qPrintable(QStringLiteral("reach %1 << %2").arg(reach).arg(halfSize)));
}

void TestSphereScreenBounds::impostorKinds_data()
{
    QTest::addColumn<int>("seed");
    for (int seed = 1; seed <= 5; ++seed)
        QTest::addRow("seed %d", seed) << seed;
}

void TestSphereScreenBounds::impostorKinds()
{
    QFETCH(int, seed);
    std::mt19937 random{std::uint32_t(seed)};
    const float maxPointSize = seed % 2 ? 255 : 64;
    const ScreenProjection projection = projectionFor(640, 400, 0.05f);
    int kinds[3] = {0, 0, 0};
    for (int i = 0; i < 2000; ++i) {
        const auto [center, radius] = randomSphere(random);
        const ImpostorKind kind = impostorFor(center, radius, projection, maxPointSize);
        ++kinds[int(kind)];
        if (kind == ImpostorKind::Quad)
            continue;
        const float depth = -center.z();
        if (kind == ImpostorKind::Point) {
            // Clear of the near plane, small enough, and every silhouette pixel on screen.
            QVERIFY(depth - radius >= projection.nearPlane);
            const float halfSize = sphereScreenHalfSize(center, radius, projection.pixelScale);
            QVERIFY(2 * halfSize + 2 <= maxPointSize);
            for (const Eigen::Vector3f &p : silhouette(center, radius)) {
                const Eigen::Vector2f pixel = pixelOf(p, projection);
                QVERIFY(pixel.x() >= 0 && pixel.x() <= projection.viewportSize.x());
                QVERIFY(pixel.y() >= 0 && pixel.y() <= projection.viewportSize.y());
            }
            continue;
        }
        // Hidden: behind the near plane, or with no silhouette point on screen (and then not
        // the centre either, which the silhouette surrounds).
        if (depth + radius <= projection.nearPlane)
            continue;
        QVERIFY(depth - radius > 0);
        for (const Eigen::Vector3f &p : silhouette(center, radius)) {
            const Eigen::Vector2f pixel = pixelOf(p, projection);
            const bool inside = pixel.x() >= 0 && pixel.x() <= projection.viewportSize.x()
                                && pixel.y() >= 0 && pixel.y() <= projection.viewportSize.y();
            QVERIFY(!inside);
        }
        const Eigen::Vector2f middle = pixelOf(center, projection);
        QVERIFY(middle.x() < 0 || middle.x() > projection.viewportSize.x() || middle.y() < 0
                || middle.y() > projection.viewportSize.y());
    }
    // The cases met all three answers.
    QVERIFY(kinds[0] > 20 && kinds[1] > 20 && kinds[2] > 20);
}

QTEST_APPLESS_MAIN(TestSphereScreenBounds)
#include "tst_spherescreenbounds.moc"
