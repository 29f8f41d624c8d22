// Tests of the scalar keyframe channel: names, interpolation modes, handle types,
// extrapolation and the editing helpers. Expected values are worked out by hand in comments.
#include "animation/channel.h"

#include <QPointF>
#include <QTest>

#include <cmath>
#include <random>

using namespace nereid;

Q_DECLARE_METATYPE(nereid::Interpolation)
Q_DECLARE_METATYPE(nereid::HandleType)
Q_DECLARE_METATYPE(nereid::Extrapolation)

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

namespace {

Key makeKey(double frame,
            double value,
            Interpolation interp = Interpolation::Linear,
            HandleType handles = HandleType::AutoClamped,
            Eigen::Vector2d left = {0, 0},
            Eigen::Vector2d right = {0, 0})
{
    Key key;
    key.frame = frame;
    key.value = value;
    key.interp = interp;
    key.handles = handles;
    key.left = left;
    key.right = right;
    return key;
}

Channel makeChannel(std::vector<Key> keys, Extrapolation e = Extrapolation::Constant)
{
    Channel channel;
    channel.setKeys(std::move(keys));
    channel.setExtrapolation(e);
    return channel;
}

// Keys (0,0) (2,4) (6,2) (10,10), all with one interpolation mode.
Channel fourKeys(Interpolation interp, HandleType handles = HandleType::AutoClamped)
{
    return makeChannel({makeKey(0, 0, interp, handles),
                        makeKey(2, 4, interp, handles),
                        makeKey(6, 2, interp, handles),
                        makeKey(10, 10, interp, handles)});
}

// A random key set with increasing, unevenly spaced frames.
std::vector<Key> randomKeys(std::mt19937 &rng, Interpolation interp, HandleType handles)
{
    std::uniform_int_distribution<int> count(2, 8);
    std::uniform_real_distribution<double> gap(0.1, 10.0);
    std::uniform_real_distribution<double> value(-10.0, 10.0);
    std::vector<Key> keys;
    double frame = value(rng);
    for (int i = count(rng); i > 0; --i) {
        keys.push_back(makeKey(frame, value(rng), interp, handles));
        frame += gap(rng);
    }
    return keys;
}

} // namespace

// Channel unit tests.
class TestChannel : public QObject
{
    Q_OBJECT

private slots:
    void names_data();
    void names();
    void unknownNames();

    void staticChannel();

    void evaluate_data();
    void evaluate();
    void singleKey();

    void computedHandles_data();
    void computedHandles();
    void alignedHandles_data();
    void alignedHandles();
    void freeHandlesKept();

    void autoBezierEqualsCatmullRom();
    void autoClampedNeverOvershoots_data();
    void autoClampedNeverOvershoots();

    void extrapolation_data();
    void extrapolation();
    void cycleIsPeriodic_data();
    void cycleIsPeriodic();

    void slopeAtKnownPoints_data();
    void slopeAtKnownPoints();
    void slopeMatchesDifference_data();
    void slopeMatchesDifference();

    void setKey();
    void removeKey();
    void replaceKey();
    void scaleAndOffset();
    void equality();
    void coincidentFramesDoNotDivideByZero();
};

void TestChannel::names_data()
{
    QTest::addColumn<QString>("kind");
    QTest::addColumn<int>("value");
    QTest::addColumn<QString>("name");

    const auto i = [](Interpolation v) { return int(v); };
    const auto h = [](HandleType v) { return int(v); };
    const auto e = [](Extrapolation v) { return int(v); };
    const QString interp = QStringLiteral("interp");
    const QString handles = QStringLiteral("handles");
    const QString extrap = QStringLiteral("extrapolation");
    QTest::newRow("constant") << interp << i(Interpolation::Constant) << QStringLiteral("constant");
    QTest::newRow("linear") << interp << i(Interpolation::Linear) << QStringLiteral("linear");
    QTest::newRow("catmull-rom") << interp << i(Interpolation::CatmullRom)
                                 << QStringLiteral("catmull-rom");
    QTest::newRow("bezier") << interp << i(Interpolation::Bezier) << QStringLiteral("bezier");
    QTest::newRow("auto-clamped") << handles << h(HandleType::AutoClamped)
                                  << QStringLiteral("auto-clamped");
    QTest::newRow("auto") << handles << h(HandleType::Auto) << QStringLiteral("auto");
    QTest::newRow("vector") << handles << h(HandleType::Vector) << QStringLiteral("vector");
    QTest::newRow("aligned") << handles << h(HandleType::Aligned) << QStringLiteral("aligned");
    QTest::newRow("free") << handles << h(HandleType::Free) << QStringLiteral("free");
    QTest::newRow("extrap constant")
        << extrap << e(Extrapolation::Constant) << QStringLiteral("constant");
    QTest::newRow("extrap cycle") << extrap << e(Extrapolation::Cycle) << QStringLiteral("cycle");
}

