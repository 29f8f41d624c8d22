// Kinematics of spec section 1: every kind against hand-worked values, the spec's example,
// linked pairs touching at random frames of random documents, and a 100 000-deep chain.
#include "model/documentio.h"
#include "model/kinematics.h"
#include "tests/support/randomcreature.h"

#include <QTest>

#include <cmath>
#include <numbers>

using namespace nereid;

namespace {

constexpr double kTolerance = 1e-9;

Ball root(int id,
          double r,
          Eigen::Vector3d at = Eigen::Vector3d::Zero(),
          Eigen::Quaterniond q = Eigen::Quaterniond::Identity())
{
    Ball ball;
    ball.id = id;
    ball.radius = Channel(r);
    for (int axis = 0; axis < 3; ++axis)
        ball.translation[axis] = Channel(at[axis]);
    ball.rotation = QuatChannel(q);
    return ball;
}

Ball child(int id, std::vector<int> parents, double r)
{
    Ball ball;
    ball.id = id;
    ball.parents = std::move(parents);
    ball.radius = Channel(r);
    return ball;
}

bool near(const Eigen::Vector3d &a, const Eigen::Vector3d &b, double tolerance = kTolerance)
{
    return (a - b).norm() < tolerance;
}

QByteArray show(const Eigen::Vector3d &v)
{
    return QByteArray::number(v.x(), 'g', 12) + ", " + QByteArray::number(v.y(), 'g', 12) + ", "
           + QByteArray::number(v.z(), 'g', 12);
}

#define COMPARE_VEC(actual, expected) \
    QVERIFY2(near((actual), (expected)), show(actual) + " != " + show(expected))

} // namespace

class TestKinematics : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void ball0_data();
    void ball0();
    void ball1_data();
    void ball1();
    void ball2();
    void ball2Unsatisfied_data();
    void ball2Unsatisfied();
    void ball3_data();
    void ball3();
    void ball3Unsatisfied_data();
    void ball3Unsatisfied();
    void specExample_data();
    void specExample();
    void linkedPairsTouch_data();
    void linkedPairsTouch();
    void deepChain();
    void affectedSlotsAreParentsFirst();
};

void TestKinematics::ball0_data()
{
    QTest::addColumn<Eigen::Quaterniond>("rotation");
    QTest::addColumn<Eigen::Vector3d>("ex");
    QTest::addColumn<Eigen::Vector3d>("ey");
    const double h = std::sqrt(0.5);
    QTest::newRow("identity") << Eigen::Quaterniond::Identity() << Eigen::Vector3d(1, 0, 0)
                              << Eigen::Vector3d(0, 1, 0);
    QTest::newRow("90 about z") << Eigen::Quaterniond(h, 0, 0, h) << Eigen::Vector3d(0, 1, 0)
                                << Eigen::Vector3d(-1, 0, 0);
    QTest::newRow("90 about x") << Eigen::Quaterniond(h, h, 0, 0) << Eigen::Vector3d(1, 0, 0)
                                << Eigen::Vector3d(0, 0, 1);
    // Not normalized in the file: the spec normalizes.
    QTest::newRow("unnormalized 90 about y")
        << Eigen::Quaterniond(2, 0, 2, 0) << Eigen::Vector3d(0, 0, -1) << Eigen::Vector3d(0, 1, 0);
}

void TestKinematics::ball0()
{
    QFETCH(Eigen::Quaterniond, rotation);
    QFETCH(Eigen::Vector3d, ex);
    QFETCH(Eigen::Vector3d, ey);
    Ball ball = root(0, 1.0, {1, 2, 3});
    ball.rotation = QuatChannel(rotation);
    const Placement p = placeBall(ball, {}, 0);
    COMPARE_VEC(p.center, Eigen::Vector3d(1, 2, 3));
    COMPARE_VEC(Eigen::Vector3d(p.axes.col(0)), ex);
    COMPARE_VEC(Eigen::Vector3d(p.axes.col(1)), ey);
    COMPARE_VEC(Eigen::Vector3d(p.axes.col(2)), ex.cross(ey));
    QVERIFY(p.satisfied);
}

