#include "animation/swimcycle.h"
#include "model/collisions.h"
#include "model/documentio.h"
#include "model/kinematics.h"
#include "model/swimedit.h"
#include "tests/support/randomcreature.h"

#include <QTest>

#include <cmath>

using namespace nereid;

/// The swim-cycle generator: its keys reproduce the wave formula at the keyed frames, the cycle
/// joins smoothly at the seam, the tail swings about 0.2 body lengths, and a colliding cycle
/// is refused naming a frame.
class TestSwimCycle : public QObject
{
    Q_OBJECT

private slots:
    void keysFollowFormulaAndSeamIsSmooth_data();
    void keysFollowFormulaAndSeamIsSmooth();
    void strouhalPeriod();
    void chainTailAmplitude();
    void collidingCycleIsRefused();
    void plausibleJointAngles_data();
    void plausibleJointAngles();
};

namespace {

SwimChain evenChain(int joints)
{
    SwimChain chain;
    for (int i = 0; i < joints; ++i) {
        chain.jointPositions.push_back(double(i) / joints);
        chain.segmentLengths.push_back(1.0 / joints);
    }
    return chain;
}

} // namespace

void TestSwimCycle::keysFollowFormulaAndSeamIsSmooth_data()
{
    QTest::addColumn<int>("style");
    for (SwimStyle s : {SwimStyle::Anguilliform,
                        SwimStyle::Carangiform,
                        SwimStyle::Thunniform,
                        SwimStyle::OctopusArm,
                        SwimStyle::JellyfishBell})
        QTest::newRow(swimStyleName(s)) << int(s);
}

void TestSwimCycle::keysFollowFormulaAndSeamIsSmooth()
{
    QFETCH(int, style);
    SwimParameters params;
    params.style = SwimStyle(style);
    params.period = 30;
    params.startFrame = 6;
    params.keysPerCycle = 10;
    const SwimChain chain = evenChain(10);
    const std::vector<double> rest(10, 3.0);
    const std::vector<Channel> channels = swimCycleChannels(chain, params, rest);
    QCOMPARE(channels.size(), std::size_t(10));
    const double a0 = calibrateSwimAmplitude(chain, params);
    // The largest joint turn (degrees): the amplitude per body length times a segment.
    const double peak = a0 * chain.segmentLengths.front();
    QVERIFY2(peak > 1 && peak < 90, qPrintable(QString::number(peak)));
    double worst = 0;
    for (std::size_t j = 0; j < channels.size(); ++j) {
        const Channel &c = channels[j];
        QCOMPARE(c.extrapolation(), Extrapolation::Cycle);
        QCOMPARE(c.keys().size(), std::size_t(11));
        // At the keyed frames: exactly the formula.
        for (const Key &k : c.keys()) {
            const double expected = 3.0
                                    + chain.segmentLengths[j]
                                          * swimAngle(params, a0, chain.jointPositions[j], k.frame);
            QCOMPARE(swimJointAngle(chain, params, a0, j, k.frame), expected - 3.0);
            QVERIFY(std::abs(c.evaluate(k.frame) - expected) < 1e-9);
        }
        // In between: close to the formula (a Hermite cubic of the wave).
        for (double t = 6; t < 36; t += 0.37)
            worst = std::max(
                worst, std::abs(c.evaluate(t) - 3.0 - swimJointAngle(chain, params, a0, j, t)));
        // The seam: value and slope continuous.
        const double h = 1e-4;
        for (double seam : {6.0, 36.0, 66.0}) {
            QVERIFY(std::abs(c.evaluate(seam - h) - c.evaluate(seam + h)) < 1e-3 * (1 + peak));
            const double left = (c.evaluate(seam - h) - c.evaluate(seam - 2 * h)) / h;
            const double right = (c.evaluate(seam + 2 * h) - c.evaluate(seam + h)) / h;
            QVERIFY2(std::abs(left - right) < 1e-2 * (1 + std::abs(left)),
                     qPrintable(QStringLiteral("%1 vs %2").arg(left).arg(right)));
        }
    }
    qInfo("%s: largest joint turn %.2f°, worst deviation between keys %.3f°",
          swimStyleName(params.style),
          peak,
          worst);
    QVERIFY(worst < 0.05 * peak);
}

void TestSwimCycle::strouhalPeriod()
{
    // St 0.3, 1 body length per second, tail 0.2 L (0.4 L peak to peak): 0.75 Hz → 32 frames.
    QVERIFY(std::abs(periodFromStrouhal(0.3, 1.0, 0.2, 24) - 32) < 1e-9);
}

void TestSwimCycle::chainTailAmplitude()
{
    Scene scene(test::taperedChain(12));
    SwimParameters params;
    params.style = SwimStyle::Anguilliform;
    params.period = 24;
    const EditResult edit = generateSwimCycle(scene, 1, params);
    QVERIFY2(!edit.isRefused(), edit.isRefused() ? qPrintable(edit.refusal->reason) : "");
    QCOMPARE(edit.change.balls.size(), std::size_t(12));
    QVERIFY(!applyEdit(scene, edit));
    double length = 0;
    swimChainGeometry(scene.graph(), swimChainBalls(scene.graph(), 1), &length);
    double peak = 0;
    const int tip = scene.graph().slotOf(12);
    for (int f = 0; f < 24; ++f) {
        const Pose pose = evaluatePose(scene.graph(), f);
        peak = std::max(peak, std::abs(pose.centers[tip].y()));
        QVERIFY(collidingPairs(scene.graph(), pose).empty());
    }
    // The tip ball's centre, a little short of the far end the calibration measures.
    qInfo("tip excursion %.3f body lengths", peak / length);
    QVERIFY(peak / length > 0.15 && peak / length < 0.22);
}

