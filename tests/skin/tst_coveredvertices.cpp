// uncoverVertices() on a sphere mesh of one ball: a vertex pushed into the ball comes back onto
// its surface when deeper than 1% of the radius (and stays when not); a vertex a second ball
// covers goes onto the crease of the two; and over many seeded second balls, every vertex moved
// comes out (onto the surface, or part of the way where its faces would turn over), every other
// vertex stays, no face turns over and none crosses another.

#include "skin/coveredvertices.h"
#include "skin/meshchecks.h"
#include "skin/meshverify.h"
#include "skin/solid.h"
#include "testmeshes.h"

#include <QtTest>

#include <random>

using namespace nereid;
using Vec = Eigen::Vector3d;

namespace {

// A uvSphere of the unit ball at the origin, each vertex a sample of that ball.
struct BallMesh
{
    std::vector<Vec> points;
    std::vector<SkinFace> faces;
    std::vector<SkinSample> samples;
};

BallMesh ballMesh()
{
    const testing::TestMesh sphere = testing::uvSphere(8, 12);
    BallMesh m{sphere.points, sphere.faces, {}};
    for (const Vec &p : m.points) {
        SkinSample s;
        s.kind = SampleKind::Ball;
        s.prim = 0;
        s.dir = p;
        s.position = p;
        s.normal = p;
        s.spacing = 0.4;
        m.samples.push_back(s);
    }
    return m;
}

SkinInput ballAndOther(const Vec &centre, double radius)
{
    SkinInput in;
    in.balls.push_back(SkinBall{Vec::Zero(), 1.0});
    if (radius > 0)
        in.balls.push_back(SkinBall{centre, radius});
    return in;
}

} // namespace

class TestCoveredVertices : public QObject
{
    Q_OBJECT

private slots:
    void pushedInComesOut_data();
    void pushedInComesOut();
    void coveredGoesOntoCrease();
    void randomCovers();
};

void TestCoveredVertices::pushedInComesOut_data()
{
    QTest::addColumn<double>("depth");
    QTest::addColumn<int>("moved");
    QTest::newRow("0.5% deep: stays") << 0.005 << 0;
    QTest::newRow("5% deep") << 0.05 << 1;
    QTest::newRow("30% deep") << 0.3 << 1;
}

void TestCoveredVertices::pushedInComesOut()
{
    QFETCH(double, depth);
    QFETCH(int, moved);
    BallMesh m = ballMesh();
    const SkinSolid solid(ballAndOther(Vec::Zero(), 0), 1.0);
    const int v = 1 + 3 * 12; // on the equator
    const Vec surface = m.points[size_t(v)];
    m.points[size_t(v)] = (1 - depth) * surface;
    m.samples[size_t(v)].position = m.points[size_t(v)];
    QCOMPARE(uncoverVertices(solid, m.samples, m.points, m.faces, 1.0), moved);
    const Vec expected = moved ? surface : Vec((1 - depth) * surface);
    QVERIFY2((m.points[size_t(v)] - expected).norm() < 1e-12,
             qPrintable(QStringLiteral("vertex at %1 from where it belongs")
                            .arg((m.points[size_t(v)] - expected).norm())));
    QVERIFY((m.samples[size_t(v)].position - m.points[size_t(v)]).norm() < 1e-12);
}

void TestCoveredVertices::coveredGoesOntoCrease()
{
    // A small ball over the north pole (vertex 0), a little to one side (so that the pole has
    // a nearest crease point): their crease is a circle of radius 0.22 near the pole, well
    // inside the pole's neighbours (0.38 away).
    BallMesh m = ballMesh();
    const Vec centre(0.06, 0.03, 1.1);
    const double radius = 0.25;
    const SkinSolid solid(ballAndOther(centre, radius), 1.0);
    QVERIFY(solid.distance(m.points[0]) < -0.1);
    QCOMPARE(uncoverVertices(solid, m.samples, m.points, m.faces, 1.0), 1);
    const Vec &p = m.points[0];
    QVERIFY(std::abs(p.norm() - 1) < 1e-6);
    QVERIFY(std::abs((p - centre).norm() - radius) < 1e-6);
    QCOMPARE(m.samples[0].kind, SampleKind::Crease);
    QVERIFY(findSelfIntersections(m.points, m.faces, 1).empty());
}

void TestCoveredVertices::randomCovers()
{
    int coveredBefore = 0, coveredAfter = 0, movedTotal = 0, onSurface = 0;
    for (unsigned seed = 1; seed <= 200; ++seed) {
        std::mt19937 rng(seed);
        std::uniform_real_distribution<double> unit(-1, 1);
        Vec dir;
        do
            dir = Vec(unit(rng), unit(rng), unit(rng));
        while (dir.norm() < 0.1 || dir.norm() > 1);
        dir.normalize();
        const double lift = 1 + 0.2 * unit(rng) + 0.1;
        const double radius = 0.3 + 0.2 * unit(rng);
        const SkinSolid solid(ballAndOther(lift * dir, radius), 1.0);
        BallMesh m = ballMesh();
        const std::vector<Vec> before = m.points;
        const auto covered = [&](const Vec &p) {
            double local = 0;
            return solid.distance(p, &local) < -0.01 * local;
        };
        for (const Vec &p : m.points)
            coveredBefore += covered(p) ? 1 : 0;
        const int moved = uncoverVertices(solid, m.samples, m.points, m.faces, 1.0);
        movedTotal += moved;
        int changed = 0;
        for (size_t v = 0; v < m.points.size(); ++v) {
            coveredAfter += covered(m.points[v]) ? 1 : 0;
            if ((m.points[v] - before[v]).norm() == 0)
                continue;
            ++changed;
            // Out, onto the surface where its faces allow, and never deeper.
            const double depthBefore = -solid.distance(before[v]);
            const double depthAfter = -solid.distance(m.points[v]);
            QVERIFY2(depthAfter < depthBefore,
                     qPrintable(QStringLiteral("seed %1 vertex %2 from %3 to %4 deep")
                                    .arg(seed)
                                    .arg(v)
                                    .arg(depthBefore)
                                    .arg(depthAfter)));
            onSurface += std::abs(depthAfter) < 1e-6 ? 1 : 0;
            QVERIFY((m.samples[v].position - m.points[v]).norm() < 1e-12);
        }
        QCOMPARE(changed, moved);
        for (const SkinFace &f : m.faces)
            QVERIFY2(faceNormal(m.points, f).dot(faceNormal(before, f)) > 0,
                     qPrintable(QStringLiteral("seed %1: a face turned over").arg(seed)));
        QVERIFY2(findSelfIntersections(m.points, m.faces, 1).empty(),
                 qPrintable(QStringLiteral("seed %1: faces cross").arg(seed)));
    }
    qInfo("covered vertices %d before, %d after; %d moved, %d onto the surface",
          coveredBefore,
          coveredAfter,
          movedTotal,
          onSurface);
    QVERIFY(movedTotal > 0);
    QVERIFY(onSurface > movedTotal / 2);
    QVERIFY(coveredAfter < coveredBefore / 2);
}

QTEST_GUILESS_MAIN(TestCoveredVertices)
#include "tst_coveredvertices.moc"
