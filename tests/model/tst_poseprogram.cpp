// The packed pose program behind evaluatePoseInto() against a straightforward per-ball
// evaluation with placeBall(), over random animated documents at random frames.
#include "model/kinematics.h"
#include "tests/support/randomcreature.h"

#include <QTest>

#include <cmath>
#include <random>

using namespace nereid;

namespace {

constexpr double kTolerance = 1e-12;

/// Each ball placed by placeBall() from its Ball, parents first: the reference.
Pose referencePose(const BallGraph &graph, double frame)
{
    Pose pose;
    pose.frame = frame;
    pose.resize(graph.slotCount());
    for (int slot = 0; slot < graph.slotCount(); ++slot)
        pose.radii[slot] = 0;
    for (int slot : graph.evaluationOrder()) {
        ParentPlacements parents;
        const std::array<int, 3> &parentSlots = graph.parentSlots(slot);
        for (int i = 0; i < 3 && parentSlots[i] >= 0; ++i) {
            parents.centers[i] = &pose.centers[parentSlots[i]];
            parents.axes[i] = &pose.axes[parentSlots[i]];
            parents.radii[i] = pose.radii[parentSlots[i]];
        }
        const Placement placement = placeBall(graph.atSlot(slot), parents, frame);
        pose.centers[slot] = placement.center;
        pose.axes[slot] = placement.axes;
        pose.radii[slot] = placement.radius;
        pose.satisfied[slot] = placement.satisfied ? 1 : 0;
    }
    return pose;
}

/// Keys at random frames with every interpolation and handle type mixed, sometimes one key.
Channel randomChannel(std::mt19937 &random, double low, double high)
{
    std::uniform_real_distribution<double> value(low, high);
    std::uniform_real_distribution<double> offset(-3, 3);
    const int count = random() % 5 == 0 ? 1 : 2 + static_cast<int>(random() % 6);
    std::vector<Key> keys;
    double frame = std::uniform_real_distribution<double>(-10, 10)(random);
    for (int i = 0; i < count; ++i) {
        Key key;
        key.frame = frame;
        key.value = value(random);
        key.interp = static_cast<Interpolation>(random() % 4);
        key.handles = static_cast<HandleType>(random() % 5);
        key.left = {-std::abs(offset(random)), offset(random)};
        key.right = {std::abs(offset(random)), offset(random)};
        keys.push_back(key);
        frame += 0.5 + std::uniform_real_distribution<double>(0, 12)(random);
    }
    Channel channel;
    channel.setKeys(std::move(keys));
    channel.setExtrapolation(random() % 2 ? Extrapolation::Cycle : Extrapolation::Constant);
    return channel;
}

/// The same keys with one interpolation everywhere (the program's uniform cases).
Channel uniformChannel(std::mt19937 &random, double low, double high)
{
    Channel channel = randomChannel(random, low, high);
    std::vector<Key> keys = channel.keys();
    const auto interp = static_cast<Interpolation>(random() % 4);
    for (Key &key : keys)
        key.interp = interp;
    channel.setKeys(std::move(keys));
    return channel;
}

/// A random graph of every kind, with animated radii, roots (translation and rotation) and
/// angles of mixed and uniform interpolation, and channels sharing key frames.
BallGraph randomAnimatedGraph(std::uint32_t seed)
{
    const BallGraph base = test::randomGraph(seed, {80, true, 0.2, 2.0});
    std::mt19937 random(seed * 7919 + 1);
    std::vector<Ball> balls;
    for (int slot : base.order()) {
        Ball ball = base.atSlot(slot);
        const auto pick = [&](double low, double high) {
            return random() % 2 ? randomChannel(random, low, high)
                                : uniformChannel(random, low, high);
        };
        if (random() % 3 == 0)
            ball.radius = pick(0.2, 2.0);
        switch (ball.kind()) {
        case BallKind::Ball0:
            for (Channel &axis : ball.translation)
                axis = random() % 2 ? pick(-10, 10) : Channel(3.0);
            if (random() % 2) {
                std::vector<QuatChannel::Key> keys;
                for (int k = 0; k < 3; ++k) {
                    QuatChannel::Key key;
                    key.frame = 8.0 * k;
                    key.value = Eigen::Quaterniond(1.0 + k, 0.3 * k, -0.2, 0.5).normalized();
                    key.interp = static_cast<Interpolation>(random() % 4);
                    keys.push_back(key);
                }
                ball.rotation.setKeys(std::move(keys));
                ball.rotation.setExtrapolation(Extrapolation::Cycle);
            }
            break;
        case BallKind::Ball1:
            if (random() % 2) {
                // theta2 keyed at theta1's frames: the two share one key-time track.
                ball.theta1 = pick(-90, 90);
                std::vector<Key> keys = ball.theta1.keys();
                for (Key &key : keys)
                    key.value = -0.5 * key.value + 3;
                ball.theta2.setKeys(std::move(keys));
                ball.theta2.setExtrapolation(ball.theta1.extrapolation());
            }
            break;
        case BallKind::Ball2:
            if (random() % 2)
                ball.phi = pick(-180, 180);
            break;
        case BallKind::Ball3:
            break;
        }
        balls.push_back(std::move(ball));
    }
    return BallGraph(std::move(balls));
}

/// Frames before, inside and after every key range: whole frames (often on a key), fractions
/// and far cycles.
std::vector<double> randomFrames(std::mt19937 &random)
{
    std::vector<double> frames{0, 1, 8, 16, -25, 200};
    std::uniform_real_distribution<double> frame(-40, 120);
    for (int i = 0; i < 20; ++i)
        frames.push_back(frame(random));
    return frames;
}

void comparePoses(const Pose &actual, const Pose &expected, const BallGraph &graph)
{
    QCOMPARE(actual.slotCount(), expected.slotCount());
    for (int slot = 0; slot < graph.slotCount(); ++slot) {
        const QByteArray where = "slot " + QByteArray::number(slot) + " at frame "
                                 + QByteArray::number(expected.frame, 'g', 17);
        QVERIFY2((actual.centers[slot] - expected.centers[slot]).lpNorm<Eigen::Infinity>()
                     <= kTolerance,
                 where);
        QVERIFY2((actual.axes[slot] - expected.axes[slot]).lpNorm<Eigen::Infinity>() <= kTolerance,
                 where);
        QVERIFY2(std::abs(actual.radii[slot] - expected.radii[slot]) <= kTolerance, where);
        QCOMPARE(actual.satisfied[slot], expected.satisfied[slot]);
    }
}

} // namespace

