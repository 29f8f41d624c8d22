// splitPinchedVertices() on meshes whose answer is known: two octahedra touching tip to tip (a
// pinch), a sphere with a doubled triangle pinched onto three of its vertices, and a pinch with
// a sliver of another sheet right where one copy is pulled to. Each copy of a pinched vertex goes
// 5% of the way towards the middle of its own fan (in the surface's tangent plane, where its
// normal is given), and less where that would cross a face.

#include "skin/holeclosing.h"
#include "skin/meshchecks.h"
#include "skin/meshverify.h"

#include "tests/skin/testmeshes.h"

#include <Eigen/Geometry>
#include <QtTest>

#include <cmath>
#include <numbers>
#include <random>

using namespace nereid;
using Vec = Eigen::Vector3d;

namespace {

using testing::TestMesh;

// An octahedron round `centre` with corners centre +- each column of `frame` (a rotation),
// faces counter-clockwise seen from outside.
void addOctahedron(TestMesh &m, const Vec &centre, const Eigen::Matrix3d &frame)
{
    for (int sx : {1, -1})
        for (int sy : {1, -1})
            for (int sz : {1, -1}) {
                int a = m.pointAt(centre + sx * frame.col(0));
                int b = m.pointAt(centre + sy * frame.col(1));
                int c = m.pointAt(centre + sz * frame.col(2));
                if (sx * sy * sz < 0)
                    std::swap(b, c);
                m.faces.push_back({a, b, c});
            }
}

// A rotation taking x to d (d of unit length), any about d.
Eigen::Matrix3d frameAlong(const Vec &d)
{
    return Eigen::Quaterniond::FromTwoVectors(Vec::UnitX(), d).toRotationMatrix();
}

// The vertex that the faces of [first, last) use at `near` (within 0.1 of it).
int cornerNear(const TestMesh &m, size_t first, size_t last, const Vec &near)
{
    int found = -1;
    for (size_t f = first; f < last; ++f)
        for (int v : m.faces[f])
            if ((m.points[size_t(v)] - near).norm() < 0.1) {
                if (found >= 0 && found != v)
                    return -2; // two different vertices: the fan was not kept together
                found = v;
            }
    return found;
}

} // namespace

class TestPinchSplit : public QObject
{
    Q_OBJECT

private slots:
    // Octahedron A ends in the origin along -x, octahedron B along d, tilted by `tilt` from +x;
    // the whole is turned by a random rotation. The origin splits in two, and each copy goes 5%
    // of the way to its octahedron's centre: nothing lies in the way.
    void splitsTwoFans_data()
    {
        QTest::addColumn<double>("tilt");
        QTest::addColumn<int>("seed");
        for (double tilt : {0.0, 30.0, 60.0})
            for (int seed : {1, 2, 3})
                QTest::addRow("tilt %g seed %d", tilt, seed) << tilt << seed;
    }
    void splitsTwoFans()
    {
        QFETCH(double, tilt);
        QFETCH(int, seed);
        std::mt19937 random(static_cast<unsigned>(seed));
        std::normal_distribution<double> normal;
        const Eigen::Matrix3d turn
            = Eigen::Quaterniond(normal(random), normal(random), normal(random), normal(random))
                  .normalized()
                  .toRotationMatrix();
        const double t = tilt * std::numbers::pi / 180;
        const Vec d(std::cos(t), std::sin(t), 0);
        TestMesh m;
        addOctahedron(m, turn * Vec(-1, 0, 0), turn);
        addOctahedron(m, turn * d, turn * frameAlong(d));
        QCOMPARE(m.points.size(), size_t(11)); // the tips share one point
        QCOMPARE(checkTopology(m.points.size(), m.faces).nonManifoldVertices, 1);

        std::vector<int> origin;
        QCOMPARE(splitPinchedVertices(m.points, m.faces, &origin), 1);
        QCOMPARE(origin.size(), size_t(1));
        QVERIFY(checkTopology(m.points.size(), m.faces).isClosedManifold());
        QVERIFY(findSelfIntersections(m.points, m.faces).empty());
        QVERIFY(enclosedVolume(m.points, m.faces) > 0);
        const int a = cornerNear(m, 0, 8, Vec::Zero());
        const int b = cornerNear(m, 8, 16, Vec::Zero());
        QVERIFY(a >= 0 && b >= 0 && a != b);
        QVERIFY(origin[0] == a || origin[0] == b);
        QVERIFY((m.points[size_t(a)] - turn * Vec(-0.05, 0, 0)).norm() < 1e-12);
        QVERIFY((m.points[size_t(b)] - turn * (0.05 * d)).norm() < 1e-12);
    }

    // The same two octahedra with the surface's normal at the shared tip given, at `angle` from
    // the axis in the xy plane: each copy's pull keeps to the tangent plane there (a straight pull
    // into a fan of long edges would leave the surface), its part along the normal dropped.
    void pullsInTheTangentPlane_data()
    {
        QTest::addColumn<double>("angle");
        for (double angle : {90.0, 60.0, 45.0, 20.0})
            QTest::addRow("normal %g degrees from the axis", angle) << angle;
    }
    void pullsInTheTangentPlane()
    {
        QFETCH(double, angle);
        const double t = angle * std::numbers::pi / 180;
        const Vec n(std::cos(t), std::sin(t), 0);
        TestMesh m;
        addOctahedron(m, Vec(-1, 0, 0), Eigen::Matrix3d::Identity());
        addOctahedron(m, Vec(1, 0, 0), Eigen::Matrix3d::Identity());
        std::vector<Vec> normals(m.points.size(), Vec::UnitZ());
        normals[size_t(m.pointAt(Vec::Zero()))] = n;

        QCOMPARE(splitPinchedVertices(m.points, m.faces, nullptr, &normals), 1);
        QVERIFY(checkTopology(m.points.size(), m.faces).isClosedManifold());
        QVERIFY(findSelfIntersections(m.points, m.faces).empty());
        const int a = cornerNear(m, 0, 8, Vec::Zero());
        const int b = cornerNear(m, 8, 16, Vec::Zero());
        QVERIFY(a >= 0 && b >= 0 && a != b);
        for (const auto &[copy, straight] :
             {std::pair{a, Vec(-0.05, 0, 0)}, {b, Vec(0.05, 0, 0)}}) {
            const Vec moved = m.points[size_t(copy)];
            QVERIFY(std::abs(moved.dot(n)) < 1e-12);
            QVERIFY((moved - (straight - straight.dot(n) * n)).norm() < 1e-12);
        }
    }