void TestChannel::names()
{
    QFETCH(QString, kind);
    QFETCH(int, value);
    QFETCH(QString, name);
    const std::string utf8 = name.toStdString();
    if (kind == QLatin1String("interp")) {
        QCOMPARE(QString::fromLatin1(interpolationName(Interpolation(value))), name);
        QVERIFY(interpolationFromName(utf8) == std::optional(Interpolation(value)));
    } else if (kind == QLatin1String("handles")) {
        QCOMPARE(QString::fromLatin1(handleTypeName(HandleType(value))), name);
        QVERIFY(handleTypeFromName(utf8) == std::optional(HandleType(value)));
    } else {
        QCOMPARE(QString::fromLatin1(extrapolationName(Extrapolation(value))), name);
        QVERIFY(extrapolationFromName(utf8) == std::optional(Extrapolation(value)));
    }
}

void TestChannel::unknownNames()
{
    QVERIFY(!interpolationFromName("Linear"));
    QVERIFY(!interpolationFromName("catmullrom"));
    QVERIFY(!interpolationFromName(""));
    QVERIFY(!handleTypeFromName("autoclamped"));
    QVERIFY(!handleTypeFromName("cycle"));
    QVERIFY(!extrapolationFromName("linear"));
    QVERIFY(!extrapolationFromName("repeat"));
}

void TestChannel::staticChannel()
{
    const Channel zero;
    QVERIFY(!zero.isAnimated());
    QCOMPARE(zero.evaluate(-3.0), 0.0);
    QCOMPARE(zero.slope(1.0), 0.0);

    Channel channel(2.5);
    QVERIFY(!channel.isAnimated());
    QCOMPARE(channel.staticValue(), 2.5);
    QCOMPARE(channel.evaluate(-100.0), 2.5);
    QCOMPARE(channel.evaluate(7.25), 2.5);

    channel.setKeys({makeKey(0, 1), makeKey(10, 3)});
    QVERIFY(channel.isAnimated());
    QCOMPARE(channel.evaluate(5.0), 2.0);

    channel.setStaticValue(-4);
    QVERIFY(!channel.isAnimated());
    QVERIFY(channel.keys().empty());
    QCOMPARE(channel.evaluate(5.0), -4.0);
}

