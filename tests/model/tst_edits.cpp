// The edits of spec section 4 and the collision refusals of section 5, on the Scene.
#include "model/collisions.h"
#include "model/documentio.h"
#include "model/edits.h"
#include "model/kinematics.h"
#include "tests/support/randomcreature.h"

#include <QTest>

#include <random>

using namespace nereid;

namespace {

Ball root(int id, double r, Eigen::Vector3d at = Eigen::Vector3d::Zero())
{
    Ball ball;
    ball.id = id;
    ball.radius = Channel(r);
    for (int axis = 0; axis < 3; ++axis)
        ball.translation[axis] = Channel(at[axis]);
    return ball;
}

Ball ball1(int id, int parent, double r, double theta1 = 0, double theta2 = 0)
{
    Ball ball;
    ball.id = id;
    ball.parents = {parent};
    ball.radius = Channel(r);
    ball.theta1 = Channel(theta1);
    ball.theta2 = Channel(theta2);
    return ball;
}

/// A straight chain 0-1-2-3-4 along x of unit balls.
Scene straightChain(int length = 5)
{
    std::vector<Ball> balls{root(0, 1)};
    for (int i = 1; i < length; ++i)
        balls.push_back(ball1(i, i - 1, 1));
    return Scene(BallGraph(balls), 0);
}

Eigen::Vector3d centerOf(const Scene &scene, int id)
{
    return scene.pose().centers[scene.graph().slotOf(id)];
}

double radiusOf(const Scene &scene, int id)
{
    return scene.pose().radii[scene.graph().slotOf(id)];
}

bool touches(const Scene &scene, int a, int b)
{
    return std::abs((centerOf(scene, a) - centerOf(scene, b)).norm()
                    - (radiusOf(scene, a) + radiusOf(scene, b)))
           < 1e-9;
}

QByteArray bytes(const Scene &scene)
{
    DocumentData document;
    document.graph = scene.graph();
    return serializeDocument(document);
}

/// The scene's incremental pose equals a full evaluation.
void verifyPoseIsFresh(const Scene &scene)
{
    const Pose fresh = evaluatePose(scene.graph(), scene.frame());
    for (int slot : scene.graph().order()) {
        QVERIFY2((fresh.centers[slot] - scene.pose().centers[slot]).norm() < 1e-9,
                 qPrintable(QStringLiteral("ball %1 is stale").arg(scene.graph().atSlot(slot).id)));
        QCOMPARE(fresh.radii[slot], scene.pose().radii[slot]);
    }
}

Channel animatedAngle()
{
    Channel channel;
    channel.setKeys({{0, 10, Interpolation::Linear}, {10, 30, Interpolation::Bezier}});
    return channel;
}

} // namespace

class TestEdits : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void addAlongXAxis();
    void addFindsFreeDirection();
    void addRefusedWhenSurrounded();
    void insertBetween();
    void insertWithoutChildrenAdds();
    void deleteReattachesChildren();
    void deleteShiftsAnimatedAngles();
    void deleteTurnsDependentsDown();
    void deleteRootPromotesFirstChild();
    void triplet();
    void tripletRefusals_data();
    void tripletRefusals();
    void quadruplet();
    void quadrupletRefusals();
    void smoothAndUnsmooth_data();
    void smoothAndUnsmooth();
    void setDof();
    void setDofRefusals_data();
    void setDofRefusals();
    void moveTowardPoint();
    void reparentRefusesCycle();
    void collisionIsRefused();
    void existingOverlapDoesNotBlock();
    void unknownIdIsRefused_data();
    void unknownIdIsRefused();
    void randomEditSequences_data();
    void randomEditSequences();
};