    // A doubled triangle (a flat piece, both sides) on three vertices of a sphere far apart: each
    // of them is pinched. Split, the doubled triangle is a piece of its own on its own vertices,
    // which removeTinyPieces() drops, and the sphere is closed again.
    void separatesDoubledTriangle_data()
    {
        QTest::addColumn<int>("rings");
        QTest::addColumn<int>("segments");
        QTest::newRow("8 x 12") << 8 << 12;
        QTest::newRow("12 x 24") << 12 << 24;
    }
    void separatesDoubledTriangle()
    {
        QFETCH(int, rings);
        QFETCH(int, segments);
        TestMesh m = testing::uvSphere(rings, segments);
        const size_t sphereFaces = m.faces.size();
        const int north = 0, south = int(m.points.size()) - 1;
        const int equator = 1 + (rings / 2 - 1) * segments; // on the equator, at phi = 0
        m.faces.push_back({north, equator, south});
        m.faces.push_back({north, south, equator});
        const TopologyReport before = checkTopology(m.points.size(), m.faces);
        QCOMPARE(before.nonManifoldVertices, 3);
        QCOMPARE(before.twoFaceVertices, 0);

        std::vector<int> origin;
        QCOMPARE(splitPinchedVertices(m.points, m.faces, &origin), 3);
        QCOMPARE(checkTopology(m.points.size(), m.faces).components, 2);
        QCOMPARE(removeTinyPieces(m.faces, m.points.size(), 8), 1);
        QCOMPARE(m.faces.size(), sphereFaces);
        QVERIFY(checkTopology(m.points.size(), m.faces).isClosedManifold());
        QVERIFY(findSelfIntersections(m.points, m.faces).empty());
    }

    // Two octahedra tip to tip along x, and a sliver of another sheet inside octahedron A along
    // its axis, from x = -0.02 to -0.08. Pulled the whole 5% (to x = -0.05), or half of that, A's
    // tip would come out through the sliver; a quarter (x = -0.0125) keeps the sliver inside. B's
    // copy is pulled the whole way.
    void pullsLessWhereAFaceIsInTheWay()
    {
        TestMesh m;
        addOctahedron(m, Vec(-1, 0, 0), Eigen::Matrix3d::Identity());
        addOctahedron(m, Vec(1, 0, 0), Eigen::Matrix3d::Identity());
        const int s0 = m.pointAt({-0.02, 0.0003, 0.002});
        const int s1 = m.pointAt({-0.08, 0.0021, -0.0012});
        const int s2 = m.pointAt({-0.081, -0.0019, -0.0009});
        m.faces.push_back({s0, s1, s2});
        QVERIFY(findSelfIntersections(m.points, m.faces).empty());
        // With A's tip where the whole pull or half of it would take it, the sliver crosses A;
        // at a quarter it does not.
        for (const auto &[tipX, crossing] :
             {std::pair{-0.05, true}, {-0.025, true}, {-0.0125, false}}) {
            TestMesh alone;
            addOctahedron(alone, Vec(-1, 0, 0), Eigen::Matrix3d::Identity());
            alone.points[size_t(alone.pointAt(Vec::Zero()))] = Vec(tipX, 0, 0);
            for (const int v : {s0, s1, s2})
                alone.points.push_back(m.points[size_t(v)]);
            const int n = int(alone.points.size());
            alone.faces.push_back({n - 3, n - 2, n - 1});
            QCOMPARE(!findSelfIntersections(alone.points, alone.faces).empty(), crossing);
        }

        QCOMPARE(splitPinchedVertices(m.points, m.faces), 1);
        QVERIFY(checkTopology(m.points.size(), m.faces).nonManifoldVertices == 0);
        QVERIFY(findSelfIntersections(m.points, m.faces).empty());
        const int a = cornerNear(m, 0, 8, Vec::Zero());
        const int b = cornerNear(m, 8, 16, Vec::Zero());
        QVERIFY(a >= 0 && b >= 0 && a != b);
        QVERIFY((m.points[size_t(a)] - Vec(-0.0125, 0, 0)).norm() < 1e-12);
        QVERIFY((m.points[size_t(b)] - Vec(0.05, 0, 0)).norm() < 1e-12);
    }

    // A closed mesh without a pinch is left as it was.
    void leavesAManifoldAlone()
    {
        TestMesh m = testing::uvSphere(10, 16);
        const TestMesh before = m;
        QCOMPARE(splitPinchedVertices(m.points, m.faces), 0);
        QCOMPARE(m.faces, before.faces);
        QCOMPARE(m.points, before.points);
    }
};

QTEST_GUILESS_MAIN(TestPinchSplit)
#include "tst_pinchsplit.moc"
