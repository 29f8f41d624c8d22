// The skin pipeline's lookup structures against plain references on seeded random workloads:
// EdgeTable and VertexEdgeMap (directed edge -> int, with erasure, vertices with more edges than
// a block holds, and vertices added after construction) against std::map, and PointIndex's
// radius and k-nearest queries, also over points appended after the index was built, against a
// search over every point; neighboursWithin() (each point's own radius) against the same; and
// FaceGrid's crossing and nearest-face queries against a search over every face, also after
// corners have moved off the box the grid was laid over. SkinSolid's queries, which pass over
// the primitives their boxes rule out, against plain scans of the primitives near each point.

#include "creatures.h"
#include "skin/edgetable.h"
#include "skin/facegrid.h"
#include "skin/meshchecks.h"
#include "skin/neighbourlists.h"
#include "skin/pointindex.h"
#include "skin/solid.h"
#include "skin/trianglepoint.h"
#include "skin/vertexedgemap.h"

#include <QtTest>

#include <algorithm>
#include <map>
#include <random>

using namespace nereid;
using Vec = Eigen::Vector3d;

class TestSkinIndexes : public QObject
{
    Q_OBJECT

private slots:
    void edgeMaps_data();
    void edgeMaps();
    void pointQueries_data();
    void pointQueries();
    void neighbourLists_data();
    void neighbourLists();
    void faceGrid_data();
    void faceGrid();
    void faceGridRebuilt();
    void solidQueries_data();
    void solidQueries();
};

void TestSkinIndexes::edgeMaps_data()
{
    QTest::addColumn<int>("seed");
    QTest::addColumn<int>("vertices"); // at construction; edges also use up to twice as many
    QTest::addColumn<int>("operations");
    // Few vertices: many edges per vertex, far beyond a block; many: mostly inline.
    QTest::newRow("crowded") << 1 << 4 << 4000;
    QTest::newRow("dense") << 2 << 30 << 20000;
    QTest::newRow("sparse") << 3 << 2000 << 20000;
    QTest::newRow("mixed") << 4 << 200 << 50000;
}

void TestSkinIndexes::edgeMaps()
{
    QFETCH(int, seed);
    QFETCH(int, vertices);
    QFETCH(int, operations);
    std::mt19937 rng{std::uint32_t(seed)};
    std::uniform_int_distribution<int> vertex(0, 2 * vertices - 1);
    std::uniform_int_distribution<int> op(0, 9);
    std::map<std::pair<int, int>, int> reference;
    VertexEdgeMap<3> small{std::size_t(vertices)};
    VertexEdgeMap<7> wide{std::size_t(vertices)};
    EdgeTable table(4);
    for (int i = 0; i < operations; ++i) {
        const int a = vertex(rng), b = vertex(rng);
        const int kind = op(rng);
        if (kind < 5) { // insert
            const bool fresh = reference.emplace(std::pair(a, b), i).second;
            QCOMPARE(small.insert(a, b, i), fresh);
            QCOMPARE(wide.insert(a, b, i), fresh);
            QCOMPARE(table.insert(EdgeTable::key(a, b), i), fresh);
        } else if (kind < 8) { // erase
            const bool present = reference.erase(std::pair(a, b)) > 0;
            QCOMPARE(small.erase(a, b), present);
            QCOMPARE(wide.erase(a, b), present);
            QCOMPARE(table.erase(EdgeTable::key(a, b)), present);
        } else { // look up, also in the other direction
            for (const auto &[x, y] : {std::pair(a, b), std::pair(b, a)}) {
                const auto it = reference.find(std::pair(x, y));
                const int expected = it == reference.end() ? -1 : it->second;
                const int *s = small.find(x, y);
                const int *w = wide.find(x, y);
                const int *t = table.find(EdgeTable::key(x, y));
                QCOMPARE(s ? *s : -1, expected);
                QCOMPARE(w ? *w : -1, expected);
                QCOMPARE(t ? *t : -1, expected);
                QCOMPARE(small.contains(x, y), expected >= 0);
            }
        }
        QCOMPARE(small.size(), reference.size());
        QCOMPARE(wide.size(), reference.size());
        QCOMPARE(table.size(), reference.size());
    }
    // Everything left is still found with its value.
    for (const auto &[edge, value] : reference) {
        QVERIFY(small.find(edge.first, edge.second));
        QCOMPARE(*small.find(edge.first, edge.second), value);
        QCOMPARE(*wide.find(edge.first, edge.second), value);
    }
}