void TestChannel::evaluate_data()
{
    QTest::addColumn<QString>("curve");
    QTest::addColumn<double>("frame");
    QTest::addColumn<double>("expected");

    // Linear through (0,0) (10,10) (20,0): v = (v_i (f_i+1 - f) + v_i+1 (f - f_i)) / gap.
    const QString linear = QStringLiteral("linear");
    QTest::newRow("linear start") << linear << 0.0 << 0.0;
    QTest::newRow("linear quarter") << linear << 2.5 << 2.5;
    QTest::newRow("linear midpoint") << linear << 5.0 << 5.0;
    QTest::newRow("linear at key") << linear << 10.0 << 10.0;
    QTest::newRow("linear falling") << linear << 12.0 << 8.0;
    QTest::newRow("linear end") << linear << 20.0 << 0.0;

    // Constant steps (0,1) (10,3) (20,7).
    const QString constant = QStringLiteral("constant");
    QTest::newRow("constant start") << constant << 0.0 << 1.0;
    QTest::newRow("constant before step") << constant << 9.999 << 1.0;
    QTest::newRow("constant at step") << constant << 10.0 << 3.0;
    QTest::newRow("constant middle") << constant << 15.0 << 3.0;
    QTest::newRow("constant last") << constant << 20.0 << 7.0;

    // Catmull-Rom through (0,0) (2,4) (6,2) (10,10): tangents m0 = 4/2 = 2 (one-sided),
    // m1 = (2-0)/6 = 1/3, m2 = (10-4)/8 = 3/4, m3 = (10-2)/4 = 2 (one-sided).
    // Hermite: h00 p0 + h10 gap m0 + h01 p1 + h11 gap m1.
    const QString catmull = QStringLiteral("catmull-rom");
    // t = 0.5 on [0,2]: .5*0 + .125*2*2 + .5*4 - .125*2/3 = 29/12.
    QTest::newRow("catmull first segment") << catmull << 1.0 << 29.0 / 12.0;
    // t = 0.5 on [2,6]: .5*4 + .125*4/3 + .5*2 - .125*4*.75 = 67/24.
    QTest::newRow("catmull middle t=.5") << catmull << 4.0 << 67.0 / 24.0;
    // t = .25: h00 = .84375, h10 = .140625, h01 = .15625, h11 = -.046875
    // -> 3.375 + .1875 + .3125 - .140625.
    QTest::newRow("catmull middle t=.25") << catmull << 3.0 << 3.734375;
    // t = 0.5 on [6,10]: .5*2 + .125*4*.75 + .5*10 - .125*4*2 = 5.375.
    QTest::newRow("catmull last segment") << catmull << 8.0 << 5.375;
    QTest::newRow("catmull at key") << catmull << 6.0 << 2.0;

    // Bezier with free handles (0,0)+(2,3) and (6,0)+(-2,3): frame controls 0,2,4,6 make
    // x(t) = 6t; values 0,3,3,0. t = .5: .375*3 + .375*3 = 2.25.
    const QString symmetric = QStringLiteral("bezier symmetric");
    QTest::newRow("bezier symmetric t=.5") << symmetric << 3.0 << 2.25;
    // t = .25: 3*.5625*.25*3 + 3*.75*.0625*3 = 1.265625 + .421875.
    QTest::newRow("bezier symmetric t=.25") << symmetric << 1.5 << 1.6875;
    QTest::newRow("bezier symmetric start") << symmetric << 0.0 << 0.0;

    // Bezier (0,0)+(3,2) and (4,1)+(-1,0): frame controls 0,3,3,4, values 0,2,1,1.
    // t = .5: x = .375*3 + .375*3 + .125*4 = 2.75, y = .375*2 + .375*1 + .125*1 = 1.25.
    QTest::newRow("bezier skewed") << QStringLiteral("bezier skewed") << 2.75 << 1.25;
    // Handles (6,6) and (-2,0) on a gap of 4 extend 8 frames: both scaled by 1/2 to (3,3) and
    // (-1,0): frame controls 0,3,3,4, values 0,3,0,0; t = .5: x = 2.75, y = .375*3.
    QTest::newRow("bezier scaled handles") << QStringLiteral("bezier long") << 2.75 << 1.125;
    // A right handle pointing backwards is clamped to frame 0: (-2,3) -> (0,3), left (-2,3) on
    // gap 6: frame controls 0,0,4,6 (t=.5: x = .375*4 + .125*6 = 2.25), values 0,3,3,0 -> 2.25.
    QTest::newRow("bezier clamped handle") << QStringLiteral("bezier backwards") << 2.25 << 2.25;
}

void TestChannel::evaluate()
{
    QFETCH(QString, curve);
    QFETCH(double, frame);
    QFETCH(double, expected);

    Channel channel;
    if (curve == QLatin1String("linear")) {
        channel.setKeys({makeKey(0, 0), makeKey(10, 10), makeKey(20, 0)});
    } else if (curve == QLatin1String("constant")) {
        const auto c = Interpolation::Constant;
        channel.setKeys({makeKey(0, 1, c), makeKey(10, 3, c), makeKey(20, 7, c)});
    } else if (curve == QLatin1String("catmull-rom")) {
        channel = fourKeys(Interpolation::CatmullRom);
    } else {
        const auto b = Interpolation::Bezier;
        const auto f = HandleType::Free;
        if (curve == QLatin1String("bezier symmetric"))
            channel.setKeys({makeKey(0, 0, b, f, {-1, 0}, {2, 3}), makeKey(6, 0, b, f, {-2, 3})});
        else if (curve == QLatin1String("bezier skewed"))
            channel.setKeys({makeKey(0, 0, b, f, {-1, 0}, {3, 2}), makeKey(4, 1, b, f, {-1, 0})});
        else if (curve == QLatin1String("bezier long"))
            channel.setKeys({makeKey(0, 0, b, f, {-1, 0}, {6, 6}), makeKey(4, 0, b, f, {-2, 0})});
        else
            channel.setKeys({makeKey(0, 0, b, f, {0, 0}, {-2, 3}), makeKey(6, 0, b, f, {-2, 3})});
    }
    COMPARE_NEAR(channel.evaluate(frame), expected, 1e-9);
}

void TestChannel::singleKey()
{
    for (const Extrapolation e : {Extrapolation::Constant, Extrapolation::Cycle}) {
        const Channel channel = makeChannel({makeKey(3, 1.5, Interpolation::Bezier)}, e);
        QCOMPARE(channel.evaluate(-10.0), 1.5);
        QCOMPARE(channel.evaluate(3.0), 1.5);
        QCOMPARE(channel.evaluate(30.0), 1.5);
        QCOMPARE(channel.slope(3.0), 0.0);
        const Key &key = channel.keys().front();
        QVERIFY(key.left.x() < 0);
        QVERIFY(key.right.x() > 0);
    }
}

