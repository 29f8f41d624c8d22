// The camera's geometry is as precise far from the world's origin as near it: a point projected
// to the view and a ray cast back through that pixel meet again, and the target lands in the
// view's centre, with the creature 10^9 units away as at the origin. (Picking and dragging
// cast those rays; they were worked out in floats about the world's origin.)
#include "views/viewcamera.h"

#include <QTest>

#include <random>

using namespace nereid;

Q_DECLARE_METATYPE(Eigen::Vector3d)

class TestViewCamera : public QObject
{
    Q_OBJECT

private slots:
    void raysMeetWhatWasProjected_data();
    void raysMeetWhatWasProjected();
};

void TestViewCamera::raysMeetWhatWasProjected_data()
{
    QTest::addColumn<Eigen::Vector3d>("offset");
    QTest::addColumn<double>("distance");
    for (const double far : {0.0, 1e3, 1e5, 1e7, 1e9})
        for (const double distance : {0.5, 15.0, 400.0})
            QTest::addRow("%g away, seen from %g", far, distance)
                << Eigen::Vector3d(far, -0.6 * far, 0.3 * far) << distance;
}

void TestViewCamera::raysMeetWhatWasProjected()
{
    QFETCH(Eigen::Vector3d, offset);
    QFETCH(double, distance);
    ViewCamera camera;
    camera.size = QSize(800, 600);
    camera.target = offset + Eigen::Vector3d(1.5, -2, 0.7);
    camera.distance = distance;
    camera.yaw = -50;
    camera.pitch = 25;
    const QPointF centre = camera.project(camera.target);
    QVERIFY2(std::abs(centre.x() - 400) < 1e-3 && std::abs(centre.y() - 300) < 1e-3,
             qPrintable(QStringLiteral("the target at (%1, %2)").arg(centre.x()).arg(centre.y())));
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> spread(-0.3 * distance, 0.3 * distance);
    for (int i = 0; i < 50; ++i) {
        const Eigen::Vector3d p
            = camera.target + Eigen::Vector3d(spread(rng), spread(rng), spread(rng));
        const QPointF pixel = camera.project(p);
        const Ray ray = camera.rayAt(pixel);
        const Eigen::Vector3d v = p - ray.origin;
        const double missBy = (v - v.dot(ray.direction) * ray.direction).norm();
        // Floats hold the view to a few parts in 10^7 of its size.
        QVERIFY2(missBy < 1e-5 * distance,
                 qPrintable(QStringLiteral("the ray misses by %1").arg(missBy)));
        QVERIFY(std::abs(ray.direction.norm() - 1) < 1e-9);
    }
}

QTEST_GUILESS_MAIN(TestViewCamera)
#include "tst_viewcamera.moc"