void TestEdits::addAlongXAxis()
{
    Scene scene(BallGraph({root(0, 1)}), 0);
    const EditResult edit = addBall(scene, 0);
    QVERIFY(!applyEdit(scene, edit));
    QCOMPARE(edit.newBallId, 1);
    const Ball &added = *scene.graph().find(1);
    QCOMPARE(added.kind(), BallKind::Ball1);
    QCOMPARE(added.parents, std::vector<int>{0});
    QCOMPARE(added.radius.staticValue(), 0.8);
    QVERIFY((centerOf(scene, 1) - Eigen::Vector3d(1.8, 0, 0)).norm() < 1e-9);
}

void TestEdits::addFindsFreeDirection()
{
    // The x axis of ball 0 is taken by ball 1: the new ball goes to the free direction nearest
    // the x axis, touching ball 0 and colliding with nothing.
    Scene scene(BallGraph({root(0, 1), ball1(1, 0, 1)}), 0);
    const EditResult edit = addBall(scene, 0);
    QVERIFY(!applyEdit(scene, edit));
    const int added = edit.newBallId;
    QVERIFY(touches(scene, 0, added));
    QVERIFY(scene.collidingPairs().empty());
    const Eigen::Vector3d direction = (centerOf(scene, added)).normalized();
    // Ball 1 at (2,0,0) r 1 blocks directions within about 56° of x (worked out from the
    // distances 1.8 and 2): the chosen one is just beyond that, not somewhere far round.
    const double angle = std::acos(direction.x()) * 180 / M_PI;
    QVERIFY2(angle > 50 && angle < 70, qPrintable(QString::number(angle)));
}

void TestEdits::addRefusedWhenSurrounded()
{
    // Ball 1 sits at (2,0,0); unit roots touch it from the other 11 vertex directions of an
    // icosahedron (ball 0 fills the twelfth): no direction is left for a ball of radius 0.8.
    const double phi = (1 + std::sqrt(5.0)) / 2;
    std::vector<Eigen::Vector3d> vertices;
    for (double a : {-1.0, 1.0})
        for (double b : {-phi, phi}) {
            vertices.emplace_back(0, a, b);
            vertices.emplace_back(a, b, 0);
            vertices.emplace_back(b, 0, a);
        }
    // Turn the icosahedron so that one vertex points along −x, towards ball 0.
    const Eigen::Vector3d first = vertices.front().normalized();
    const Eigen::Quaterniond turn
        = Eigen::Quaterniond::FromTwoVectors(first, -Eigen::Vector3d::UnitX());
    std::vector<Ball> balls{root(0, 1), ball1(1, 0, 1)};
    for (std::size_t i = 1; i < vertices.size(); ++i)
        balls.push_back(root(10 + static_cast<int>(i),
                             1,
                             Eigen::Vector3d(2, 0, 0) + 2.0 * (turn * vertices[i].normalized())));
    Scene scene(BallGraph(balls), 0);
    QVERIFY(scene.collidingPairs().empty());
    const QByteArray before = bytes(scene);
    const EditResult edit = addBall(scene, 1);
    QVERIFY(edit.isRefused());
    QVERIFY(edit.refusal->reason.contains(QStringLiteral("no free direction around ball 1")));
    QVERIFY(applyEdit(scene, edit));
    QCOMPARE(bytes(scene), before);
}

void TestEdits::insertBetween()
{
    Scene scene(BallGraph({root(0, 1), ball1(1, 0, 0.5, 20, -30), ball1(2, 1, 0.5)}), 0);
    const EditResult edit = insertBall(scene, 0);
    QVERIFY(!applyEdit(scene, edit));
    const Ball &inserted = *scene.graph().find(edit.newBallId);
    QCOMPARE(inserted.parents, std::vector<int>{0});
    QCOMPARE(inserted.radius.staticValue(), 0.75);
    QCOMPARE(inserted.theta1.staticValue(), 20.0);
    QCOMPARE(inserted.theta2.staticValue(), -30.0);
    const Ball &moved = *scene.graph().find(1);
    QCOMPARE(moved.parents, std::vector<int>{edit.newBallId});
    QCOMPARE(moved.theta1.staticValue(), 0.0);
    QCOMPARE(moved.theta2.staticValue(), 0.0);
    // N took C's place: it is now ball 0's first child, in C's place in document order.
    QCOMPARE(scene.graph().children(0), std::vector<int>{edit.newBallId});
    QCOMPARE(scene.graph().positionOf(edit.newBallId), 1);
    QVERIFY(touches(scene, 0, edit.newBallId));
    QVERIFY(touches(scene, edit.newBallId, 1));
    QVERIFY(touches(scene, 1, 2));
    verifyPoseIsFresh(scene);
}