void TestChannel::computedHandles_data()
{
    QTest::addColumn<HandleType>("type");
    QTest::addColumn<double>("value1");
    QTest::addColumn<double>("value2");
    QTest::addColumn<int>("index");
    QTest::addColumn<QPointF>("left");
    QTest::addColumn<QPointF>("right");

    // Keys (0,0) (3,value1) (9,value2): gaps 3 and 6, handle frame lengths 1 and 2.
    const auto v = [](double x, double y) { return QPointF(x, y); };
    // Vector: a third of the way to each neighbour; the missing side mirrors the other one.
    QTest::newRow("vector interior")
        << HandleType::Vector << 6.0 << 0.0 << 1 << v(-1, -2) << v(2, -2);
    QTest::newRow("vector first") << HandleType::Vector << 6.0 << 0.0 << 0 << v(-1, -2) << v(1, 2);
    QTest::newRow("vector last") << HandleType::Vector << 6.0 << 0.0 << 2 << v(-2, 2) << v(2, -2);
    // Auto: Catmull-Rom slope (3 - 0) / 9 = 1/3 at key 1.
    QTest::newRow("auto interior")
        << HandleType::Auto << 6.0 << 3.0 << 1 << v(-1, -1.0 / 3) << v(2, 2.0 / 3);
    // Auto at the ends: one-sided slopes 6/3 = 2 and (3-6)/6 = -1/2.
    QTest::newRow("auto first") << HandleType::Auto << 6.0 << 3.0 << 0 << v(-1, -2) << v(1, 2);
    QTest::newRow("auto last") << HandleType::Auto << 6.0 << 3.0 << 2 << v(-2, 1) << v(2, -1);
    // Auto at a maximum keeps the Catmull-Rom slope (0 - 0) / 9 = 0 here anyway; use a
    // non-symmetric one: slope (2 - 0) / 9.
    QTest::newRow("auto at maximum")
        << HandleType::Auto << 6.0 << 2.0 << 1 << v(-1, -2.0 / 9) << v(2, 4.0 / 9);
    // Auto-clamped: flat at the maximum where auto is not.
    QTest::newRow("clamped at maximum")
        << HandleType::AutoClamped << 6.0 << 2.0 << 1 << v(-1, 0) << v(2, 0);
    QTest::newRow("clamped at minimum")
        << HandleType::AutoClamped << -6.0 << 2.0 << 1 << v(-1, 0) << v(2, 0);
    // Monotone and gentle: the same as auto, slope (12 - 0) / 9 = 4/3 (limits 3*6/3, 3*6/6).
    QTest::newRow("clamped monotone")
        << HandleType::AutoClamped << 6.0 << 12.0 << 1 << v(-1, -4.0 / 3) << v(2, 8.0 / 3);
    // Monotone but nearly flat after key 1: Catmull-Rom slope 6.6/9 would lift the right handle
    // to 6 + 2*.7333 > 6.6; the slope is limited to 3 * .6 / 6 = .3 so it ends exactly at 6.6.
    QTest::newRow("clamped limited")
        << HandleType::AutoClamped << 6.0 << 6.6 << 1 << v(-1, -0.3) << v(2, 0.6);
    // End keys count as extrema: flat.
    QTest::newRow("clamped first")
        << HandleType::AutoClamped << 6.0 << 12.0 << 0 << v(-1, 0) << v(1, 0);
    QTest::newRow("clamped last") << HandleType::AutoClamped << 6.0 << 12.0 << 2 << v(-2, 0)
                                  << v(2, 0);
}

void TestChannel::computedHandles()
{
    QFETCH(HandleType, type);
    QFETCH(double, value1);
    QFETCH(double, value2);
    QFETCH(int, index);
    QFETCH(QPointF, left);
    QFETCH(QPointF, right);

    const auto b = Interpolation::Bezier;
    // Stored handles are overwritten for computed types.
    const Eigen::Vector2d junk(5, 5);
    const Channel channel = makeChannel({makeKey(0, 0, b, type, junk, junk),
                                         makeKey(3, value1, b, type, junk, junk),
                                         makeKey(9, value2, b, type, junk, junk)});
    const Key &key = channel.keys().at(std::size_t(index));
    COMPARE_NEAR(key.left.x(), left.x(), 1e-12);
    COMPARE_NEAR(key.left.y(), left.y(), 1e-12);
    COMPARE_NEAR(key.right.x(), right.x(), 1e-12);
    COMPARE_NEAR(key.right.y(), right.y(), 1e-12);
}

