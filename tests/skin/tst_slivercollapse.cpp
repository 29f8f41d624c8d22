// collapseSlivers() on small closed meshes whose answer is known: needles next to a vertex go
// and give back the mesh without them, still closed, manifold, outward and of the same volume;
// a cap that no collapse may remove has its long edge flipped; a corner of three faces folded
// into a pocket goes with the needle its removal leaves; on a tetrahedron, where any collapse or
// flip would break the mesh, and on a mesh without slivers, nothing changes; a vertex that would
// end further from the faces taking its place than it is allowed to stays. (On skins,
// tst_skinproperties counts what is left under 5 degrees.)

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

// The octahedron with face {0, 2, 4} cut into seven: a cap (0, 2, w) with w a height `capHeight`
// above the middle of edge 0-2, and two points c, d a height `sideHeight` above the edge, half
// way from w to its ends, so that collapsing w into either end would leave a face under five
// degrees and every other collapse turns a face over or breaks the link condition. In the face's
// own coordinates x runs from corner 0 (-1) to corner 2 (1) and y towards corner 4.
Mesh withCapOnEdge(double capHeight, double sideHeight)
{
    Mesh m = octahedron();
    const Vec a = m.points[0], b = m.points[2], top = m.points[4];
    const Vec middle = (a + b) / 2;
    const double topHeight = (top - middle).norm() / (b - middle).norm(); // in half edges
    const auto at = [&](double x, double y) {
        return Vec(middle + x * (b - middle) + y / topHeight * (top - middle));
    };
    const int w = 6, c = 7, d = 8;
    m.points.push_back(at(0, capHeight));
    m.points.push_back(at(0.5, sideHeight));
    m.points.push_back(at(-0.5, sideHeight));
    m.faces[0] = {0, 2, w};
    for (const SkinFace &f :
         std::vector<SkinFace>{{2, c, w}, {c, d, w}, {d, 0, w}, {2, 4, c}, {c, 4, d}, {d, 4, 0}})
        m.faces.push_back(f);
    return m;
}