void TestEdits::insertWithoutChildrenAdds()
{
    Scene scene(BallGraph({root(0, 1)}), 0);
    const EditResult edit = insertBall(scene, 0);
    QVERIFY(!applyEdit(scene, edit));
    QCOMPARE(scene.graph().find(edit.newBallId)->radius.staticValue(), 0.8);
}

void TestEdits::deleteReattachesChildren()
{
    // 0 - 1 - 2 with 2 bent by 40°: deleting 1 re-attaches 2 to 0 in the same world direction.
    Scene scene(BallGraph({root(0, 1), ball1(1, 0, 1, 0, 30), ball1(2, 1, 0.5, 0, 40)}), 0);
    const Eigen::Vector3d direction = (centerOf(scene, 2) - centerOf(scene, 0)).normalized();
    QVERIFY(!applyEdit(scene, deleteBall(scene, 1)));
    QVERIFY(!scene.graph().contains(1));
    QCOMPARE(scene.graph().find(2)->parents, std::vector<int>{0});
    QVERIFY(touches(scene, 0, 2));
    QVERIFY(((centerOf(scene, 2) - centerOf(scene, 0)).normalized() - direction).norm() < 1e-9);
    verifyPoseIsFresh(scene);
}

void TestEdits::deleteShiftsAnimatedAngles()
{
    Ball child = ball1(2, 1, 0.5);
    child.theta2 = animatedAngle();
    Scene scene(BallGraph({root(0, 1), ball1(1, 0, 1, 0, 30), child}), 0);
    QVERIFY(!applyEdit(scene, deleteBall(scene, 1)));
    const Channel &theta2 = scene.graph().find(2)->theta2;
    QVERIFY(theta2.isAnimated());
    // At frame 0 the child's centre was 2·dir(30°) + 1.5·dir(40°) from ball 0: it keeps that
    // direction, and every key moves by the same amount.
    const double d30 = M_PI / 6, d40 = 40 * M_PI / 180;
    const double kept = std::atan2(2 * std::sin(d30) + 1.5 * std::sin(d40),
                                   2 * std::cos(d30) + 1.5 * std::cos(d40))
                        * 180 / M_PI;
    QVERIFY(std::abs(theta2.keys()[0].value - kept) < 1e-9);
    QVERIFY(std::abs(theta2.keys()[1].value - (kept + 20)) < 1e-9);
}

void TestEdits::deleteTurnsDependentsDown()
{
    // Ball 3 is a triplet on [2, 1]; ball 4 a quadruplet on [3, 2, 1].
    Ball triplet;
    triplet.id = 3;
    triplet.parents = {2, 1};
    triplet.radius = Channel(0.5);
    triplet.phi = Channel(90);
    Ball quadruplet;
    quadruplet.id = 4;
    quadruplet.parents = {3, 2, 1};
    quadruplet.radius = Channel(0.4);
    Scene scene(BallGraph({root(0, 1), ball1(1, 0, 1), ball1(2, 1, 1), triplet, quadruplet}), 0);
    const Eigen::Vector3d oldTriplet = centerOf(scene, 3);
    QVERIFY(scene.pose().satisfied[scene.graph().slotOf(4)]);
    QVERIFY(!applyEdit(scene, deleteBall(scene, 2)));
    // The Ball2 lost parent 2 and became a Ball1 of 1, pointing where it was.
    const Ball &b3 = *scene.graph().find(3);
    QCOMPARE(b3.kind(), BallKind::Ball1);
    QCOMPARE(b3.parents, std::vector<int>{1});
    QVERIFY(((centerOf(scene, 3) - centerOf(scene, 1)).normalized()
             - (oldTriplet - centerOf(scene, 1)).normalized())
                .norm()
            < 1e-9);
    // The Ball3 lost parent 2 and became a Ball2 on [3, 1].
    const Ball &b4 = *scene.graph().find(4);
    QCOMPARE(b4.kind(), BallKind::Ball2);
    QCOMPARE(b4.parents, (std::vector<int>{3, 1}));
    QVERIFY(touches(scene, 4, 3));
    QVERIFY(touches(scene, 4, 1));
    verifyPoseIsFresh(scene);
}