void TestChannel::alignedHandles_data()
{
    QTest::addColumn<QPointF>("leftHandle");
    QTest::addColumn<QPointF>("rightHandle");
    QTest::addColumn<bool>("viaReplace");

    QTest::newRow("bent") << QPointF(-1, 5) << QPointF(2, 2) << false;
    QTest::newRow("same side") << QPointF(2, 1) << QPointF(3, 0) << false;
    QTest::newRow("bent via replaceKey") << QPointF(-3, -4) << QPointF(1, -1) << true;
    QTest::newRow("already aligned") << QPointF(-2, -1) << QPointF(4, 2) << false;
}

void TestChannel::alignedHandles()
{
    QFETCH(QPointF, leftHandle);
    QFETCH(QPointF, rightHandle);
    QFETCH(bool, viaReplace);
    const Eigen::Vector2d left(leftHandle.x(), leftHandle.y());
    const Eigen::Vector2d right(rightHandle.x(), rightHandle.y());

    const auto b = Interpolation::Bezier;
    const Key aligned = makeKey(4, 1, b, HandleType::Aligned, left, right);
    Channel channel;
    if (viaReplace) {
        channel.setKeys({makeKey(0, 0, b), makeKey(2, 1, b), makeKey(10, 0, b)});
        channel.replaceKey(1, aligned);
    } else {
        channel.setKeys({makeKey(0, 0, b), aligned, makeKey(10, 0, b)});
    }
    const Key &key = channel.keys().at(1);
    QCOMPARE(key.frame, 4.0);
    // The right handle is kept; the left one keeps its length and turns opposite to it.
    QCOMPARE(key.right, right);
    COMPARE_NEAR(key.left.norm(), left.norm(), 1e-12);
    const double cross = key.left.x() * key.right.y() - key.left.y() * key.right.x();
    COMPARE_NEAR(cross, 0.0, 1e-12);
    QVERIFY(key.left.dot(key.right) < 0);
    COMPARE_NEAR((key.left / key.left.norm() + key.right / key.right.norm()).norm(), 0.0, 1e-12);
}

void TestChannel::freeHandlesKept()
{
    const auto b = Interpolation::Bezier;
    const Eigen::Vector2d left(-1, 5);
    const Eigen::Vector2d right(2, 2);
    const Channel channel = makeChannel(
        {makeKey(0, 0, b), makeKey(4, 1, b, HandleType::Free, left, right), makeKey(10, 0, b)});
    QCOMPARE(channel.keys().at(1).left, left);
    QCOMPARE(channel.keys().at(1).right, right);
}

void TestChannel::autoBezierEqualsCatmullRom()
{
    // Auto handles have the Catmull-Rom tangent and a third of the gap in frames, so the Bézier
    // frame coordinate is linear in t and the curve is exactly the Catmull-Rom Hermite.
    std::mt19937 rng(7);
    for (int set = 0; set < 50; ++set) {
        std::vector<Key> keys = randomKeys(rng, Interpolation::Bezier, HandleType::Auto);
        const Channel bezier = makeChannel(keys);
        for (Key &key : keys)
            key.interp = Interpolation::CatmullRom;
        const Channel catmull = makeChannel(keys);
        const double first = keys.front().frame;
        const double last = keys.back().frame;
        for (int s = 0; s <= 200; ++s) {
            const double frame = first + (last - first) * s / 200.0;
            COMPARE_NEAR(bezier.evaluate(frame), catmull.evaluate(frame), 1e-9);
        }
    }
}

void TestChannel::autoClampedNeverOvershoots_data()
{
    QTest::addColumn<unsigned>("seed");
    for (unsigned seed = 1; seed <= 10; ++seed)
        QTest::addRow("seed %u", seed) << seed;
}

void TestChannel::autoClampedNeverOvershoots()
{
    QFETCH(unsigned, seed);
    std::mt19937 rng(seed);
    for (int set = 0; set < 40; ++set) {
        const Channel channel
            = makeChannel(randomKeys(rng, Interpolation::Bezier, HandleType::AutoClamped));
        const std::vector<Key> &keys = channel.keys();
        for (std::size_t i = 0; i + 1 < keys.size(); ++i) {
            const double low = std::min(keys[i].value, keys[i + 1].value);
            const double high = std::max(keys[i].value, keys[i + 1].value);
            COMPARE_NEAR(channel.evaluate(keys[i].frame), keys[i].value, 1e-12);
            for (int s = 0; s <= 400; ++s) {
                const double frame
                    = keys[i].frame + (keys[i + 1].frame - keys[i].frame) * s / 400.0;
                const double v = channel.evaluate(frame);
                if (!(v >= low - 1e-9 && v <= high + 1e-9))
                    QFAIL(qPrintable(QStringLiteral("set %1 segment %2: %3 at frame %4 outside "
                                                    "[%5, %6]")
                                         .arg(set)
                                         .arg(i)
                                         .arg(v)
                                         .arg(frame)
                                         .arg(low)
                                         .arg(high)));
            }
        }
    }
}