void TestSkinIndexes::pointQueries_data()
{
    QTest::addColumn<int>("seed");
    QTest::addColumn<int>("indexed");
    QTest::addColumn<int>("appended");
    QTest::addColumn<bool>("repeated"); // the appended points repeat indexed ones
    QTest::newRow("tree only") << 11 << 3000 << 0 << false;
    QTest::newRow("a few appended") << 12 << 3000 << 7 << false;
    QTest::newRow("many appended") << 13 << 500 << 400 << false;
    QTest::newRow("tiny tree") << 14 << 3 << 50 << false;
    QTest::newRow("duplicates") << 15 << 200 << 200 << true;
}

void TestSkinIndexes::pointQueries()
{
    QFETCH(int, seed);
    QFETCH(int, indexed);
    QFETCH(int, appended);
    QFETCH(bool, repeated);
    std::mt19937 rng{std::uint32_t(seed)};
    std::uniform_real_distribution<double> coordinate(-1, 1);
    const auto randomPoint
        = [&] { return Vec(coordinate(rng), coordinate(rng), 0.2 * coordinate(rng)); };
    std::vector<Vec> points;
    for (int i = 0; i < indexed; ++i)
        points.push_back(randomPoint());
    const PointIndex index(points);
    for (int i = 0; i < appended; ++i)
        points.push_back(repeated ? points[size_t(i) % size_t(indexed)] : randomPoint());

    std::vector<std::pair<std::uint32_t, double>> found;
    for (int query = 0; query < 200; ++query) {
        const Vec q = randomPoint();
        const double radius = 0.02 + 0.3 * std::abs(coordinate(rng));
        index.radius(q, radius, found);
        std::vector<std::uint32_t> got;
        for (const auto &[i, d2] : found) {
            QCOMPARE(d2, (points[i] - q).squaredNorm());
            got.push_back(i);
        }
        std::sort(got.begin(), got.end());
        std::vector<std::uint32_t> expected;
        for (std::size_t i = 0; i < points.size(); ++i)
            if ((points[i] - q).squaredNorm() < radius * radius)
                expected.push_back(std::uint32_t(i));
        QCOMPARE(got, expected);

        for (const std::size_t k : {std::size_t(1), std::size_t(6), std::size_t(40)}) {
            std::vector<std::uint32_t> ids(k);
            std::vector<double> d2(k);
            const std::size_t n = index.nearest(q, k, ids.data(), d2.data());
            std::vector<double> all;
            for (const Vec &p : points)
                all.push_back((p - q).squaredNorm());
            std::sort(all.begin(), all.end());
            QCOMPARE(n, std::min(k, points.size()));
            for (std::size_t j = 0; j < n; ++j) {
                QCOMPARE(d2[j], (points[ids[j]] - q).squaredNorm());
                QCOMPARE(d2[j], all[j]); // the j-th nearest distance, nearest first
            }
        }
    }
}

void TestSkinIndexes::neighbourLists_data()
{
    QTest::addColumn<int>("seed");
    QTest::addColumn<int>("count");
    QTest::addColumn<double>("radiusSpread"); // largest radius over smallest
    QTest::addColumn<bool>("repeated");       // the second half repeats the first
    QTest::addColumn<int>("silentEvery");     // every n-th point asks nothing (radius 0); 0: none
    QTest::newRow("even radii") << 21 << 2000 << 1.0 << false << 0;
    QTest::newRow("radii over twenty times") << 22 << 3000 << 20.0 << false << 0;
    QTest::newRow("radii over a thousand times") << 23 << 1500 << 1000.0 << false << 0;
    QTest::newRow("duplicates") << 24 << 600 << 5.0 << true << 0;
    QTest::newRow("most ask nothing") << 27 << 2000 << 20.0 << false << 3;
    QTest::newRow("two points") << 25 << 2 << 3.0 << false << 0;
    QTest::newRow("one point") << 26 << 1 << 1.0 << false << 0;
}