// The octahedron with edge 0-2 split at y, a fraction `t` of the way from corner 0, and a
// vertex w of three faces in face (0, y, 4): a height `height` (in edge lengths 0-y) from the
// middle of 0-y towards corner 4, pushed `sink` (in the same units) into the solid. w sticks out
// of a needle (0, y, 4) in a pocket; the faces round it are slivers.
Mesh withFoldedCorner(double t, double height, double sink)
{
    Mesh m = octahedron();
    const Vec p0 = m.points[0], p2 = m.points[2], p4 = m.points[4];
    const int y = 6, w = 7;
    const Vec py = p0 + t * (p2 - p0);
    const double unit = (py - p0).norm();
    const Vec up = (p4 - 0.5 * (p0 + py)).normalized();
    const Vec out = (py - p0).cross(p4 - p0).normalized();
    m.points.push_back(py);
    m.points.push_back(0.5 * (p0 + py) + height * unit * up - sink * unit * out);
    // Faces (0, 2, 4) and (2, 0, 5) split at y; (0, y, 4) split at w.
    m.faces[0] = {y, 2, 4};
    m.faces[4] = {2, y, 5};
    for (const SkinFace &f : std::vector<SkinFace>{{y, 0, 5}, {0, y, w}, {y, 4, w}, {4, 0, w}})
        m.faces.push_back(f);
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
    void capsFlip_data();
    void capsFlip();
    void foldedCornersGo_data();
    void foldedCornersGo();
    void keepWithin_data();
    void keepWithin();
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

void TestSliverCollapse::capsFlip_data()
{
    QTest::addColumn<double>("capHeight");
    QTest::addColumn<double>("sideHeight");
    for (double cap : {0.03, 0.05})
        for (double side : {0.1, 0.12})
            QTest::addRow("cap %.2f, sides %.2f", cap, side) << cap << side;
}

void TestSliverCollapse::capsFlip()
{
    QFETCH(double, capHeight);
    QFETCH(double, sideHeight);
    Mesh m = withCapOnEdge(capHeight, sideHeight);
    QCOMPARE(thinFaces(m), 1);
    QVERIFY(std::abs(enclosedVolume(m.points, m.faces) - 4.0 / 3.0) < 1e-9);
    QCOMPARE(collapseSlivers(m.points, m.faces, kFiveDegrees), 1);
    QCOMPARE(m.faces.size(), std::size_t(14));
    QCOMPARE(thinFaces(m), 0);
    // Edge 0-2 gave way to w-5: faces (0, 5, w) and (5, 2, w) replace (0, 2, w) and (2, 0, 5).
    const auto hasFace = [&](SkinFace f) {
        for (int turn = 0; turn < 3; ++turn) {
            if (std::find(m.faces.begin(), m.faces.end(), f) != m.faces.end())
                return true;
            std::rotate(f.begin(), f.begin() + 1, f.end());
        }
        return false;
    };
    QVERIFY(hasFace({0, 5, 6}));
    QVERIFY(hasFace({5, 2, 6}));
    const TopologyReport topology = checkTopology(m.points.size(), m.faces);
    QVERIFY(topology.isClosedManifold());
    QCOMPARE(countSelfIntersections(m.points, m.faces), 0);
    // The octahedron less the tetrahedron (0, 2, w, 5) that the new edge cuts off.
    const Vec &p0 = m.points[0], &p2 = m.points[2], &w = m.points[6], &p5 = m.points[5];
    const double cutOff = std::abs((p0 - p5).cross(p2 - p5).dot(w - p5)) / 6;
    QVERIFY(cutOff > 0);
    QVERIFY(std::abs(enclosedVolume(m.points, m.faces) - (4.0 / 3.0 - cutOff)) < 1e-9);
}

void TestSliverCollapse::foldedCornersGo_data()
{
    QTest::addColumn<double>("t");
    QTest::addColumn<double>("height");
    QTest::addColumn<double>("sink");
    for (double t : {0.01, 0.02})
        for (double height : {0.05, 0.2})
            for (double sink : {0.6, 1.0, 2.0})
                QTest::addRow("t %.2f, height %.2f, sink %.1f", t, height, sink)
                    << t << height << sink;
}

void TestSliverCollapse::foldedCornersGo()
{
    QFETCH(double, t);
    QFETCH(double, height);
    QFETCH(double, sink);
    Mesh m = withFoldedCorner(t, height, sink);
    QVERIFY(checkTopology(m.points.size(), m.faces).isClosedManifold());
    const int before = thinFaces(m);
    QVERIFY(before >= 2);
    const int removed = collapseSlivers(m.points, m.faces, kFiveDegrees);
    QVERIFY(removed >= 1);
    QCOMPARE(thinFaces(m), 0);
    QVERIFY(checkTopology(m.points.size(), m.faces).isClosedManifold());
    QCOMPARE(countSelfIntersections(m.points, m.faces), 0);
    // w went, and one of 0 and y into the other: the octahedron again, outward, its corner 0
    // where either of them was.
    QCOMPARE(m.faces.size(), std::size_t(8));
    const auto used = [&](int v) {
        return std::any_of(m.faces.begin(), m.faces.end(), [&](const SkinFace &f) {
            return std::find(f.begin(), f.end(), v) != f.end();
        });
    };
    QVERIFY(!used(7));
    QVERIFY(used(0) != used(6));
    Mesh moved = octahedron();
    moved.points[0] = m.points[6];
    const double volume = enclosedVolume(m.points, m.faces);
    QVERIFY(std::abs(volume - 4.0 / 3.0) < 1e-9
            || std::abs(volume - enclosedVolume(moved.points, moved.faces)) < 1e-9);
}

void TestSliverCollapse::keepWithin_data()
{
    QTest::addColumn<double>("lift");
    QTest::addColumn<double>("allowed"); // in lifts
    QTest::addColumn<bool>("removed");
    for (double lift : {0.001, -0.001, 0.004}) {
        QTest::addRow("lift %+.3f, allowed 1.1 lifts", lift) << lift << 1.1 << true;
        QTest::addRow("lift %+.3f, allowed 0.9 lifts", lift) << lift << 0.9 << false;
    }
}

// The needles' point u stands `lift` off the face it split: the face that takes its place when
// it goes. It may go only where keepWithin(u) allows that far, and no other vertex may go.
void TestSliverCollapse::keepWithin()
{
    QFETCH(double, lift);
    QFETCH(double, allowed);
    QFETCH(bool, removed);
    Mesh m = withPointNearCorner(octahedron(), 0, 0.02, lift);
    const int u = int(m.points.size()) - 1;
    const std::vector<SkinFace> before = m.faces;
    int asked = 0;
    const int count = collapseSlivers(m.points, m.faces, kFiveDegrees, [&](int v) {
        ++asked;
        return v == u ? allowed * std::abs(lift) : 0.0;
    });
    QVERIFY(asked > 0);
    QVERIFY(checkTopology(m.points.size(), m.faces).isClosedManifold());
    if (removed) {
        QCOMPARE(count, 1);
        QCOMPARE(m.faces.size(), std::size_t(8));
        QVERIFY(std::abs(enclosedVolume(m.points, m.faces) - 4.0 / 3.0) < 1e-9);
    } else {
        // u stays (its needles may have an edge flipped instead).
        QVERIFY(std::any_of(m.faces.begin(), m.faces.end(), [&](const SkinFace &f) {
            return std::find(f.begin(), f.end(), u) != f.end();
        }));
        QCOMPARE(m.faces.size(), before.size());
    }
}

void TestSliverCollapse::tetrahedronStays()
{
    // A tetrahedron with a needle: any collapse would leave two faces back to back, and any
    // flip would make an edge it has already.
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
