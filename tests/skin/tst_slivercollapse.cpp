// collapseSlivers() on small closed meshes whose answer is known: needles next to a vertex go
// and give back the mesh without them, still closed, manifold, outward and of the same volume;
// on a tetrahedron, where any collapse would break the mesh, and on a mesh without slivers,
// nothing changes. (On skins, tst_skinproperties counts what is left under 5 degrees.)

#include "skin/meshchecks.h"
#include "skin/slivercollapse.h"

#include <QtTest>

#include <numbers>

using namespace nereid;
using Vec = Eigen::Vector3d;

namespace {

constexpr double kFiveDegrees = 5 * std::numbers::pi / 180;

struct Mesh
{
    std::vector<Vec> points;
    std::vector<SkinFace> faces;
};

// The unit octahedron, faces counter-clockwise seen from outside.
Mesh octahedron()
{
    Mesh m;
    m.points = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    m.faces
        = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
    return m;
}

// Face `face` split at a new point a fraction `t` of the way from its first corner to its
// centre, lifted off the face by `lift`: two needles beside that corner when t is small.
Mesh withPointNearCorner(Mesh m, int face, double t, double lift)
{
    const SkinFace f = m.faces[size_t(face)];
    const Vec &a = m.points[size_t(f[0])], &b = m.points[size_t(f[1])], &c = m.points[size_t(f[2])];
    const Vec centre = (a + b + c) / 3;
    const Vec normal = (b - a).cross(c - a).normalized();
    const int u = int(m.points.size());
    m.points.push_back(a + t * (centre - a) + lift * normal);
    m.faces[size_t(face)] = {f[0], f[1], u};
    m.faces.push_back({f[1], f[2], u});
    m.faces.push_back({f[2], f[0], u});
    return m;
}

int thinFaces(const Mesh &m)
{
    std::vector<double> angles;
    angleStats(m.points, m.faces, &angles);
    return int(std::count_if(angles.begin(), angles.end(), [](double a) { return a < 5; }));
}

} // namespace

class TestSliverCollapse : public QObject
{
    Q_OBJECT

private slots:
    void needlesGo_data();
    void needlesGo();
    void tetrahedronStays();
    void fatMeshesStay();
};

void TestSliverCollapse::needlesGo_data()
{
    QTest::addColumn<int>("face");
    QTest::addColumn<double>("t");
    QTest::addColumn<double>("lift");
    for (int face : {0, 3, 6})
        for (double t : {0.02, 0.05})
            for (double lift : {0.0, 0.001, -0.001})
                QTest::addRow("face %d, t %.2f, lift %+.3f", face, t, lift) << face << t << lift;
}

void TestSliverCollapse::needlesGo()
{
    QFETCH(int, face);
    QFETCH(double, t);
    QFETCH(double, lift);
    Mesh m = withPointNearCorner(octahedron(), face, t, lift);
    QVERIFY(thinFaces(m) >= 2);
    QCOMPARE(collapseSlivers(m.points, m.faces, kFiveDegrees), 1);
    QCOMPARE(m.faces.size(), std::size_t(8));
    QCOMPARE(thinFaces(m), 0);
    const TopologyReport topology = checkTopology(m.points.size(), m.faces);
    QCOMPARE(topology.boundaryEdges, 0);
    QCOMPARE(topology.nonManifoldEdges, 0);
    QCOMPARE(topology.nonManifoldVertices, 0);
    QCOMPARE(countSelfIntersections(m.points, m.faces), 0);
    // The octahedron again, outward: its volume is 4/3.
    QVERIFY(std::abs(enclosedVolume(m.points, m.faces) - 4.0 / 3.0) < 1e-9);
}

void TestSliverCollapse::tetrahedronStays()
{
    // A tetrahedron with a needle: any collapse would leave two faces back to back.
    Mesh m;
    m.points = {{0, 0, 0}, {1, 0, 0}, {0.01, 0.02, 0}, {0, 0, 1}};
    m.faces = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {2, 0, 3}};
    QVERIFY(thinFaces(m) >= 1);
    const std::vector<SkinFace> before = m.faces;
    QCOMPARE(collapseSlivers(m.points, m.faces, kFiveDegrees), 0);
    QCOMPARE(m.faces, before);
}

void TestSliverCollapse::fatMeshesStay()
{
    Mesh m = octahedron();
    const std::vector<SkinFace> before = m.faces;
    QCOMPARE(collapseSlivers(m.points, m.faces, kFiveDegrees), 0);
    QCOMPARE(m.faces, before);
}

QTEST_APPLESS_MAIN(TestSliverCollapse)
#include "tst_slivercollapse.moc"