void TestKinematics::ball1_data()
{
    QTest::addColumn<double>("theta1");
    QTest::addColumn<double>("theta2");
    QTest::addColumn<Eigen::Vector3d>("center");
    QTest::addColumn<Eigen::Vector3d>("ex");
    QTest::addColumn<Eigen::Vector3d>("ey");
    // Parent: unit ball at the origin; child radius 0.5, so the distance is 1.5.
    QTest::newRow("straight") << 0.0 << 0.0 << Eigen::Vector3d(1.5, 0, 0)
                              << Eigen::Vector3d(1, 0, 0) << Eigen::Vector3d(0, 1, 0);
    // Ry(90)·e_x = (0, 0, −1).
    QTest::newRow("theta1 90") << 90.0 << 0.0 << Eigen::Vector3d(0, 0, -1.5)
                               << Eigen::Vector3d(0, 0, -1) << Eigen::Vector3d(0, 1, 0);
    QTest::newRow("theta2 90") << 0.0 << 90.0 << Eigen::Vector3d(0, 1.5, 0)
                               << Eigen::Vector3d(0, 1, 0) << Eigen::Vector3d(-1, 0, 0);
    // Ry(90)·Rz(90) = [[0,0,1],[1,0,0],[0,1,0]].
    QTest::newRow("both 90") << 90.0 << 90.0 << Eigen::Vector3d(0, 1.5, 0)
                             << Eigen::Vector3d(0, 1, 0) << Eigen::Vector3d(0, 0, 1);
    const double c = std::cos(std::numbers::pi / 6), s = 0.5;
    QTest::newRow("theta2 30") << 0.0 << 30.0 << Eigen::Vector3d(1.5 * c, 1.5 * s, 0)
                               << Eigen::Vector3d(c, s, 0) << Eigen::Vector3d(-s, c, 0);
    QTest::newRow("theta1 -90") << -90.0 << 0.0 << Eigen::Vector3d(0, 0, 1.5)
                                << Eigen::Vector3d(0, 0, 1) << Eigen::Vector3d(0, 1, 0);
}

void TestKinematics::ball1()
{
    QFETCH(double, theta1);
    QFETCH(double, theta2);
    QFETCH(Eigen::Vector3d, center);
    QFETCH(Eigen::Vector3d, ex);
    QFETCH(Eigen::Vector3d, ey);
    Ball b = child(1, {0}, 0.5);
    b.theta1 = Channel(theta1);
    b.theta2 = Channel(theta2);
    const BallGraph graph({root(0, 1.0), b});
    const Pose pose = evaluatePose(graph, 0);
    const int slot = graph.slotOf(1);
    COMPARE_VEC(pose.centers[slot], center);
    COMPARE_VEC(Eigen::Vector3d(pose.axes[slot].col(0)), ex);
    COMPARE_VEC(Eigen::Vector3d(pose.axes[slot].col(1)), ey);
    COMPARE_VEC(Eigen::Vector3d(pose.axes[slot].col(2)), ex.cross(ey));

    // Turning the parent turns the child's axes: a root turned 90° about z carries it along.
    const double h = std::sqrt(0.5);
    const BallGraph turned(
        {root(0, 1.0, Eigen::Vector3d::Zero(), Eigen::Quaterniond(h, 0, 0, h)), b});
    const Pose turnedPose = evaluatePose(turned, 0);
    const Eigen::Matrix3d rz90 = rotationZ(90);
    COMPARE_VEC(turnedPose.centers[turned.slotOf(1)], Eigen::Vector3d(rz90 * center));
}