void TestEdits::deleteRootPromotesFirstChild()
{
    Ball rootBall = root(0, 1, {5, 0, 0});
    rootBall.rotation
        = QuatChannel(Eigen::Quaterniond(Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ())));
    Scene scene(
        BallGraph({rootBall, ball1(1, 0, 1, 0, 10), ball1(2, 0, 0.5, 0, 120), ball1(3, 1, 0.5)}),
        0);
    const Eigen::Vector3d c1 = centerOf(scene, 1), c2 = centerOf(scene, 2), c3 = centerOf(scene, 3);
    const Eigen::Matrix3d axes1 = scene.pose().axes[scene.graph().slotOf(1)];
    QVERIFY(!applyEdit(scene, deleteBall(scene, 0)));
    const Ball &promoted = *scene.graph().find(1);
    QCOMPARE(promoted.kind(), BallKind::Ball0);
    QVERIFY((centerOf(scene, 1) - c1).norm() < 1e-9);
    QVERIFY((scene.pose().axes[scene.graph().slotOf(1)] - axes1).norm() < 1e-9);
    // Its own child did not move; the root's other child re-attached to it, same direction.
    QVERIFY((centerOf(scene, 3) - c3).norm() < 1e-9);
    QCOMPARE(scene.graph().find(2)->parents, std::vector<int>{1});
    QVERIFY(((centerOf(scene, 2) - c1).normalized() - (c2 - c1).normalized()).norm() < 1e-9);
    QVERIFY(touches(scene, 1, 2));
}

void TestEdits::triplet()
{
    Scene scene(BallGraph({root(0, 1), ball1(1, 0, 1), ball1(2, 1, 0.6, 0, 70)}), 0);
    const Eigen::Vector3d old = centerOf(scene, 2);
    QVERIFY(!applyEdit(scene, makeTriplet(scene, 2)));
    const Ball &b = *scene.graph().find(2);
    QCOMPARE(b.kind(), BallKind::Ball2);
    QCOMPARE(b.parents, (std::vector<int>{1, 0}));
    QVERIFY(touches(scene, 2, 1));
    QVERIFY(touches(scene, 2, 0));
    // The circle of touching points is x = 1, radius √(1.6² − 1) around the x axis; the point
    // of it nearest where the ball was (in the z = 0 plane, y > 0) is (1, √1.56, 0).
    QVERIFY(old.y() > 0);
    QVERIFY((centerOf(scene, 2) - Eigen::Vector3d(1, std::sqrt(1.56), 0)).norm() < 1e-9);
}

void TestEdits::tripletRefusals_data()
{
    QTest::addColumn<int>("ball");
    QTest::addColumn<QString>("reason");
    QTest::newRow("no grandparent") << 1 << QStringLiteral("ball 1 has no grandparent");
    QTest::newRow("a root") << 0
                            << QStringLiteral("ball 0 is a Ball0; a triplet is made from a Ball1");
}

void TestEdits::tripletRefusals()
{
    QFETCH(int, ball);
    QFETCH(QString, reason);
    Scene scene = straightChain(3);
    const EditResult edit = makeTriplet(scene, ball);
    QVERIFY(edit.isRefused());
    QVERIFY2(edit.refusal->reason.startsWith(reason), qPrintable(edit.refusal->reason));
}

