// SolidVolume (the solid's volume without a mesh, for the first guess of alpha) against exact
// volumes: a ball, and round cones whose hull is two spherical caps and a frustum, at several
// alphas and axis directions; and against a stratified sampling of the solid's own signed
// distance for seeded random creatures of every shape. estimateAlpha() lands on the target, and
// buildSkin's guess near the alpha its mesh ends at.

#include "skin/buildskin.h"
#include "skin/solid.h"
#include "skin/solidvolume.h"

#include "tests/skin/creatures.h"

#include <QtTest>

#include <cmath>
#include <numbers>
#include <random>

using namespace nereid;
using Vec = Eigen::Vector3d;

Q_DECLARE_METATYPE(nereid::SkinInput)

namespace {

constexpr double kPi = std::numbers::pi;

double capVolume(double r, double h)
{
    return kPi * h * h * (3 * r - h) / 3;
}

// The convex hull of two balls (radii ra, rb, centres d apart), exactly: the cap of each ball
// beyond its tangent circle's plane and the frustum between the two circles.
double roundConeVolume(double ra, double rb, double d)
{
    if (d <= std::abs(ra - rb))
        return 4.0 / 3 * kPi * std::pow(std::max(ra, rb), 3);
    const double sb = (ra - rb) / d, cb2 = 1 - sb * sb;
    const double length = d * cb2;
    const double ca = ra * std::sqrt(cb2), cb = rb * std::sqrt(cb2);
    return capVolume(ra, ra * (1 + sb)) + capVolume(rb, rb * (1 - sb))
           + kPi * length * (ca * ca + ca * cb + cb * cb) / 3;
}

// The solid's volume from its signed distance at one jittered point per cell of an n^3 grid
// over its box: an oracle that shares no geometry with SolidVolume.
double sampledVolume(const SkinSolid &solid, int n, std::uint64_t seed)
{
    Vec lo = Vec::Constant(1e300), hi = -lo;
    for (int i = 0; i < solid.ballCount(); ++i) {
        const SkinBall &b = solid.ball(i);
        lo = lo.cwiseMin(b.center - Vec::Constant(b.radius));
        hi = hi.cwiseMax(b.center + Vec::Constant(b.radius));
    }
    const Vec cell = (hi - lo) / n;
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> unit(0, 1);
    long inside = 0;
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j)
            for (int k = 0; k < n; ++k) {
                const Vec p = lo
                              + Vec((i + unit(rng)) * cell.x(),
                                    (j + unit(rng)) * cell.y(),
                                    (k + unit(rng)) * cell.z());
                inside += solid.distance(p) < 0;
            }
    return double(inside) * cell.prod();
}

SkinInput pair(double ra, double rb, double d, const Vec &axis)
{
    SkinInput in;
    in.balls.push_back({Vec(0.3, -0.2, 0.1), ra});
    in.balls.push_back({Vec(0.3, -0.2, 0.1) + d * axis.normalized(), rb});
    in.links.push_back({0, 1});
    return in;
}

} // namespace

class TestSolidVolume : public QObject
{
    Q_OBJECT

private slots:
    void exactShapes_data();
    void exactShapes();
    void randomCreatures_data();
    void randomCreatures();
    void tinySpacing();
    void stackedBigBalls();
};

void TestSolidVolume::exactShapes_data()
{
    QTest::addColumn<SkinInput>("input");
    QTest::addColumn<double>("alpha");
    QTest::addColumn<double>("exact"); // at alpha

    SkinInput ball;
    ball.balls.push_back({Vec(1, 2, 3), 0.7});
    for (double alpha : {1.0, 0.8})
        QTest::addRow("ball, alpha %.1f", alpha)
            << ball << alpha << 4.0 / 3 * kPi * std::pow(0.7 * alpha, 3);

    struct Cone
    {
        const char *name;
        double ra, rb, d;
        Vec axis;
    };
    const Cone cones[] = {
        {"equal balls along x", 0.5, 0.5, 1.0, Vec(1, 0, 0)},
        {"touching, tilted", 1.0, 0.4, 1.4, Vec(1, 2, -0.5)},
        {"small beside large, along z", 2.0, 0.1, 2.1, Vec(0, 0, 1)},
        {"overlapping, diagonal", 0.9, 0.6, 0.8, Vec(1, 1, 1)},
        {"axis across the rays", 0.3, 0.7, 1.0, Vec(0.05, 1, 0)},
    };
    for (const Cone &c : cones)
        for (double alpha : {1.0, 0.85})
            QTest::addRow("%s, alpha %.2f", c.name, alpha)
                << pair(c.ra, c.rb, c.d, c.axis) << alpha
                << roundConeVolume(alpha * c.ra, alpha * c.rb, c.d);
}

void TestSolidVolume::exactShapes()
{
    QFETCH(SkinInput, input);
    QFETCH(double, alpha);
    QFETCH(double, exact);
    const SkinSolid solid(input, 1.0);
    double smallest = 1e300;
    for (const SkinBall &b : input.balls)
        smallest = std::min(smallest, b.radius);
    const SolidVolume volume(solid, 0.05 * smallest);
    QVERIFY2(std::abs(volume.at(alpha) / exact - 1) < 2e-3,
             qPrintable(QStringLiteral("%1 against %2").arg(volume.at(alpha)).arg(exact)));
}