void TestChannel::extrapolation_data()
{
    QTest::addColumn<Extrapolation>("mode");
    QTest::addColumn<double>("frame");
    QTest::addColumn<double>("expected");

    // Linear (2,0) (12,10) (22,0); period 20.
    const auto c = Extrapolation::Constant;
    QTest::newRow("constant before") << c << -50.0 << 0.0;
    QTest::newRow("constant after") << c << 100.0 << 0.0;
    QTest::newRow("constant inside") << c << 7.0 << 5.0;
    const auto y = Extrapolation::Cycle;
    QTest::newRow("cycle inside") << y << 7.0 << 5.0;
    QTest::newRow("cycle one period on") << y << 27.0 << 5.0;  // 27 - 20 = 7
    QTest::newRow("cycle at end") << y << 22.0 << 0.0;         // wraps to frame 2
    QTest::newRow("cycle two periods on") << y << 55.0 << 7.0; // 55 - 40 = 15
    QTest::newRow("cycle before") << y << -1.0 << 3.0;         // -1 + 20 = 19
    QTest::newRow("cycle far before") << y << -96.0 << 2.0;    // -96 + 100 = 4
}

void TestChannel::extrapolation()
{
    QFETCH(Extrapolation, mode);
    QFETCH(double, frame);
    QFETCH(double, expected);
    const Channel channel = makeChannel({makeKey(2, 0), makeKey(12, 10), makeKey(22, 0)}, mode);
    COMPARE_NEAR(channel.evaluate(frame), expected, 1e-9);
}

void TestChannel::cycleIsPeriodic_data()
{
    QTest::addColumn<Interpolation>("interp");
    QTest::newRow("linear") << Interpolation::Linear;
    QTest::newRow("catmull-rom") << Interpolation::CatmullRom;
    QTest::newRow("bezier") << Interpolation::Bezier;
    QTest::newRow("constant") << Interpolation::Constant;
}

void TestChannel::cycleIsPeriodic()
{
    QFETCH(Interpolation, interp);
    std::mt19937 rng(11);
    for (int set = 0; set < 20; ++set) {
        const Channel channel
            = makeChannel(randomKeys(rng, interp, HandleType::AutoClamped), Extrapolation::Cycle);
        const double first = channel.keys().front().frame;
        const double period = channel.keys().back().frame - first;
        std::uniform_real_distribution<double> frames(first - 3 * period, first + 3 * period);
        for (int s = 0; s < 50; ++s) {
            const double f = frames(rng);
            const double v = channel.evaluate(f);
            COMPARE_NEAR(channel.evaluate(f + period), v, 1e-7);
            COMPARE_NEAR(channel.evaluate(f - 2 * period), v, 1e-7);
        }
    }
}

void TestChannel::slopeAtKnownPoints_data()
{
    QTest::addColumn<Interpolation>("interp");
    QTest::addColumn<double>("frame");
    QTest::addColumn<double>("expected");

    // On fourKeys(): (0,0) (2,4) (6,2) (10,10).
    QTest::newRow("linear first") << Interpolation::Linear << 1.0 << 2.0;
    QTest::newRow("linear at key (right side)") << Interpolation::Linear << 2.0 << -0.5;
    QTest::newRow("constant") << Interpolation::Constant << 3.0 << 0.0;
    QTest::newRow("catmull key 1") << Interpolation::CatmullRom << 2.0 << 1.0 / 3;
    QTest::newRow("catmull key 2") << Interpolation::CatmullRom << 6.0 << 0.75;
    QTest::newRow("catmull first key") << Interpolation::CatmullRom << 0.0 << 2.0;
    QTest::newRow("after end") << Interpolation::CatmullRom << 11.0 << 0.0;
    QTest::newRow("before start") << Interpolation::Linear << -1.0 << 0.0;
}

void TestChannel::slopeAtKnownPoints()
{
    QFETCH(Interpolation, interp);
    QFETCH(double, frame);
    QFETCH(double, expected);
    COMPARE_NEAR(fourKeys(interp).slope(frame), expected, 1e-9);
}

void TestChannel::slopeMatchesDifference_data()
{
    QTest::addColumn<Interpolation>("interp");
    QTest::addColumn<HandleType>("handles");
    QTest::newRow("linear") << Interpolation::Linear << HandleType::AutoClamped;
    QTest::newRow("catmull-rom") << Interpolation::CatmullRom << HandleType::AutoClamped;
    QTest::newRow("bezier auto-clamped") << Interpolation::Bezier << HandleType::AutoClamped;
    QTest::newRow("bezier vector") << Interpolation::Bezier << HandleType::Vector;
}