void TestEdits::quadruplet()
{
    // A bent chain 0 - 1 - 2 - 3, each turned 60°: balls 0, 1, 2 have circumradius 2, so a ball
    // of radius 1.2 (reach 2.2) touches all three at height √(2.2² − 4) above (1, √3, 0).
    Scene scene(
        BallGraph({root(0, 1), ball1(1, 0, 1), ball1(2, 1, 1, 0, 60), ball1(3, 2, 1.2, 0, 60)}), 0);
    const Eigen::Vector3d old = centerOf(scene, 3);
    QVERIFY(!applyEdit(scene, makeQuadruplet(scene, 3)));
    const Ball &b = *scene.graph().find(3);
    QCOMPARE(b.kind(), BallKind::Ball3);
    QCOMPARE(b.parents, (std::vector<int>{2, 1, 0}));
    QVERIFY(scene.pose().satisfied[scene.graph().slotOf(3)]);
    for (int parent : {2, 1, 0})
        QVERIFY(touches(scene, 3, parent));
    QVERIFY(std::abs((centerOf(scene, 3) - Eigen::Vector3d(1, std::sqrt(3.0), 0)).norm()
                     - std::sqrt(0.84))
            < 1e-9);
    // The side nearer where it was: the mirror image is farther.
    Ball mirrored = b;
    mirrored.side = -b.side;
    ParentPlacements parents;
    for (int i = 0; i < 3; ++i) {
        const int slot = scene.graph().slotOf(b.parents[i]);
        parents.centers[i] = &scene.pose().centers[slot];
        parents.axes[i] = &scene.pose().axes[slot];
        parents.radii[i] = scene.pose().radii[slot];
    }
    const Placement other = placeBall(mirrored, parents, 0);
    QVERIFY((centerOf(scene, 3) - old).norm() <= (other.center - old).norm());
}

void TestEdits::quadrupletRefusals()
{
    Scene chain = straightChain(3);
    const EditResult tooShort = makeQuadruplet(chain, 2);
    QVERIFY(tooShort.isRefused());
    QVERIFY(tooShort.refusal->reason.contains(QStringLiteral("great-grandparent")));
    // A straight chain: ball 3 cannot touch 0 and 2 at once.
    Scene straight = straightChain(4);
    const EditResult unreachable = makeQuadruplet(straight, 3);
    QVERIFY(unreachable.isRefused());
    QVERIFY2(unreachable.refusal->reason.contains(QStringLiteral("cannot touch")),
             qPrintable(unreachable.refusal->reason));
}

void TestEdits::smoothAndUnsmooth_data()
{
    QTest::addColumn<bool>("smooth");
    QTest::addColumn<double>("factor");
    QTest::newRow("smooth") << true << 0.95;
    QTest::newRow("unsmooth") << false << 1 / 0.95;
}

void TestEdits::smoothAndUnsmooth()
{
    QFETCH(bool, smooth);
    QFETCH(double, factor);
    Ball animated = ball1(3, 0, 0.3);
    Channel theta1;
    Key free{0, 20, Interpolation::Bezier, HandleType::Free, {-2, -4}, {2, 6}};
    theta1.setKeys({free, {10, -10, Interpolation::Linear}});
    animated.theta1 = theta1;
    Scene scene(
        BallGraph({root(0, 1), ball1(1, 0, 1, 10, 20), ball1(2, 1, 0.5, -30, 40), animated}), 0);
    const EditResult edit
        = runEdit(scene, smooth ? EditOperation::Smooth : EditOperation::Unsmooth, 1);
    QVERIFY(!applyEdit(scene, edit));
    const BallGraph &graph = scene.graph();
    QCOMPARE(graph.find(1)->theta1.staticValue(), 10 * factor);
    QCOMPARE(graph.find(1)->theta2.staticValue(), 20 * factor);
    QCOMPARE(graph.find(2)->theta1.staticValue(), -30 * factor);
    // Ball 3 is not in ball 1's subtree.
    QCOMPARE(graph.find(3)->theta1.keys()[0].value, 20.0);
    // The whole model: every key value and handle.
    QVERIFY(!applyEdit(
        scene,
        runEdit(scene, smooth ? EditOperation::Smooth : EditOperation::Unsmooth, std::nullopt)));
    const Key &key = scene.graph().find(3)->theta1.keys()[0];
    QVERIFY(std::abs(key.value - 20 * factor) < 1e-12);
    QVERIFY(std::abs(key.right.y() - 6 * factor) < 1e-12);
    QVERIFY(std::abs(key.left.y() + 4 * factor) < 1e-12);
    QVERIFY(std::abs(scene.graph().find(1)->theta1.staticValue() - 10 * factor * factor) < 1e-12);
}

