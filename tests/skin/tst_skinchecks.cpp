// Unit tests of the skin's pieces: the solid's distance, the mesh checks, export, and buildSkin
// on small known shapes.

#include "skin/buildskin.h"
#include "skin/meshchecks.h"
#include "skin/meshexport.h"
#include "skin/sampling.h"
#include "skin/solid.h"

#include "tests/skin/creatures.h"

#include <QTemporaryDir>
#include <QtTest>

#include <numbers>

using namespace nereid;

class TestSkinChecks : public QObject
{
    Q_OBJECT

private slots:
    void solidDistance();
    void topologyOfTetrahedron();
    void detectsHoleAndIntersection();
    void singleBall();
    void pairOfBalls_data();
    void pairOfBalls();
    void noPreserveVolume();
    void cancelled();
    void exportFormats_data();
    void exportFormats();
    void exportErrors();
    void octopusIsValid();
};

void TestSkinChecks::solidDistance()
{
    SkinInput in;
    in.balls = {{Eigen::Vector3d(0, 0, 0), 1.0}, {Eigen::Vector3d(1.5, 0, 0), 0.5}};
    in.links = {{0, 1}};
    SkinSolid solid(in, 1.0);
    QCOMPARE(solid.primitiveCount(), 3);
    // On the far side of the big ball.
    QVERIFY(std::abs(solid.primitiveDistance(2, Eigen::Vector3d(-2, 0, 0)) - 1.0) < 1e-12);
    QVERIFY(std::abs(solid.primitiveDistance(2, Eigen::Vector3d(2.5, 0, 0)) - 0.5) < 1e-12);
    // The cone side: tangent points are on both spheres; the distance there is zero.
    const Eigen::Vector3d w(0, 1, 0);
    for (double t : {0.0, 0.3, 0.7, 1.0}) {
        Eigen::Vector3d n;
        const Eigen::Vector3d p = solid.conePoint(2, t, w, &n);
        QVERIFY(std::abs(solid.primitiveDistance(2, p)) < 1e-12);
        QVERIFY(std::abs(solid.primitiveDistance(2, p + 0.1 * n) - 0.1) < 1e-12);
    }
    QVERIFY(solid.distance(Eigen::Vector3d(0.5, 0, 0)) < 0);
    // Shrunk.
    solid.setAlpha(0.5);
    QVERIFY(std::abs(solid.primitiveDistance(0, Eigen::Vector3d(2, 0, 0)) - 1.5) < 1e-12);
    QVERIFY(std::abs(solid.targetVolume() - 4.0 / 3.0 * std::numbers::pi * (1 + 0.125)) < 1e-12);
}

void TestSkinChecks::topologyOfTetrahedron()
{
    const std::vector<Eigen::Vector3d> p = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    const std::vector<SkinFace> f = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}};
    const auto r = checkTopology(p.size(), f);
    QVERIFY(r.isClosedManifold());
    QCOMPARE(r.components, 1);
    QVERIFY(std::abs(enclosedVolume(p, f) - 1.0 / 6) < 1e-12);
    QCOMPARE(countSelfIntersections(p, f), 0);
    QVERIFY(isWatertight(p, f));
    // Inverted orientation is closed but not outward.
    std::vector<SkinFace> inv = f;
    for (auto &face : inv)
        std::swap(face[1], face[2]);
    QVERIFY(checkTopology(p.size(), inv).isClosedManifold());
    QVERIFY(!isWatertight(p, inv));
}

void TestSkinChecks::detectsHoleAndIntersection()
{
    const std::vector<Eigen::Vector3d> p = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    std::vector<SkinFace> f = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}};
    const auto r = checkTopology(p.size(), f);
    QCOMPARE(r.boundaryEdges, 3);
    QVERIFY(!isWatertight(p, f));
    // Two triangles crossing each other.
    const std::vector<Eigen::Vector3d> q
        = {{0, 0, 0}, {2, 0, 0}, {0, 2, 0}, {0.5, 0.5, -1}, {0.5, 0.5, 1}, {3, 3, 0}};
    const std::vector<SkinFace> g = {{0, 1, 2}, {3, 4, 5}};
    QCOMPARE(countSelfIntersections(q, g), 1);
}

void TestSkinChecks::singleBall()
{
    SkinInput in;
    in.balls = {{Eigen::Vector3d(1, 2, 3), 0.7}};
    const SkinMesh m = buildSkin(in, {});
    QVERIFY(m.watertight);
    // Nothing to pay for but the chords: alpha stays at most 1 (spec), and close to it.
    QVERIFY2(m.alpha <= 1.0 && m.alpha > 0.98, qPrintable(QString::number(m.alpha)));
    QVERIFY(m.mesh.n_faces() > 100);
    QVERIFY(std::abs(m.volume / m.targetVolume - 1) < 1e-3);
    QVERIFY(std::abs(enclosedVolume(m.mesh) - m.volume) < 1e-9);
    QVERIFY(isWatertight(m.mesh));
}