void TestSkinIndexes::neighbourLists()
{
    QFETCH(int, seed);
    QFETCH(int, count);
    QFETCH(double, radiusSpread);
    QFETCH(bool, repeated);
    QFETCH(int, silentEvery);
    std::mt19937 rng{std::uint32_t(seed)};
    std::uniform_real_distribution<double> unit(0, 1);
    // Points near a sphere, as the skin's samples are, with radii that grow along x.
    std::vector<Vec> points;
    std::vector<double> radius;
    for (int i = 0; i < count; ++i) {
        Vec p = repeated && i >= count / 2
                    ? points[size_t(i - count / 2)]
                    : Vec(unit(rng) - 0.5, unit(rng) - 0.5, unit(rng) - 0.5).normalized()
                          * (1 + 0.02 * unit(rng));
        points.push_back(p);
        // About ten neighbours at x = -1 (the points' spacing is sqrt(4 pi / count)).
        const bool silent = silentEvery > 0 && i % silentEvery != 0;
        radius.push_back(
            silent ? 0 : 2 * std::sqrt(12.6 / count) * std::pow(radiusSpread, 0.5 * (p.x() + 1)));
    }
    const NeighbourLists lists = neighboursWithin(points, radius);
    QCOMPARE(lists.start.size(), points.size() + 1);
    QCOMPARE(lists.list.size(), lists.start.back());
    std::size_t total = 0;
    for (std::size_t i = 0; i < points.size(); ++i) {
        std::vector<int> got(lists.list.begin() + long(lists.start[i]),
                             lists.list.begin() + long(lists.start[i + 1]));
        std::sort(got.begin(), got.end());
        std::vector<int> expected;
        for (std::size_t j = 0; j < points.size(); ++j)
            if (j != i && (points[j] - points[i]).squaredNorm() < radius[i] * radius[i])
                expected.push_back(int(j));
        QCOMPARE(got, expected);
        total += got.size();
    }
    // The workload has neighbours to find (the comparison above is not between empty lists).
    if (count > 100)
        QVERIFY(total > std::size_t(count) / std::size_t(std::max(1, silentEvery)));
}

namespace {

// Every face's crossings (or every stride-th face's) through the grid against a test of every
// pair; returns how many there are (0 and a failure recorded if they differ).
int crossingsMatch(FaceGrid &grid,
                   const std::vector<Vec> &points,
                   const std::vector<SkinFace> &soup,
                   size_t stride = 1)
{
    int crossings = 0;
    for (size_t f = 0; f < soup.size(); f += stride) {
        std::vector<int> got;
        grid.crossingFaces(int(f), got);
        std::sort(got.begin(), got.end());
        std::vector<int> expected;
        for (size_t g = 0; g < soup.size(); ++g)
            if (g != f && trianglesIntersect(points, soup[f], soup[g]))
                expected.push_back(int(g));
        if (got != expected || grid.crosses(int(f)) != !expected.empty()) {
            QTest::qFail(qPrintable(QStringLiteral("face %1: %2 crossings found, %3 expected")
                                        .arg(f)
                                        .arg(got.size())
                                        .arg(expected.size())),
                         __FILE__,
                         __LINE__);
            return 0;
        }
        crossings += int(expected.size());
    }
    return crossings;
}

} // namespace

void TestSkinIndexes::faceGrid_data()
{
    QTest::addColumn<int>("seed");
    QTest::addColumn<int>("faces");
    QTest::addColumn<double>("moveOff"); // how far moved corners go off the box (box sizes)
    QTest::newRow("in place") << 31 << 400 << 0.0;
    QTest::newRow("corners moved inside") << 32 << 400 << 0.0;
    QTest::newRow("corners moved off the box") << 33 << 400 << 0.5;
    QTest::newRow("corners moved far off") << 34 << 300 << 20.0;
}