void TestEdits::setDof()
{
    Ball animated = ball1(2, 0, 0.5, 0, 0);
    animated.theta1 = animatedAngle();
    Scene scene(BallGraph({root(0, 1), ball1(1, 0, 0.5), animated}), 0);
    scene.setFrame(5);
    // Static channel without auto-key: the value changes.
    QVERIFY(!applyEdit(scene, nereid::setDof(scene, 1, Dof::Theta2, 45, false)));
    QCOMPARE(scene.graph().find(1)->theta2.staticValue(), 45.0);
    QVERIFY(!scene.graph().find(1)->theta2.isAnimated());
    // With auto-key: a key at the current frame.
    QVERIFY(!applyEdit(scene, nereid::setDof(scene, 1, Dof::Theta1, -20, true)));
    QVERIFY(scene.graph().find(1)->theta1.isAnimated());
    QCOMPARE(scene.graph().find(1)->theta1.keys().front().frame, 5.0);
    QCOMPARE(scene.graph().find(1)->theta1.evaluate(5), -20.0);
    // An animated channel always gets a key.
    QVERIFY(!applyEdit(scene, nereid::setDof(scene, 2, Dof::Theta1, 50, false)));
    QCOMPARE(scene.graph().find(2)->theta1.keys().size(), std::size_t(3));
    QCOMPARE(scene.graph().find(2)->theta1.evaluate(5), 50.0);
    // Radius.
    QVERIFY(!applyEdit(scene, nereid::setDof(scene, 1, Dof::Radius, 0.25, false)));
    QCOMPARE(radiusOf(scene, 1), 0.25);
    QVERIFY(touches(scene, 0, 1));
    verifyPoseIsFresh(scene);
}

void TestEdits::setDofRefusals_data()
{
    QTest::addColumn<int>("ball");
    QTest::addColumn<int>("dof");
    QTest::addColumn<double>("value");
    QTest::addColumn<QString>("reason");
    QTest::newRow("phi on a Ball1")
        << 1 << int(Dof::Phi) << 3.0 << QStringLiteral("ball 1 is a Ball1 and has no phi");
    QTest::newRow("theta on a root")
        << 0 << int(Dof::Theta1) << 3.0 << QStringLiteral("ball 0 is a Ball0 and has no theta1");
    QTest::newRow("zero radius") << 1 << int(Dof::Radius) << 0.0
                                 << QStringLiteral("a radius must be greater than 0");
    QTest::newRow("NaN") << 1 << int(Dof::Theta1) << std::nan("")
                         << QStringLiteral("theta1 must be a finite number");
}

void TestEdits::setDofRefusals()
{
    QFETCH(int, ball);
    QFETCH(int, dof);
    QFETCH(double, value);
    QFETCH(QString, reason);
    Scene scene = straightChain(2);
    const EditResult edit = nereid::setDof(scene, ball, Dof(dof), value, false);
    QVERIFY(edit.isRefused());
    QCOMPARE(edit.refusal->reason, reason);
}