void TestSkinChecks::pairOfBalls_data()
{
    QTest::addColumn<double>("r0");
    QTest::addColumn<double>("r1");
    QTest::newRow("equal") << 1.0 << 1.0;
    QTest::newRow("taper") << 1.0 << 0.3;
    QTest::newRow("extreme") << 2.0 << 0.1;
}

void TestSkinChecks::pairOfBalls()
{
    QFETCH(double, r0);
    QFETCH(double, r1);
    SkinInput in;
    in.balls = {{Eigen::Vector3d(0, 0, 0), r0}, {Eigen::Vector3d(r0 + r1, 0, 0), r1}};
    in.links = {{0, 1}};
    const SkinMesh m = buildSkin(in, {});
    QVERIFY(m.watertight);
    QVERIFY2(std::abs(m.volume / m.targetVolume - 1) < 1e-3,
             qPrintable(QString::number(m.volume / m.targetVolume)));
    // Alpha shrinks the balls to pay for the hulls' volume (spec: 0 < alpha <= 1).
    QVERIFY(m.alpha > 0.5 && m.alpha < 1.0);
}

void TestSkinChecks::noPreserveVolume()
{
    SkinInput in;
    in.balls = {{Eigen::Vector3d(0, 0, 0), 1.0}, {Eigen::Vector3d(1.8, 0, 0), 0.8}};
    in.links = {{0, 1}};
    SkinOptions o;
    o.preserveVolume = false;
    o.alpha = 0.8;
    const SkinMesh m = buildSkin(in, o);
    QVERIFY(m.watertight);
    QCOMPARE(m.alpha, 0.8);
    QVERIFY(m.volume < m.targetVolume);
}

void TestSkinChecks::cancelled()
{
    std::atomic<bool> cancel{true};
    const SkinMesh m = buildSkin(testing::octopus(), {}, &cancel);
    QVERIFY(m.cancelled);
    QCOMPARE(int(m.mesh.n_faces()), 0);
}

void TestSkinChecks::exportFormats_data()
{
    QTest::addColumn<QString>("suffix");
    QTest::newRow("obj") << QStringLiteral("obj");
    QTest::newRow("ply") << QStringLiteral("ply");
    QTest::newRow("stl") << QStringLiteral("stl");
    QTest::newRow("off") << QStringLiteral("off");
}

void TestSkinChecks::exportFormats()
{
    QFETCH(QString, suffix);
    SkinInput in;
    in.balls = {{Eigen::Vector3d(0, 0, 0), 1.0}};
    const SkinMesh m = buildSkin(in, {});
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("skin.") + suffix);
    QString error;
    QVERIFY2(exportMesh(m.mesh, path, &error), qPrintable(error));
    QVERIFY(QFileInfo(path).size() > 1000);
}

void TestSkinChecks::exportErrors()
{
    SkinInput in;
    in.balls = {{Eigen::Vector3d(0, 0, 0), 1.0}};
    const SkinMesh m = buildSkin(in, {});
    QString error;
    QVERIFY(!exportMesh(m.mesh, QStringLiteral("/tmp/skin.xyz"), &error));
    QVERIFY(error.contains(QStringLiteral("skin.xyz")));
    QVERIFY(!exportMesh(m.mesh, QStringLiteral("/nonexistent-folder/skin.obj"), &error));
    QVERIFY(error.contains(QStringLiteral("/nonexistent-folder")));
}

void TestSkinChecks::octopusIsValid()
{
    const SkinInput in = testing::octopus();
    // The generator itself must be collision-free.
    for (size_t i = 0; i < in.balls.size(); ++i)
        for (size_t j = i + 1; j < in.balls.size(); ++j) {
            bool linked = false;
            for (const auto &[a, b] : in.links)
                linked = linked || (size_t(a) == i && size_t(b) == j)
                         || (size_t(a) == j && size_t(b) == i);
            const double d = (in.balls[i].center - in.balls[j].center).norm();
            const double rr = in.balls[i].radius + in.balls[j].radius;
            if (linked)
                QVERIFY(std::abs(d - rr) < 1e-9);
            else
                QVERIFY2(d >= rr - 1e-4 * std::min(in.balls[i].radius, in.balls[j].radius),
                         qPrintable(QStringLiteral("%1 %2").arg(i).arg(j)));
        }
    const SkinMesh m = buildSkin(in, {});
    qInfo("octopus: %zu balls, %zu vertices, %zu faces, %.1f ms, alpha %.4f, volume error %.2e, "
          "watertight %d, holes %d, remeshes %d",
          in.balls.size(),
          m.mesh.n_vertices(),
          m.mesh.n_faces(),
          m.ms,
          m.alpha,
          m.volume / m.targetVolume - 1,
          int(m.watertight),
          m.holesClosed,
          m.remeshes);
    QVERIFY(m.watertight);
    QVERIFY(std::abs(m.volume / m.targetVolume - 1) < 1e-3);
}

QTEST_GUILESS_MAIN(TestSkinChecks)
#include "tst_skinchecks.moc"