void TestSkinIndexes::faceGrid()
{
    QFETCH(int, seed);
    QFETCH(int, faces);
    QFETCH(double, moveOff);
    std::mt19937 rng{std::uint32_t(seed)};
    std::uniform_real_distribution<double> unit(0, 1);
    // A soup of small triangles in the unit box: many of them cross.
    std::vector<Vec> points;
    std::vector<SkinFace> soup;
    for (int f = 0; f < faces; ++f) {
        const Vec c(unit(rng), unit(rng), unit(rng));
        const int first = int(points.size());
        for (int k = 0; k < 3; ++k)
            points.push_back(c + 0.08 * Vec(unit(rng) - 0.5, unit(rng) - 0.5, unit(rng) - 0.5));
        soup.push_back({first, first + 1, first + 2});
    }
    const double cell = FaceGrid::typicalCell(points, soup);
    FaceGrid grid(points, soup, cell);
    // Move the corners of every tenth face (inside the box, or off it by moveOff), and list
    // those faces again, as the editing passes do.
    if (QByteArray(QTest::currentDataTag()) != "in place") {
        for (size_t f = 0; f < soup.size(); f += 10) {
            const Vec shift = Vec(unit(rng) - 0.5, unit(rng) - 0.5, unit(rng) - 0.5) * 0.3
                              + Vec::Constant(moveOff) * (unit(rng) < 0.5 ? -1 : 1);
            for (int v : soup[f])
                points[size_t(v)] += shift;
            grid.insert(int(f));
        }
    }
    QVERIFY(crossingsMatch(grid, points, soup) > 0); // the soup has crossings to find

    // A face within a cell of x (facing the same way) is among those nearestFace() looks at.
    int nearFound = 0;
    for (int query = 0; query < 300; ++query) {
        const size_t f = size_t(query) % soup.size();
        const Vec x = points[size_t(soup[f][0])]
                      + 0.5 * cell * Vec(unit(rng) - 0.5, unit(rng) - 0.5, unit(rng) - 0.5);
        const Vec normal = faceNormal(points, soup[f]);
        double best = std::numeric_limits<double>::max();
        for (const SkinFace &t : soup) {
            const Vec &a = points[size_t(t[0])], &b = points[size_t(t[1])],
                      &c = points[size_t(t[2])];
            if ((b - a).cross(c - a).dot(normal) > 0)
                best = std::min(best, (nearestOnTriangle(x, a, b, c) - x).norm());
        }
        double distance = 0;
        const int nearest = grid.nearestFace(x, normal, &distance);
        if (best < 0.9 * cell) {
            QVERIFY(nearest >= 0);
            QCOMPARE(distance, best);
            ++nearFound;
        }
    }
    QVERIFY(nearFound > 100);
}

// A grid listed for large faces, then given thousands of small ones in one corner (as a
// refinement grading a mesh towards small balls does) and edits of the large ones: it builds
// itself again with a cell for the small faces, and still finds every crossing.
void TestSkinIndexes::faceGridRebuilt()
{
    std::mt19937 rng{41};
    std::uniform_real_distribution<double> unit(0, 1);
    std::vector<Vec> points;
    std::vector<SkinFace> soup;
    const auto addFace = [&](const Vec &c, double size) {
        const int first = int(points.size());
        for (int k = 0; k < 3; ++k)
            points.push_back(c + size * Vec(unit(rng) - 0.5, unit(rng) - 0.5, unit(rng) - 0.5));
        soup.push_back({first, first + 1, first + 2});
    };
    constexpr int large = 40;
    for (int f = 0; f < large; ++f)
        addFace(Vec(unit(rng), unit(rng), unit(rng)), 0.3);
    FaceGrid grid(points, soup, FaceGrid::typicalCell(points, soup));
    const double first = grid.cell();
    for (int f = 0; f < 6000; ++f) {
        addFace(Vec(0.05, 0.05, 0.05) + 0.1 * Vec(unit(rng), unit(rng), unit(rng)), 0.01);
        grid.insert(int(soup.size()) - 1);
    }
    for (size_t f = 0; f < large; f += 3) {
        for (int v : soup[f])
            points[size_t(v)] += 0.05 * Vec(unit(rng) - 0.5, unit(rng) - 0.5, unit(rng) - 0.5);
        grid.insert(int(f));
    }
    QVERIFY2(grid.cell() < 0.5 * first,
             qPrintable(QStringLiteral("cell %1, first %2").arg(grid.cell()).arg(first)));
    QVERIFY(crossingsMatch(grid, points, soup, 13) > 0);
}