void TestEdits::moveTowardPoint()
{
    Ball triplet;
    triplet.id = 3;
    triplet.parents = {2, 1};
    triplet.radius = Channel(0.5);
    Ball quadruplet;
    quadruplet.id = 4;
    quadruplet.parents = {3, 2, 1};
    quadruplet.radius = Channel(0.2);
    Scene scene(BallGraph({root(0, 1), ball1(1, 0, 1), ball1(2, 1, 1), triplet, quadruplet}), 0);
    // A Ball1 turns about its parent to point at the target.
    const Eigen::Vector3d target(2, 3, 1);
    QVERIFY(!applyEdit(scene, nereid::moveTowardPoint(scene, 1, target, false)));
    QVERIFY(((centerOf(scene, 1) - centerOf(scene, 0)).normalized() - target.normalized()).norm()
            < 1e-9);
    // A Ball2 turns phi to come as near the target as it can.
    const Eigen::Vector3d c2 = centerOf(scene, 2), c1 = centerOf(scene, 1);
    const Eigen::Vector3d axis = (c1 - c2).normalized();
    const Eigen::Vector3d side = axis.unitOrthogonal();
    const Eigen::Vector3d aim = c2 + 5 * side;
    QVERIFY(!applyEdit(scene, nereid::moveTowardPoint(scene, 3, aim, false)));
    const Eigen::Vector3d offset = centerOf(scene, 3) - c2;
    const Eigen::Vector3d radial = offset - offset.dot(axis) * axis;
    QVERIFY((radial.normalized() - side).norm() < 1e-9);
    // A root moves.
    QVERIFY(!applyEdit(scene, nereid::moveTowardPoint(scene, 0, {1, 2, 3}, false)));
    QVERIFY((centerOf(scene, 0) - Eigen::Vector3d(1, 2, 3)).norm() < 1e-12);
    // A Ball3 cannot be dragged.
    const EditResult refused = nereid::moveTowardPoint(scene, 4, {0, 0, 0}, false);
    QVERIFY(refused.isRefused());
    verifyPoseIsFresh(scene);
}

void TestEdits::reparentRefusesCycle()
{
    Scene scene = straightChain(4);
    const EditResult cycle = reparentBall(scene, 1, 3);
    QVERIFY(cycle.isRefused());
    QVERIFY(cycle.refusal->reason.contains(QStringLiteral("cycle")));
    // Re-parenting keeps the world direction from the new parent: ball 2 (at (1.5, 0, 0)) joins
    // the root at (10, 0, 0) on its −x side, at (8.5, 0, 0).
    Scene branch(BallGraph({root(0, 1), root(1, 1, {10, 0, 0}), ball1(2, 0, 0.5)}), 0);
    QVERIFY(!applyEdit(branch, reparentBall(branch, 2, 1)));
    QCOMPARE(branch.graph().find(2)->parents, std::vector<int>{1});
    QVERIFY((centerOf(branch, 2) - Eigen::Vector3d(8.5, 0, 0)).norm() < 1e-9);
    // Onto a ball where it would collide: refused, naming the pair.
    Scene crowded(BallGraph({root(0, 1), ball1(1, 0, 1), ball1(2, 0, 0.5, 0, 90)}), 0);
    const auto refusal = applyEdit(crowded, reparentBall(crowded, 2, 1));
    QVERIFY(refusal);
    QCOMPARE(refusal->collisions, (std::vector<std::pair<int, int>>{{0, 2}}));
}

void TestEdits::collisionIsRefused()
{
    // Turning ball 2 back onto ball 0 would make them collide: refused, nothing changes.
    Scene scene = straightChain(3);
    const QByteArray before = bytes(scene);
    const EditResult edit = nereid::setDof(scene, 2, Dof::Theta2, 170, false);
    const auto refusal = applyEdit(scene, edit);
    QVERIFY(refusal);
    QCOMPARE(refusal->collisions, (std::vector<std::pair<int, int>>{{0, 2}}));
    QCOMPARE(refusal->reason, QStringLiteral("ball 0 would collide with ball 2"));
    QCOMPARE(bytes(scene), before);
    verifyPoseIsFresh(scene);
    // Just short of the limit (ball 2 at distance 2 from ball 0 means 120°... ) it is allowed.
    QVERIFY(!applyEdit(scene, nereid::setDof(scene, 2, Dof::Theta2, 119, false)));
    QVERIFY(applyEdit(scene, nereid::setDof(scene, 2, Dof::Theta2, 121, false)));
}