class TestPoseProgram : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void matchesReference_data();
    void matchesReference();
    void followsChanges();
    void sharesKeyFrames();
};

void TestPoseProgram::matchesReference_data()
{
    QTest::addColumn<std::uint32_t>("seed");
    for (std::uint32_t seed = 1; seed <= 40; ++seed)
        QTest::addRow("seed %u", seed) << seed;
}

void TestPoseProgram::matchesReference()
{
    QFETCH(std::uint32_t, seed);
    const BallGraph graph = randomAnimatedGraph(seed);
    std::mt19937 random(seed);
    Pose pose; // reused, as playback does
    for (double frame : randomFrames(random)) {
        evaluatePoseInto(pose, graph, frame);
        comparePoses(pose, referencePose(graph, frame), graph);
        if (QTest::currentTestFailed())
            return;
    }
}

void TestPoseProgram::followsChanges()
{
    // A copy shares the compiled program; changing one graph must not change the other's pose.
    BallGraph graph = randomAnimatedGraph(99);
    const BallGraph copy = graph;
    const Pose before = evaluatePose(copy, 5.5);
    std::mt19937 random(4);

    // Replace a Ball1's angles, remove a leaf (leaving a free slot), insert a new ball.
    GraphChange change;
    for (int slot : graph.order()) {
        const Ball &ball = graph.atSlot(slot);
        if (ball.kind() == BallKind::Ball1) {
            Ball after = ball;
            after.theta1 = randomChannel(random, -90, 90);
            after.theta2 = Channel(17.0);
            change.replace(ball, after);
            break;
        }
    }
    graph.apply(change);
    comparePoses(evaluatePose(graph, 5.5), referencePose(graph, 5.5), graph);
    comparePoses(evaluatePose(copy, 5.5), before, copy);

    const int leaf = graph.atSlot(graph.evaluationOrder().back()).id;
    GraphChange removal;
    removal.balls.push_back({leaf, *graph.find(leaf), std::nullopt, graph.positionOf(leaf)});
    graph.apply(removal);
    QVERIFY(graph.size() < graph.slotCount());
    const Pose removed = evaluatePose(graph, 5.5);
    comparePoses(removed, referencePose(graph, 5.5), graph);

    Ball added;
    added.id = graph.nextId();
    added.parents = {graph.atSlot(graph.order().front()).id};
    added.radius = Channel(0.4);
    added.theta1 = uniformChannel(random, -30, 30);
    GraphChange insertion;
    insertion.balls.push_back({added.id, std::nullopt, added, 0});
    graph.apply(insertion);
    comparePoses(evaluatePose(graph, 5.5), referencePose(graph, 5.5), graph);
    comparePoses(evaluatePose(graph, -3.25), referencePose(graph, -3.25), graph);
}

void TestPoseProgram::sharesKeyFrames()
{
    // Every angle of the animated chain is keyed at 0, 12, 24 and every radius at 0, 24: two
    // key-time tracks, whatever the length.
    const BallGraph graph = test::chain(500, true);
    QCOMPARE(graph.poseProgram().tracks.size(), std::size_t(2));
    QCOMPARE(graph.poseProgram().steps.size(), std::size_t(501));
    for (double frame : {0.0, 3.5, 12.0, 30.1, -7.0}) {
        const Pose pose = evaluatePose(graph, frame);
        comparePoses(pose, referencePose(graph, frame), graph);
    }
}

QTEST_GUILESS_MAIN(TestPoseProgram)
#include "tst_poseprogram.moc"