void TestChannel::slopeMatchesDifference()
{
    QFETCH(Interpolation, interp);
    QFETCH(HandleType, handles);
    std::mt19937 rng(5);
    for (int set = 0; set < 20; ++set) {
        const Channel channel = makeChannel(randomKeys(rng, interp, handles));
        const std::vector<Key> &keys = channel.keys();
        for (std::size_t i = 0; i + 1 < keys.size(); ++i) {
            for (const double t : {0.2, 0.5, 0.8}) {
                const double f = keys[i].frame + t * (keys[i + 1].frame - keys[i].frame);
                const double h = 1e-5;
                const double difference
                    = (channel.evaluate(f + h) - channel.evaluate(f - h)) / (2 * h);
                COMPARE_NEAR(channel.slope(f), difference, 1e-4 * (1 + std::abs(difference)));
            }
        }
    }
}

void TestChannel::setKey()
{
    Channel channel(5);
    QCOMPARE(channel.setKey(10, 1), 0);
    QVERIFY(channel.isAnimated());
    QCOMPARE(channel.evaluate(0.0), 1.0);
    QCOMPARE(channel.keys().front().interp, Interpolation::Bezier);
    QCOMPARE(channel.keys().front().handles, HandleType::AutoClamped);

    QCOMPARE(channel.setKey(0, 3, Interpolation::Linear), 0);
    QCOMPARE(channel.setKey(20, 2, Interpolation::Constant), 2);
    QCOMPARE(channel.setKey(15, 4, Interpolation::Linear), 2);
    QCOMPARE(channel.keys().size(), std::size_t(4));
    QCOMPARE(channel.keys().at(3).frame, 20.0);
    // Linear 3 -> 1 over [0, 10].
    COMPARE_NEAR(channel.evaluate(5.0), 2.0, 1e-12);

    // Replace the value at frame 0 with an existing key: interp and handle type stay.
    Channel edited = channel;
    Key key = edited.keys().front();
    key.handles = HandleType::Vector;
    edited.replaceKey(0, key);
    QCOMPARE(edited.setKey(0, 7, Interpolation::Constant), 0);
    QCOMPARE(edited.keys().size(), std::size_t(4));
    QCOMPARE(edited.keys().front().value, 7.0);
    QCOMPARE(edited.keys().front().interp, Interpolation::Linear);
    QCOMPARE(edited.keys().front().handles, HandleType::Vector);
    // The vector handle follows the new value: a third of the way to (10, 1).
    COMPARE_NEAR(edited.keys().front().right.y(), (1 - 7) / 3.0, 1e-12);
    COMPARE_NEAR(edited.evaluate(5.0), 4.0, 1e-12);
}

void TestChannel::removeKey()
{
    Channel channel = makeChannel({makeKey(0, 0, Interpolation::Bezier, HandleType::Vector),
                                   makeKey(5, 10, Interpolation::Bezier, HandleType::Vector),
                                   makeKey(10, 4, Interpolation::Linear, HandleType::Vector)});
    channel.removeKey(1);
    QCOMPARE(channel.keys().size(), std::size_t(2));
    // Handles recomputed against the new neighbour (10, 4).
    COMPARE_NEAR(channel.keys().front().right.x(), 10.0 / 3, 1e-12);
    COMPARE_NEAR(channel.keys().front().right.y(), 4.0 / 3, 1e-12);
    // Vector handles on both sides of a segment make a straight line.
    COMPARE_NEAR(channel.evaluate(5.0), 2.0, 1e-9);

    channel.removeKey(0);
    QVERIFY(channel.isAnimated());
    channel.removeKey(0);
    QVERIFY(!channel.isAnimated());
    QCOMPARE(channel.staticValue(), 4.0);
    QCOMPARE(channel.evaluate(100.0), 4.0);
}

void TestChannel::replaceKey()
{
    const auto v = HandleType::Vector;
    Channel channel = makeChannel({makeKey(0, 0, Interpolation::Linear, v),
                                   makeKey(4, 8, Interpolation::Linear, v),
                                   makeKey(10, 2, Interpolation::Linear, v)});
    Key moved = channel.keys().front();
    moved.frame = 16;
    moved.value = 5;
    channel.replaceKey(0, moved);
    QCOMPARE(channel.keys().size(), std::size_t(3));
    QCOMPARE(channel.keys().at(0).frame, 4.0);
    QCOMPARE(channel.keys().at(1).frame, 10.0);
    QCOMPARE(channel.keys().at(2).frame, 16.0);
    QCOMPARE(channel.keys().at(2).value, 5.0);
    // Key at 10 now has neighbours (4,8) and (16,5).
    COMPARE_NEAR(channel.keys().at(1).left.x(), -2.0, 1e-12);
    COMPARE_NEAR(channel.keys().at(1).left.y(), 2.0, 1e-12);
    COMPARE_NEAR(channel.keys().at(1).right.x(), 2.0, 1e-12);
    COMPARE_NEAR(channel.keys().at(1).right.y(), 1.0, 1e-12);
    COMPARE_NEAR(channel.evaluate(13.0), 3.5, 1e-12);
    QCOMPARE(channel.keyIndexAt(16.0), 2);
    QCOMPARE(channel.keyIndexAt(0.0), -1);
}

