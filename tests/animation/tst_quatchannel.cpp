// Tests of the rotation channel: normalization, slerp, shorter arc, the smooth spline's key
// interpolation and C1 continuity with uneven key spacing, extrapolation and editing.
#include "animation/quatchannel.h"

#include <QTest>

#include <cmath>
#include <numbers>
#include <random>

using namespace nereid;
using Eigen::Quaterniond;
using Eigen::Vector3d;

Q_DECLARE_METATYPE(nereid::Interpolation)

#define COMPARE_NEAR(actual, expected, tolerance) \
    do { \
        const double actual_ = (actual); \
        const double expected_ = (expected); \
        if (!(std::abs(actual_ - expected_) <= (tolerance))) \
            QFAIL(qPrintable(QStringLiteral("%1 is %2, expected %3 (tolerance %4)") \
                                 .arg(QLatin1String(#actual)) \
                                 .arg(actual_, 0, 'g', 17) \
                                 .arg(expected_, 0, 'g', 17) \
                                 .arg(double(tolerance)))); \
    } while (false)

// Same rotation (q and -q are the same rotation).
#define COMPARE_ROTATION(actual, expected, tolerance) \
    COMPARE_NEAR((actual).angularDistance(expected), 0.0, tolerance)

namespace {

constexpr double degree = std::numbers::pi / 180;

Quaterniond rotZ(double degrees)
{
    return Quaterniond(Eigen::AngleAxisd(degrees * degree, Vector3d::UnitZ()));
}

Quaterniond randomRotation(std::mt19937 &rng)
{
    std::normal_distribution<double> normal;
    Quaterniond q(normal(rng), normal(rng), normal(rng), normal(rng));
    return q.normalized();
}

QuatChannel::Key makeKey(double frame, const Quaterniond &q, Interpolation interp)
{
    QuatChannel::Key key;
    key.frame = frame;
    key.value = q;
    key.interp = interp;
    return key;
}

QuatChannel makeChannel(std::vector<QuatChannel::Key> keys,
                        Extrapolation e = Extrapolation::Constant)
{
    QuatChannel channel;
    channel.setKeys(std::move(keys));
    channel.setExtrapolation(e);
    return channel;
}

// Random keys, random sign, unevenly spaced.
std::vector<QuatChannel::Key> randomKeys(std::mt19937 &rng, Interpolation interp, int count)
{
    std::uniform_real_distribution<double> gap(0.3, 6.0);
    std::vector<QuatChannel::Key> keys;
    double frame = gap(rng);
    for (int i = 0; i < count; ++i) {
        keys.push_back(makeKey(frame, randomRotation(rng), interp));
        frame += gap(rng);
    }
    return keys;
}

// Body-frame rotation vector (axis * angle) from a to b, whichever sign b has.
Vector3d rotationVector(const Quaterniond &a, const Quaterniond &b)
{
    const Eigen::AngleAxisd relative(a.conjugate() * b);
    double angle = relative.angle();
    if (angle > std::numbers::pi)
        angle -= 2 * std::numbers::pi;
    return relative.axis() * angle;
}

// Angular velocity (radians per frame, body frame) just before (side -1) or just after (+1)
// a frame, by a second-order one-sided difference.
Vector3d angularVelocity(const QuatChannel &channel, double frame, int side)
{
    const double h = 1e-4 * side;
    const Quaterniond q = channel.evaluate(frame);
    const Vector3d a1 = rotationVector(q, channel.evaluate(frame + h));
    const Vector3d a2 = rotationVector(q, channel.evaluate(frame + 2 * h));
    return (4 * a1 - a2) / (2 * h);
}

} // namespace

// QuatChannel unit tests.
class TestQuatChannel : public QObject
{
    Q_OBJECT

private slots:
    void staticValue();
    void normalizesKeys();
    void slerp_data();
    void slerp();
    void shorterArc_data();
    void shorterArc();
    void constantHolds();
    void unitNorm_data();
    void unitNorm();
    void smoothPassesThroughKeys_data();
    void smoothPassesThroughKeys();
    void smoothIsC1_data();
    void smoothIsC1();
    void coaxialSpline_data();
    void coaxialSpline();
    void bezierIsTheSmoothSpline();
    void extrapolation_data();
    void extrapolation();
    void editing();
    void equality();
    void coincidentFrames();
};

void TestQuatChannel::staticValue()
{
    const QuatChannel identity;
    QVERIFY(!identity.isAnimated());
    COMPARE_ROTATION(identity.evaluate(4.0), Quaterniond::Identity(), 1e-15);

    QuatChannel channel(Quaterniond(0, 0, 0, 3));
    COMPARE_NEAR(channel.staticValue().norm(), 1.0, 1e-15);
    COMPARE_ROTATION(channel.evaluate(-2.0), rotZ(180), 1e-12);

    channel.setKeys({makeKey(0, rotZ(10), Interpolation::Linear)});
    QVERIFY(channel.isAnimated());
    channel.setStaticValue(Quaterniond(2, 0, 0, 0));
    QVERIFY(!channel.isAnimated());
    QCOMPARE(channel.staticValue().w(), 1.0);
}

void TestQuatChannel::normalizesKeys()
{
    const QuatChannel channel
        = makeChannel({makeKey(0, Quaterniond(2, 0, 0, 0), Interpolation::Linear),
                       makeKey(5, Quaterniond(1, 1, 1, 1), Interpolation::Linear)});
    for (const QuatChannel::Key &key : channel.keys())
        COMPARE_NEAR(key.value.norm(), 1.0, 1e-15);
    COMPARE_NEAR(channel.keys().at(1).value.x(), 0.5, 1e-15);
}

void TestQuatChannel::slerp_data()
{
    QTest::addColumn<double>("frame");
    QTest::addColumn<double>("degrees");
    // Identity at frame 0, 90 degrees about z at frame 10: constant angular speed 9 deg/frame.
    QTest::newRow("midpoint") << 5.0 << 45.0;
    QTest::newRow("quarter") << 2.5 << 22.5;
    QTest::newRow("third") << 10.0 / 3 << 30.0;
    QTest::newRow("start") << 0.0 << 0.0;
    QTest::newRow("end") << 10.0 << 90.0;
}

void TestQuatChannel::slerp()
{
    QFETCH(double, frame);
    QFETCH(double, degrees);
    const QuatChannel channel
        = makeChannel({makeKey(0, Quaterniond::Identity(), Interpolation::Linear),
                       makeKey(10, rotZ(90), Interpolation::Linear)});
    const Quaterniond q = channel.evaluate(frame);
    COMPARE_NEAR(q.norm(), 1.0, 1e-14);
    COMPARE_ROTATION(q, rotZ(degrees), 1e-12);
}

void TestQuatChannel::shorterArc_data()
{
    QTest::addColumn<Quaterniond>("from");
    QTest::addColumn<Quaterniond>("to");
    QTest::addColumn<Quaterniond>("midpoint");
    const auto negated = [](const Quaterniond &q) { return Quaterniond(-q.coeffs()); };
    QTest::newRow("negated end") << Quaterniond::Identity() << negated(rotZ(90)) << rotZ(45);
    QTest::newRow("negated start") << negated(Quaterniond::Identity()) << rotZ(90) << rotZ(45);
    // 170 and -170 degrees are 20 degrees apart through 180, not 340 through 0.
    QTest::newRow("across 180") << rotZ(170) << rotZ(-170) << rotZ(180);
    QTest::newRow("across 180 negated") << rotZ(170) << negated(rotZ(-170)) << rotZ(180);
}

void TestQuatChannel::shorterArc()
{
    QFETCH(Quaterniond, from);
    QFETCH(Quaterniond, to);
    QFETCH(Quaterniond, midpoint);
    for (const Interpolation interp : {Interpolation::Linear, Interpolation::CatmullRom}) {
        const QuatChannel channel = makeChannel({makeKey(0, from, interp), makeKey(4, to, interp)});
        COMPARE_ROTATION(channel.evaluate(2.0), midpoint, 1e-12);
    }
}

void TestQuatChannel::constantHolds()
{
    const auto c = Interpolation::Constant;
    const QuatChannel channel
        = makeChannel({makeKey(0, rotZ(10), c), makeKey(5, rotZ(50), c), makeKey(9, rotZ(-30), c)});
    COMPARE_ROTATION(channel.evaluate(-1.0), rotZ(10), 1e-12);
    COMPARE_ROTATION(channel.evaluate(4.999), rotZ(10), 1e-12);
    COMPARE_ROTATION(channel.evaluate(5.0), rotZ(50), 1e-12);
    COMPARE_ROTATION(channel.evaluate(8.0), rotZ(50), 1e-12);
    COMPARE_ROTATION(channel.evaluate(12.0), rotZ(-30), 1e-12);
}

void TestQuatChannel::unitNorm_data()
{
    QTest::addColumn<Interpolation>("interp");
    QTest::newRow("constant") << Interpolation::Constant;
    QTest::newRow("linear") << Interpolation::Linear;
    QTest::newRow("catmull-rom") << Interpolation::CatmullRom;
    QTest::newRow("bezier") << Interpolation::Bezier;
}

void TestQuatChannel::unitNorm()
{
    QFETCH(Interpolation, interp);
    std::mt19937 rng(3);
    for (int set = 0; set < 20; ++set) {
        const QuatChannel channel
            = makeChannel(randomKeys(rng, interp, 2 + set % 5),
                          set % 2 ? Extrapolation::Cycle : Extrapolation::Constant);
        const double first = channel.keys().front().frame;
        const double last = channel.keys().back().frame;
        for (int s = -50; s <= 250; ++s) {
            const double frame = first + (last - first) * s / 200.0;
            COMPARE_NEAR(channel.evaluate(frame).norm(), 1.0, 1e-12);
        }
    }
}

void TestQuatChannel::smoothPassesThroughKeys_data()
{
    QTest::addColumn<Interpolation>("interp");
    QTest::newRow("linear") << Interpolation::Linear;
    QTest::newRow("catmull-rom") << Interpolation::CatmullRom;
    QTest::newRow("bezier") << Interpolation::Bezier;
}

void TestQuatChannel::smoothPassesThroughKeys()
{
    QFETCH(Interpolation, interp);
    std::mt19937 rng(17);
    for (int set = 0; set < 20; ++set) {
        const QuatChannel channel = makeChannel(randomKeys(rng, interp, 2 + set % 6));
        for (const QuatChannel::Key &key : channel.keys()) {
            COMPARE_ROTATION(channel.evaluate(key.frame), key.value, 1e-9);
            // Continuous into the key from the left.
            COMPARE_ROTATION(channel.evaluate(key.frame - 1e-9), channel.evaluate(key.frame), 1e-6);
        }
    }
}

void TestQuatChannel::smoothIsC1_data()
{
    QTest::addColumn<Interpolation>("interp");
    QTest::addColumn<bool>("smooth");
    QTest::newRow("catmull-rom") << Interpolation::CatmullRom << true;
    QTest::newRow("bezier") << Interpolation::Bezier << true;
    // The check must be able to fail: slerp has a velocity jump at (almost) every key.
    QTest::newRow("linear (kinks)") << Interpolation::Linear << false;
}

void TestQuatChannel::smoothIsC1()
{
    QFETCH(Interpolation, interp);
    QFETCH(bool, smooth);
    std::mt19937 rng(23);
    int kinks = 0;
    int interiorKeys = 0;
    for (int set = 0; set < 20; ++set) {
        const QuatChannel channel = makeChannel(randomKeys(rng, interp, 3 + set % 4));
        const auto &keys = channel.keys();
        for (std::size_t k = 1; k + 1 < keys.size(); ++k) {
            ++interiorKeys;
            const Vector3d before = angularVelocity(channel, keys[k].frame, -1);
            const Vector3d after = angularVelocity(channel, keys[k].frame, +1);
            const double jump = (before - after).norm();
            if (smooth)
                COMPARE_NEAR(jump, 0.0, 1e-5 * (1 + after.norm()));
            else if (jump > 1e-2)
                ++kinks;
        }
    }
    if (!smooth)
        QCOMPARE(kinks, interiorKeys);
}

void TestQuatChannel::coaxialSpline_data()
{
    QTest::addColumn<double>("frame");
    QTest::addColumn<double>("degrees");
    QTest::addColumn<double>("degreesPerFrame");
    // Keys 0 deg @0, 30 deg @1, 90 deg @4, all about z: the spline reduces to the scalar
    // Catmull-Rom of the angle. Tangents: m0 = 30 (one-sided), m1 = 90/4 = 22.5,
    // m2 = 60/3 = 20 (one-sided).
    // [1,4] at t = .5: .5*30 + .125*3*22.5 + .5*90 - .125*3*20 = 60.9375;
    // slope (h10' gap m1 + h01' * 60 + h11' gap m2) / gap with h10' = -.25, h01' = 1.5,
    // h11' = -.25: (-.25*67.5 + 90 - .25*60) / 3 = 19.375.
    QTest::newRow("middle of long gap") << 2.5 << 60.9375 << 19.375;
    // [0,1] at t = .5: .125*30 + .5*30 - .125*22.5 = 15.9375; slope
    // -.25*30 + 1.5*30 - .25*22.5 = 31.875.
    QTest::newRow("middle of short gap") << 0.5 << 15.9375 << 31.875;
    QTest::newRow("interior key") << 1.0 << 30.0 << 22.5;
    QTest::newRow("first key") << 0.0 << 0.0 << 30.0;
}

void TestQuatChannel::coaxialSpline()
{
    QFETCH(double, frame);
    QFETCH(double, degrees);
    QFETCH(double, degreesPerFrame);
    const auto c = Interpolation::CatmullRom;
    const QuatChannel channel
        = makeChannel({makeKey(0, rotZ(0), c), makeKey(1, rotZ(30), c), makeKey(4, rotZ(90), c)});
    COMPARE_ROTATION(channel.evaluate(frame), rotZ(degrees), 1e-9);
    const Vector3d omega = angularVelocity(channel, frame, +1);
    COMPARE_NEAR(omega.z() / degree, degreesPerFrame, 1e-5);
    COMPARE_NEAR(omega.head<2>().norm(), 0.0, 1e-9);
    if (frame > 0) {
        const Vector3d before = angularVelocity(channel, frame, -1);
        COMPARE_NEAR(before.z() / degree, degreesPerFrame, 1e-5);
    }
}

void TestQuatChannel::bezierIsTheSmoothSpline()
{
    std::mt19937 rng(29);
    for (int set = 0; set < 10; ++set) {
        std::vector<QuatChannel::Key> keys = randomKeys(rng, Interpolation::CatmullRom, 5);
        const QuatChannel catmull = makeChannel(keys);
        for (auto &key : keys)
            key.interp = Interpolation::Bezier;
        const QuatChannel bezier = makeChannel(keys);
        for (double f = keys.front().frame; f < keys.back().frame; f += 0.37)
            COMPARE_ROTATION(bezier.evaluate(f), catmull.evaluate(f), 1e-12);
    }
}

void TestQuatChannel::extrapolation_data()
{
    unitNorm_data();
}

void TestQuatChannel::extrapolation()
{
    QFETCH(Interpolation, interp);
    std::mt19937 rng(31);
    for (int set = 0; set < 10; ++set) {
        const std::vector<QuatChannel::Key> keys = randomKeys(rng, interp, 2 + set % 4);
        const double first = keys.front().frame;
        const double last = keys.back().frame;
        const double period = last - first;

        const QuatChannel held = makeChannel(keys, Extrapolation::Constant);
        COMPARE_ROTATION(held.evaluate(first - 7.5), keys.front().value, 1e-12);
        COMPARE_ROTATION(held.evaluate(last + 0.25), keys.back().value, 1e-12);

        const QuatChannel cycle = makeChannel(keys, Extrapolation::Cycle);
        COMPARE_ROTATION(cycle.evaluate(last), keys.front().value, 1e-9);
        std::uniform_real_distribution<double> frames(first - 2 * period, last + 2 * period);
        for (int s = 0; s < 40; ++s) {
            const double f = frames(rng);
            COMPARE_ROTATION(cycle.evaluate(f + period), cycle.evaluate(f), 1e-7);
            COMPARE_ROTATION(cycle.evaluate(f - 3 * period), cycle.evaluate(f), 1e-7);
        }
    }
    const QuatChannel single = makeChannel({makeKey(2, rotZ(40), interp)}, Extrapolation::Cycle);
    COMPARE_ROTATION(single.evaluate(-5.0), rotZ(40), 1e-12);
    COMPARE_ROTATION(single.evaluate(50.0), rotZ(40), 1e-12);
}

void TestQuatChannel::editing()
{
    QuatChannel channel(rotZ(5));
    QCOMPARE(channel.setKey(10, rotZ(90)), 0);
    QVERIFY(channel.isAnimated());
    QCOMPARE(channel.keys().front().interp, Interpolation::Linear);
    QCOMPARE(channel.setKey(0, Quaterniond(2, 0, 0, 0), Interpolation::Constant), 0);
    COMPARE_NEAR(channel.keys().front().value.norm(), 1.0, 1e-15);
    COMPARE_ROTATION(channel.evaluate(5.0), Quaterniond::Identity(), 1e-12);

    // Replacing the value at an existing frame keeps the key's interpolation.
    QCOMPARE(channel.setKey(0, rotZ(0), Interpolation::Linear), 0);
    QCOMPARE(channel.keys().size(), std::size_t(2));
    QCOMPARE(channel.keys().front().interp, Interpolation::Constant);
    channel.replaceKey(0, makeKey(0, rotZ(0), Interpolation::Linear));
    COMPARE_ROTATION(channel.evaluate(5.0), rotZ(45), 1e-12);

    QCOMPARE(channel.setKey(20, rotZ(0)), 2);
    QCOMPARE(channel.keyIndexAt(20.0), 2);
    // Move the first key past the others.
    channel.replaceKey(0, makeKey(30, rotZ(-90), Interpolation::Linear));
    QCOMPARE(channel.keys().front().frame, 10.0);
    QCOMPARE(channel.keys().back().frame, 30.0);
    COMPARE_ROTATION(channel.evaluate(25.0), rotZ(-45), 1e-12);

    channel.removeKey(0);
    channel.removeKey(0);
    QVERIFY(channel.isAnimated());
    channel.removeKey(0);
    QVERIFY(!channel.isAnimated());
    COMPARE_ROTATION(channel.staticValue(), rotZ(-90), 1e-12);
}

void TestQuatChannel::equality()
{
    const auto l = Interpolation::Linear;
    const QuatChannel a = makeChannel({makeKey(0, rotZ(0), l), makeKey(3, rotZ(20), l)});
    QuatChannel b = makeChannel({makeKey(0, rotZ(0), l), makeKey(3, rotZ(20), l)});
    QVERIFY(a == b);
    b.setExtrapolation(Extrapolation::Cycle);
    QVERIFY(!(a == b));
    b.setExtrapolation(Extrapolation::Constant);
    b.setKey(3, rotZ(21));
    QVERIFY(!(a == b));
    QVERIFY(QuatChannel() == QuatChannel(Quaterniond::Identity()));
    QVERIFY(!(QuatChannel() == QuatChannel(rotZ(1))));
}

void TestQuatChannel::coincidentFrames()
{
    for (const Interpolation interp : {Interpolation::Linear, Interpolation::CatmullRom}) {
        const QuatChannel channel = makeChannel({makeKey(0, rotZ(0), interp),
                                                 makeKey(0, rotZ(50), interp),
                                                 makeKey(2, rotZ(90), interp)});
        for (const double f : {-1.0, 0.0, 1.0, 2.0, 3.0})
            COMPARE_NEAR(channel.evaluate(f).norm(), 1.0, 1e-12);
    }
}

QTEST_APPLESS_MAIN(TestQuatChannel)
#include "tst_quatchannel.moc"