void TestKinematics::ball2()
{
    // P0 unit ball at the origin, P1 a unit Ball1 at (2, 0, 0); the Ball2 of radius 1 sits on
    // the circle x = 1, radius √3, around the x axis; v = e_y, w = e_z.
    const double s3 = std::sqrt(3.0);
    for (double phi : {0.0, 90.0, 180.0, -90.0, 45.0}) {
        Ball b = child(2, {0, 1}, 1.0);
        b.phi = Channel(phi);
        const BallGraph graph({root(0, 1.0), child(1, {0}, 1.0), b});
        const Pose pose = evaluatePose(graph, 0);
        const int slot = graph.slotOf(2);
        const double a = phi * std::numbers::pi / 180;
        const Eigen::Vector3d expected(1, s3 * std::cos(a), s3 * std::sin(a));
        COMPARE_VEC(pose.centers[slot], expected);
        QVERIFY(pose.satisfied[slot]);
        if (phi == 0.0) {
            COMPARE_VEC(Eigen::Vector3d(pose.axes[slot].col(0)), Eigen::Vector3d(0.5, s3 / 2, 0));
            COMPARE_VEC(Eigen::Vector3d(pose.axes[slot].col(1)), Eigen::Vector3d(s3 / 2, -0.5, 0));
            COMPARE_VEC(Eigen::Vector3d(pose.axes[slot].col(2)), Eigen::Vector3d(0, 0, -1));
        }
    }
}

void TestKinematics::ball2Unsatisfied_data()
{
    QTest::addColumn<Eigen::Vector3d>("secondParent");
    QTest::addColumn<Eigen::Vector3d>("expected");
    // Too far apart: placed at c0 + l0·u.
    QTest::newRow("far") << Eigen::Vector3d(10, 0, 0) << Eigen::Vector3d(2, 0, 0);
    QTest::newRow("far along y") << Eigen::Vector3d(0, 9, 0) << Eigen::Vector3d(0, 2, 0);
    // Same centre (d = 0): placed at c0 + l0·R_P0·e_x.
    QTest::newRow("coincident") << Eigen::Vector3d(0, 0, 0) << Eigen::Vector3d(2, 0, 0);
}

void TestKinematics::ball2Unsatisfied()
{
    QFETCH(Eigen::Vector3d, secondParent);
    QFETCH(Eigen::Vector3d, expected);
    Ball b = child(2, {0, 1}, 1.0);
    b.phi = Channel(30);
    const BallGraph graph({root(0, 1.0), root(1, 1.0, secondParent), b});
    const Pose pose = evaluatePose(graph, 0);
    const int slot = graph.slotOf(2);
    QVERIFY(!pose.satisfied[slot]);
    COMPARE_VEC(pose.centers[slot], expected);
    QVERIFY(pose.axes[slot].allFinite());
}

void TestKinematics::ball3_data()
{
    QTest::addColumn<int>("side");
    QTest::addColumn<double>("height");
    const double z = std::sqrt(8.0 / 3.0);
    QTest::newRow("side +1") << 1 << z;
    QTest::newRow("side -1") << -1 << -z;
}

void TestKinematics::ball3()
{
    // Three mutually touching unit balls at the corners of a triangle of side 2; a unit Ball3
    // touches all three above (side +1, normal +z) or below the centroid (1, √3/3, 0).
    QFETCH(int, side);
    QFETCH(double, height);
    const double s3 = std::sqrt(3.0);
    Ball b = child(3, {0, 1, 2}, 1.0);
    b.side = side;
    const BallGraph graph({root(0, 1.0), root(1, 1.0, {2, 0, 0}), root(2, 1.0, {1, s3, 0}), b});
    const Pose pose = evaluatePose(graph, 0);
    const int slot = graph.slotOf(3);
    QVERIFY(pose.satisfied[slot]);
    COMPARE_VEC(pose.centers[slot], Eigen::Vector3d(1, s3 / 3, height));
    COMPARE_VEC(Eigen::Vector3d(pose.axes[slot].col(0)), Eigen::Vector3d(0, 0, side));
    COMPARE_VEC(Eigen::Vector3d(pose.axes[slot].col(1)), Eigen::Vector3d(1, 0, 0));
    COMPARE_VEC(Eigen::Vector3d(pose.axes[slot].col(2)), Eigen::Vector3d(0, side, 0));
}