void TestChannel::scaleAndOffset()
{
    const auto b = Interpolation::Bezier;
    Channel channel = makeChannel({makeKey(0, 1, b, HandleType::Free, {-1, 2}, {1, 3}),
                                   makeKey(4, -2, b, HandleType::Free, {-1, 0.5}, {2, 1})});
    const double before = channel.evaluate(1.3);
    channel.scaleValues(-2);
    QCOMPARE(channel.keys().at(0).value, -2.0);
    QCOMPARE(channel.keys().at(1).value, 4.0);
    QCOMPARE(channel.keys().at(0).left, Eigen::Vector2d(-1, -4));
    QCOMPARE(channel.keys().at(0).right, Eigen::Vector2d(1, -6));
    QCOMPARE(channel.keys().at(1).left, Eigen::Vector2d(-1, -1));
    // Scaling all value coordinates scales the curve.
    COMPARE_NEAR(channel.evaluate(1.3), -2 * before, 1e-9);

    channel.offsetValues(0.5);
    QCOMPARE(channel.keys().at(0).value, -1.5);
    QCOMPARE(channel.keys().at(0).right, Eigen::Vector2d(1, -6));
    COMPARE_NEAR(channel.evaluate(1.3), -2 * before + 0.5, 1e-9);

    Channel constant(3);
    constant.scaleValues(4);
    QCOMPARE(constant.staticValue(), 12.0);
    constant.offsetValues(-2);
    QCOMPARE(constant.evaluate(0.0), 10.0);

    // Auto-clamped handles follow the scaled values.
    Channel smooth = fourKeys(Interpolation::Bezier, HandleType::Auto);
    const double smoothBefore = smooth.evaluate(3.0);
    smooth.scaleValues(3);
    COMPARE_NEAR(smooth.keys().at(1).right.y(), 3 * (4 * (1.0 / 3) / 3), 1e-12);
    COMPARE_NEAR(smooth.evaluate(3.0), 3 * smoothBefore, 1e-9);
}

void TestChannel::equality()
{
    const Channel a = fourKeys(Interpolation::CatmullRom);
    Channel b = fourKeys(Interpolation::CatmullRom);
    QVERIFY(a == b);
    b.setExtrapolation(Extrapolation::Cycle);
    QVERIFY(!(a == b));
    b.setExtrapolation(Extrapolation::Constant);
    b.setKey(2, 4.5);
    QVERIFY(!(a == b));
    QVERIFY(Channel(1) == Channel(1));
    QVERIFY(!(Channel(1) == Channel(2)));
    QVERIFY(!(Channel(1) == a));
}

void TestChannel::coincidentFramesDoNotDivideByZero()
{
    for (const Interpolation interp : {Interpolation::Linear,
                                       Interpolation::CatmullRom,
                                       Interpolation::Bezier,
                                       Interpolation::Constant}) {
        for (const HandleType handles : {HandleType::AutoClamped, HandleType::Vector}) {
            for (const Extrapolation e : {Extrapolation::Constant, Extrapolation::Cycle}) {
                const Channel degenerate = makeChannel({makeKey(0, 0, interp, handles),
                                                        makeKey(0, 1, interp, handles),
                                                        makeKey(1, 2, interp, handles)},
                                                       e);
                for (const double f : {-1.0, 0.0, 0.5, 1.0, 2.0}) {
                    QVERIFY(std::isfinite(degenerate.evaluate(f)));
                    QVERIFY(std::isfinite(degenerate.slope(f)));
                }
                const Channel point = makeChannel(
                    {makeKey(3, 1, interp, handles), makeKey(3, 2, interp, handles)}, e);
                for (const double f : {2.0, 3.0, 4.0}) {
                    QVERIFY(std::isfinite(point.evaluate(f)));
                    QVERIFY(std::isfinite(point.slope(f)));
                }
            }
        }
    }
}

QTEST_APPLESS_MAIN(TestChannel)
#include "tst_channel.moc"