void TestSwimCycle::collidingCycleIsRefused()
{
    Scene scene(test::taperedChain(20));
    SwimParameters params;
    params.style = SwimStyle::Anguilliform;
    params.tailAmplitude = 0.6; // so large that the body folds onto itself
    params.wavelength = 0.65;
    params.period = 24;
    const EditResult edit = generateSwimCycle(scene, 1, params);
    QVERIFY(edit.isRefused());
    QVERIFY2(edit.refusal->reason.startsWith(QStringLiteral("at frame ")),
             qPrintable(edit.refusal->reason));
    QCOMPARE(edit.refusal->collisions.size(), std::size_t(1));
}

void TestSwimCycle::plausibleJointAngles_data()
{
    QTest::addColumn<QString>("creature");
    QTest::addColumn<int>("chain");
    QTest::addColumn<int>("style");
    QTest::addColumn<double>("maxTurn");
    // The example fish's spine and one octopus arm, with the λ ≈ 1 presets (and the eel's):
    // every joint stays well short of folding the body, which the joint-per-wave-value
    // conversion did not (over 60° a joint on the fish).
    QTest::newRow("fish carangiform")
        << QStringLiteral("fish") << 1 << int(SwimStyle::Carangiform) << 35.0;
    QTest::newRow("fish thunniform")
        << QStringLiteral("fish") << 1 << int(SwimStyle::Thunniform) << 35.0;
    QTest::newRow("fish anguilliform")
        << QStringLiteral("fish") << 1 << int(SwimStyle::Anguilliform) << 30.0;
    QTest::newRow("arm carangiform")
        << QStringLiteral("octopus") << 3 << int(SwimStyle::Carangiform) << 30.0;
    QTest::newRow("arm thunniform")
        << QStringLiteral("octopus") << 3 << int(SwimStyle::Thunniform) << 30.0;
    QTest::newRow("arm octopus-arm")
        << QStringLiteral("octopus") << 3 << int(SwimStyle::OctopusArm) << 30.0;
}

void TestSwimCycle::plausibleJointAngles()
{
    QFETCH(QString, creature);
    QFETCH(int, chain);
    QFETCH(int, style);
    QFETCH(double, maxTurn);
    const QString path
        = QFINDTESTDATA(QStringLiteral("../../resources/creatures/%1.nereid").arg(creature));
    LoadResult loaded = loadDocument(path);
    QVERIFY2(loaded.document, qPrintable(path + u' ' + loaded.error));
    const BallGraph &graph = loaded.document->graph;
    const std::vector<int> balls = swimChainBalls(graph, chain);
    QVERIFY(balls.size() >= 8);
    double length = 0;
    const SwimChain geometry = swimChainGeometry(graph, balls, &length);
    SwimParameters params = swimPreset(SwimStyle(style));
    params.period = 24;
    const std::vector<Channel> channels
        = swimCycleChannels(geometry, params, std::vector<double>(balls.size(), 0.0));

    // Every joint's swing.
    double largest = 0;
    for (const Channel &c : channels)
        for (const Key &k : c.keys())
            largest = std::max(largest, std::abs(k.value));
    // The tail's: the chain alone, straight at rest, posed by those keys.
    Ball root;
    root.id = 0;
    std::vector<Ball> straight{root};
    for (std::size_t i = 0; i < balls.size(); ++i) {
        Ball b;
        b.id = int(i) + 1;
        b.parents = {int(i)};
        b.radius = graph.find(balls[i])->radius;
        b.theta2 = channels[i];
        straight.push_back(b);
    }
    straight.front().radius = graph.find(graph.find(balls.front())->primaryParent())->radius;
    const BallGraph posed(straight);
    double excursion = 0;
    for (int f = 0; f < 24; ++f) {
        const Pose pose = evaluatePose(posed, f);
        for (std::size_t i = balls.size() / 2; i <= balls.size(); ++i)
            excursion = std::max(excursion, std::abs(pose.centers[posed.slotOf(int(i))].y()));
    }
    qInfo("%s: largest joint turn %.1f°, rear swing %.3f body lengths",
          qPrintable(QString::fromLatin1(QTest::currentDataTag())),
          largest,
          excursion / length);
    QVERIFY2(largest < maxTurn, qPrintable(QString::number(largest)));
    // About the 0.2 body lengths asked for (ball centres, a little short of the far side).
    QVERIFY2(excursion / length > 0.15 && excursion / length < 0.22,
             qPrintable(QString::number(excursion / length)));
}

QTEST_MAIN(TestSwimCycle)
#include "tst_swimcycle.moc"