void TestSolidVolume::randomCreatures_data()
{
    QTest::addColumn<int>("seed");
    QTest::addColumn<int>("shape");
    for (int seed = 0; seed < 12; ++seed)
        QTest::addRow("seed %d", seed) << seed << seed % 4;
}

void TestSolidVolume::randomCreatures()
{
    QFETCH(int, seed);
    QFETCH(int, shape);
    const testing::Creature creature
        = testing::randomCreature(5000 + std::uint64_t(seed), testing::CreatureShape(shape), 10);
    const auto input = testing::evaluate(creature);
    QVERIFY(input);
    SkinSolid solid(*input, 1.0);
    double median = 0;
    {
        std::vector<double> radii;
        for (const SkinBall &b : input->balls)
            radii.push_back(b.radius);
        std::nth_element(radii.begin(), radii.begin() + long(radii.size() / 2), radii.end());
        median = radii[radii.size() / 2];
    }
    const SolidVolume volume(solid, 0.1 * median);
    for (double alpha : {1.0, 0.85}) {
        solid.setAlpha(alpha);
        const double oracle = sampledVolume(solid, 100, std::uint64_t(seed));
        const double estimate = volume.at(alpha);
        QVERIFY2(std::abs(estimate / oracle - 1) < 5e-3,
                 qPrintable(QStringLiteral("alpha %1: %2 against sampled %3")
                                .arg(alpha)
                                .arg(estimate)
                                .arg(oracle)));
    }
    // The alpha estimated for a target between the volumes at 0.5 and 1 gives it.
    const double target = 0.5 * (volume.at(0.5) + volume.at(1.0));
    const double alpha = estimateAlpha(volume, target, 1.0, 1e-4);
    QVERIFY(alpha > 0.5 && alpha < 1.0);
    QVERIFY(std::abs(volume.at(alpha) / target - 1) <= 1e-4);
    // Beyond what alpha 1 holds: alpha 1.
    QCOMPARE(estimateAlpha(volume, 1.5 * volume.at(1.0), 1.0), 1.0);
    // buildSkin's guess lands within 1% of the alpha its mesh ends at (it samples the solid
    // there, and re-meshes if the search moves alpha 3%).
    const SkinMesh skin = buildSkin(*input, {});
    QVERIFY(skin.watertight);
    const double guess = guessAlpha(solid, solid.targetVolume());
    QVERIFY2(std::abs(guess / skin.alpha - 1) < 0.01,
             qPrintable(QStringLiteral("guess %1, final %2").arg(guess).arg(skin.alpha)));
}

// A spacing far below the balls' size (ten million times under the extent: 10^15 rays asked)
// is widened to the ray budget, and the volume stays right.
void TestSolidVolume::tinySpacing()
{
    const SkinInput input = pair(1.0, 0.6, 1.5, Vec(1, 0.2, 0.1));
    const SkinSolid solid(input, 1.0);
    const SolidVolume volume(solid, 1e-7, 50000);
    QVERIFY(volume.rayCount() <= 50000);
    QVERIFY(volume.rayCount() > 40000);
    const double exact = roundConeVolume(1.0, 0.6, 1.5);
    QVERIFY2(std::abs(volume.at(1.0) / exact - 1) < 2e-3,
             qPrintable(QStringLiteral("%1 against %2").arg(volume.at(1.0)).arg(exact)));
}

// Thirty balls in a row along the rays (SolidVolume tilts them off the longest axis by (0.29,
// 0.17)), asked for at a spacing of a four-hundredth of their radius (as many small balls
// elsewhere would make it): every ray meets every ball and cone, 11.5 million pairs, and the
// spacing is widened until they fit the budget (20 per ray of the 200 000 allowed), the volume
// still right (the row is one capsule).
void TestSolidVolume::stackedBigBalls()
{
    const Vec along = Vec(1, 0.29, 0.17).normalized();
    SkinInput input;
    for (int i = 0; i < 30; ++i) {
        input.balls.push_back({2.0 * i * along, 1.0});
        if (i > 0)
            input.links.push_back({i - 1, i});
    }
    const SkinSolid solid(input, 1.0);
    const SolidVolume volume(solid, 0.0025);
    QVERIFY2(
        volume.pairCount() <= 20 * 200000,
        qPrintable(
            QStringLiteral("%1 pairs on %2 rays").arg(volume.pairCount()).arg(volume.rayCount())));
    const double exact = kPi * 58 + 4.0 / 3 * kPi;
    QVERIFY2(std::abs(volume.at(1.0) / exact - 1) < 2e-3,
             qPrintable(QStringLiteral("%1 against %2").arg(volume.at(1.0)).arg(exact)));
}

QTEST_APPLESS_MAIN(TestSolidVolume)
#include "tst_solidvolume.moc"