void TestEdits::existingOverlapDoesNotBlock()
{
    // Two roots overlap in the file: edits elsewhere, or ones that keep that pair, still work.
    Scene scene(BallGraph({root(0, 1), root(1, 1, {1, 0, 0}), root(5, 0.5, {10, 0, 0})}), 0);
    QCOMPARE(scene.collidingPairs(), (std::vector<std::pair<int, int>>{{0, 1}}));
    QVERIFY(!applyEdit(scene, nereid::moveTowardPoint(scene, 5, {12, 0, 0}, false)));
    QVERIFY(!applyEdit(scene, nereid::moveTowardPoint(scene, 1, {1.2, 0, 0}, false)));
    // But making a new overlapping pair is refused.
    QVERIFY(applyEdit(scene, nereid::moveTowardPoint(scene, 5, {1.5, 0.5, 0}, false)));
}

void TestEdits::unknownIdIsRefused_data()
{
    QTest::addColumn<int>("operation");
    for (EditOperation op : {EditOperation::Add,
                             EditOperation::Insert,
                             EditOperation::Delete,
                             EditOperation::Triplet,
                             EditOperation::Quadruplet,
                             EditOperation::Smooth,
                             EditOperation::Unsmooth})
        QTest::newRow(qPrintable(editOperationName(op))) << int(op);
}

void TestEdits::unknownIdIsRefused()
{
    QFETCH(int, operation);
    Scene scene = straightChain(2);
    const EditResult edit = runEdit(scene, EditOperation(operation), 42);
    QVERIFY(edit.isRefused());
    QCOMPARE(edit.refusal->reason, QStringLiteral("no ball has id 42"));
}

void TestEdits::randomEditSequences_data()
{
    QTest::addColumn<quint32>("seed");
    for (quint32 seed = 1; seed <= 20; ++seed)
        QTest::newRow(qPrintable(QStringLiteral("seed %1").arg(seed))) << seed;
}

void TestEdits::randomEditSequences()
{
    // Grown by random edits (each checked), the creature never collides, and the scene's
    // incremental pose and index always agree with a fresh evaluation.
    QFETCH(quint32, seed);
    const BallGraph grown = test::randomCreature(seed, 60);
    Scene scene(grown, 0);
    QVERIFY(scene.collidingPairs().empty());
    QVERIFY(collidingPairs(scene.graph(), evaluatePose(scene.graph(), 0)).empty());
    std::mt19937 random(seed);
    for (int step = 0; step < 120; ++step) {
        const std::vector<int> &order = scene.graph().order();
        const int id = scene.graph().atSlot(order[random() % order.size()]).id;
        const auto operation = EditOperation(random() % 7);
        EditResult edit
            = random() % 3 == 0
                  ? nereid::setDof(scene, id, Dof::Radius, 0.1 + (random() % 100) / 50.0, false)
                  : runEdit(scene, operation, id);
        const QByteArray before = bytes(scene);
        const auto refusal = applyEdit(scene, edit);
        if (refusal)
            QCOMPARE(bytes(scene), before);
        if (scene.graph().isEmpty())
            break;
        verifyPoseIsFresh(scene);
        QVERIFY(scene.collidingPairs().empty());
        QCOMPARE(scene.collidingPairs(),
                 collidingPairs(scene.graph(), evaluatePose(scene.graph(), 0)));
    }
}

QTEST_GUILESS_MAIN(TestEdits)
#include "tst_edits.moc"