void TestKinematics::ball3Unsatisfied_data()
{
    QTest::addColumn<Eigen::Vector3d>("c1");
    QTest::addColumn<Eigen::Vector3d>("c2");
    QTest::newRow("too far apart") << Eigen::Vector3d(9, 0, 0) << Eigen::Vector3d(0, 9, 0);
    QTest::newRow("collinear") << Eigen::Vector3d(2, 0, 0) << Eigen::Vector3d(4, 0, 0);
    QTest::newRow("coincident") << Eigen::Vector3d(0, 0, 0) << Eigen::Vector3d(0, 0, 0);
}

void TestKinematics::ball3Unsatisfied()
{
    QFETCH(Eigen::Vector3d, c1);
    QFETCH(Eigen::Vector3d, c2);
    const BallGraph graph(
        {root(0, 1.0), root(1, 1.0, c1), root(2, 1.0, c2), child(3, {0, 1, 2}, 1.0)});
    const Pose pose = evaluatePose(graph, 0);
    const int slot = graph.slotOf(3);
    QVERIFY(!pose.satisfied[slot]);
    QVERIFY(pose.centers[slot].allFinite());
    QVERIFY(pose.axes[slot].allFinite());
}

void TestKinematics::specExample_data()
{
    QTest::addColumn<double>("frame");
    QTest::addColumn<double>("theta2");
    // theta2 keys (0, −10) (24, 10) (48, −10), Catmull-Rom from 0 and 24, cycle. Tangents: first
    // key one-sided 20/24, key 24 interior (−10 − −10)/48 = 0. Hermite at the middle of the
    // first segment: 0.5·(−10) + 0.125·24·(20/24) + 0.5·10 − 0 = 2.5.
    QTest::newRow("frame 0") << 0.0 << -10.0;
    QTest::newRow("frame 12") << 12.0 << 2.5;
    QTest::newRow("frame 24") << 24.0 << 10.0;
    QTest::newRow("frame 48 (cycle)") << 48.0 << -10.0;
    QTest::newRow("frame 60 (cycle)") << 60.0 << 2.5;
}

void TestKinematics::specExample()
{
    QFETCH(double, frame);
    QFETCH(double, theta2);
    const LoadResult loaded = loadDocument(QStringLiteral(":/spec-example.nereid"));
    QVERIFY2(loaded.document, qPrintable(loaded.error));
    const BallGraph &graph = loaded.document->graph;
    const Pose pose = evaluatePose(graph, frame);
    const double a = theta2 * std::numbers::pi / 180;
    // Ball 1: Rz(theta2) of the identity root, at distance 1.9.
    const Eigen::Vector3d c1 = 1.9 * Eigen::Vector3d(std::cos(a), std::sin(a), 0);
    COMPARE_VEC(pose.centers[graph.slotOf(1)], c1);
    // Ball 2: parents [1, 0], radius 0.5, phi 90: l0 = 1.4, l1 = 1.5, d = 1.9.
    const double x = (1.9 * 1.9 + 1.4 * 1.4 - 1.5 * 1.5) / (2 * 1.9);
    const double h = std::sqrt(1.4 * 1.4 - x * x);
    const Eigen::Vector3d u = -c1 / 1.9;
    // v = R_1·e_y = (−sin a, cos a, 0) is already orthogonal to u; w = u × v = (0, 0, −1).
    const Eigen::Vector3d c2 = c1 + x * u + h * Eigen::Vector3d(0, 0, -1);
    COMPARE_VEC(pose.centers[graph.slotOf(2)], c2);
    // Ball 3 touches balls 2, 1 and 0.
    const Eigen::Vector3d &c3 = pose.centers[graph.slotOf(3)];
    QVERIFY(pose.satisfied[graph.slotOf(3)]);
    QVERIFY(std::abs((c3 - c2).norm() - 0.8) < kTolerance);
    QVERIFY(std::abs((c3 - c1).norm() - 1.2) < kTolerance);
    QVERIFY(std::abs(c3.norm() - 1.3) < kTolerance);
    // side +1: on the side of n = normalize((c1 − c0) × (c2 − c0)) with c0 = ball 2.
    const Eigen::Vector3d n = (c1 - c2).cross(Eigen::Vector3d::Zero() - c2).normalized();
    QVERIFY((c3 - c2).dot(n) > 0);
}