QTEST_GUILESS_MAIN(TestSkinIndexes)
void TestSkinIndexes::solidQueries_data()
{
    QTest::addColumn<int>("seed");
    QTest::addColumn<int>("shape");
    QTest::addColumn<int>("balls");
    QTest::addColumn<bool>("independent"); // radii 0.1 to 2 whatever the parents'
    QTest::addColumn<double>("alpha");
    QTest::newRow("chain") << 21 << int(testing::CreatureShape::Chain) << 12 << false << 0.85;
    QTest::newRow("tree, independent radii")
        << 22 << int(testing::CreatureShape::Tree) << 30 << true << 0.8;
    QTest::newRow("triplets, independent radii")
        << 23 << int(testing::CreatureShape::Triplets) << 20 << true << 0.9;
    QTest::newRow("quadruplets") << 24 << int(testing::CreatureShape::Quadruplets) << 16 << false
                                 << 1.0;
    QTest::newRow("60 balls, small alpha")
        << 7 << int(testing::CreatureShape::Quadruplets) << 60 << true << 0.5;
}

void TestSkinIndexes::solidQueries()
{
    QFETCH(int, seed);
    QFETCH(int, shape);
    QFETCH(int, balls);
    QFETCH(bool, independent);
    QFETCH(double, alpha);
    const auto input = testing::evaluate(testing::randomCreature(
        std::uint64_t(seed),
        testing::CreatureShape(shape),
        balls,
        independent ? testing::RadiusSpread::Independent : testing::RadiusSpread::NearParent));
    QVERIFY(input);
    const SkinSolid solid(*input, alpha);
    std::mt19937 rng{std::uint32_t(seed)};
    std::uniform_real_distribution<double> uni(0, 1);
    std::normal_distribution<double> gauss;
    const auto direction = [&] {
        const Vec v(gauss(rng), gauss(rng), gauss(rng));
        return Vec(v.normalized());
    };
    // Points about the balls, inside and out, and points exactly on a ball where a cone of it
    // is tangent (the ball and the cone tie there).
    std::vector<Vec> points;
    for (int i = 0; i < 4000; ++i) {
        const SkinBall &b = solid.ball(int(uni(rng) * solid.ballCount()) % solid.ballCount());
        points.push_back(b.center + (0.2 + 1.6 * uni(rng)) * alpha * b.radius * direction());
    }
    for (int prim = solid.ballCount(); prim < solid.primitiveCount(); ++prim) {
        const Vec u = solid.coneAxis(prim);
        Vec w = direction();
        w = (w - w.dot(u) * u).normalized();
        points.push_back(solid.conePoint(prim, 0, w));
        points.push_back(solid.conePoint(prim, 1, w));
        points.push_back(solid.conePoint(prim, uni(rng), w));
    }
    int ruledOut = 0;
    for (const Vec &p : points) {
        // The plain scans, in forEachNear()'s order.
        std::vector<int> near;
        solid.forEachNear(p, [&](int prim) { near.push_back(prim); });
        double least = std::numeric_limits<double>::max(), nearest = least, radius = 0;
        int leastPrim = -1, nearestPrim = -1;
        for (int prim : near) {
            const double d = solid.primitiveDistance(prim, p);
            if (d < least) {
                least = d;
                leastPrim = prim;
            }
            if (std::abs(d) < nearest) {
                nearest = std::abs(d);
                nearestPrim = prim;
                radius = solid.primitiveRadius(prim);
            }
            for (const double bound : {-0.5, 0.0, 0.01, 0.2, 1.0})
                if (solid.isFartherThan(prim, p, bound)) {
                    QVERIFY2(d > bound, qPrintable(QStringLiteral("primitive %1").arg(prim)));
                    ++ruledOut;
                }
        }
        int prim = -2;
        QCOMPARE(solid.distance(p, &prim), least);
        QCOMPARE(prim, leastPrim);
        QCOMPARE(solid.localRadius(p), radius);
        double localRadius = -1;
        QCOMPARE(solid.distance(p, &localRadius), least);
        QCOMPARE(localRadius, radius);
        for (const int own : {leastPrim, nearestPrim}) {
            if (own < 0)
                continue;
            int cover = -1;
            double deepest = -1e-12 * solid.primitiveRadius(own);
            for (int q : near) {
                const double d = solid.primitiveDistance(q, p);
                if (q != own && d < deepest) {
                    deepest = d;
                    cover = q;
                }
            }
            QCOMPARE(solid.coveringPrimitive(p, own), cover);
        }
    }
    // The boxes did rule primitives out (the test would be empty otherwise).
    QVERIFY(ruledOut > int(points.size()));
}

#include "tst_skinindexes.moc"