void TestKinematics::linkedPairsTouch_data()
{
    QTest::addColumn<quint32>("seed");
    for (quint32 seed = 1; seed <= 40; ++seed)
        QTest::newRow(qPrintable(QStringLiteral("seed %1").arg(seed))) << seed;
}

void TestKinematics::linkedPairsTouch()
{
    QFETCH(quint32, seed);
    const BallGraph graph = test::randomGraph(seed, {80, true, 0.1, 2.0});
    for (double frame : {0.0, 3.5, 11.0, 29.25, 100.0, -7.0}) {
        const Pose pose = evaluatePose(graph, frame);
        for (int slot : graph.order()) {
            const Eigen::Matrix3d &axes = pose.axes[slot];
            QVERIFY2((axes.transpose() * axes - Eigen::Matrix3d::Identity()).norm() < 1e-9,
                     "axes are not orthonormal");
            QVERIFY(std::abs(axes.determinant() - 1) < 1e-9);
            if (!pose.satisfied[slot])
                continue;
            for (int parent : graph.parentSlots(slot)) {
                if (parent < 0)
                    break;
                const double distance = (pose.centers[slot] - pose.centers[parent]).norm();
                const double expected = pose.radii[slot] + pose.radii[parent];
                QVERIFY2(std::abs(distance - expected) < kTolerance,
                         qPrintable(QStringLiteral("ball %1 and parent %2: %3 vs %4 at frame %5")
                                        .arg(graph.atSlot(slot).id)
                                        .arg(graph.atSlot(parent).id)
                                        .arg(distance, 0, 'g', 15)
                                        .arg(expected, 0, 'g', 15)
                                        .arg(frame)));
            }
        }
    }
}

void TestKinematics::deepChain()
{
    // 100 000 balls deep: evaluated iteratively, so no stack overflow; the chain bends by 1° a
    // ball, so it winds round circles of 360 balls and stays near the root.
    const BallGraph graph = test::chain(100000, false);
    const Pose pose = evaluatePose(graph, 0);
    const int last = graph.slotOf(100000);
    QVERIFY(pose.centers[last].allFinite());
    for (int id = 1; id <= 100000; id += 997) {
        const int slot = graph.slotOf(id);
        const int parent = graph.slotOf(id - 1);
        QVERIFY(std::abs((pose.centers[slot] - pose.centers[parent]).norm()
                         - (pose.radii[slot] + pose.radii[parent]))
                < kTolerance);
    }
    // A circle of 360 balls of diameter 1 has radius about 1/(2 sin 0.5°) ≈ 57.3.
    QVERIFY(pose.centers[last].norm() < 2 * 57.3 + 2);
}

void TestKinematics::affectedSlotsAreParentsFirst()
{
    const BallGraph graph = test::randomGraph(7, {200, false, 0.1, 2.0});
    const std::vector<int> affected = affectedSlots(graph, {graph.order()[3]});
    std::vector<int> seenAt(graph.slotCount(), -1);
    for (std::size_t i = 0; i < affected.size(); ++i)
        seenAt[affected[i]] = static_cast<int>(i);
    for (std::size_t i = 0; i < affected.size(); ++i) {
        for (int parent : graph.parentSlots(affected[i])) {
            if (parent >= 0 && seenAt[parent] >= 0)
                QVERIFY(seenAt[parent] < static_cast<int>(i));
        }
    }
    // Every dependent of an affected ball is affected.
    for (int slot : affected)
        for (int dependent : graph.dependentSlots(slot))
            QVERIFY(seenAt[dependent] >= 0);
}

QTEST_GUILESS_MAIN(TestKinematics)
#include "tst_kinematics.moc"
