// The collision rule of spec section 5 and the grid index, against brute force.
#include "model/collisions.h"
#include "model/kinematics.h"
#include "tests/support/randomcreature.h"

#include <QTest>

#include <random>

using namespace nereid;

class TestCollisions : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void rule_data();
    void rule();
    void indexMatchesBruteForce_data();
    void indexMatchesBruteForce();
    void indexUpdates();
};

void TestCollisions::rule_data()
{
    QTest::addColumn<double>("distance");
    QTest::addColumn<double>("r1");
    QTest::addColumn<double>("r2");
    QTest::addColumn<bool>("collide");
    // ε = 1e-4 · min(r): touching (and a hair closer) is not a collision.
    QTest::newRow("apart") << 3.0 << 1.0 << 1.0 << false;
    QTest::newRow("touching") << 2.0 << 1.0 << 1.0 << false;
    QTest::newRow("within epsilon") << 2.0 - 0.5e-4 << 1.0 << 1.0 << false;
    QTest::newRow("just past epsilon") << 2.0 - 1.5e-4 << 1.0 << 1.0 << true;
    QTest::newRow("epsilon of the smaller") << 1.1 - 0.5e-5 << 1.0 << 0.1 << false;
    QTest::newRow("past epsilon of the smaller") << 1.1 - 2e-5 << 1.0 << 0.1 << true;
    QTest::newRow("inside") << 0.0 << 1.0 << 0.5 << true;
}

void TestCollisions::rule()
{
    QFETCH(double, distance);
    QFETCH(double, r1);
    QFETCH(double, r2);
    QFETCH(bool, collide);
    QCOMPARE(spheresCollide({0, 0, 0}, r1, {distance, 0, 0}, r2), collide);
    QCOMPARE(spheresCollide({distance, 0, 0}, r2, {0, 0, 0}, r1), collide);
}

void TestCollisions::indexMatchesBruteForce_data()
{
    QTest::addColumn<quint32>("seed");
    for (quint32 seed = 1; seed <= 15; ++seed)
        QTest::newRow(qPrintable(QStringLiteral("seed %1").arg(seed))) << seed;
}

void TestCollisions::indexMatchesBruteForce()
{
    QFETCH(quint32, seed);
    const BallGraph graph = test::randomGraph(seed, {300, false, 0.05, 3.0});
    const Pose pose = evaluatePose(graph, 0);
    std::vector<std::pair<int, int>> expected;
    const std::vector<int> &order = graph.order();
    for (std::size_t i = 0; i < order.size(); ++i) {
        for (std::size_t j = i + 1; j < order.size(); ++j) {
            const int a = order[i], b = order[j];
            if (isLinkedPair(graph.atSlot(a), graph.atSlot(b)))
                continue;
            if (spheresCollide(pose.centers[a], pose.radii[a], pose.centers[b], pose.radii[b])) {
                const int ia = graph.atSlot(a).id, ib = graph.atSlot(b).id;
                expected.emplace_back(std::min(ia, ib), std::max(ia, ib));
            }
        }
    }
    std::sort(expected.begin(), expected.end());
    QVERIFY(!expected.empty()); // random graphs overlap: the comparison means something
    QCOMPARE(collidingPairs(graph, pose), expected);
}

void TestCollisions::indexUpdates()
{
    // Moving, removing and inserting balls keeps queries exact, including a ball far larger
    // than the cells.
    std::mt19937 random(4);
    std::uniform_real_distribution<double> coordinate(-20, 20);
    std::vector<Eigen::Vector3d> centers(200);
    std::vector<double> radii(200);
    for (std::size_t i = 0; i < centers.size(); ++i) {
        centers[i] = {coordinate(random), coordinate(random), coordinate(random)};
        radii[i] = 0.2 + (random() % 10) / 10.0;
    }
    CollisionIndex index;
    index.build(centers, radii);
    centers[7] = {0, 0, 0};
    radii[7] = 60; // covers everything
    index.update(7, centers[7], radii[7]);
    index.remove(9);
    for (int probe = 0; probe < 50; ++probe) {
        const Eigen::Vector3d c(coordinate(random), coordinate(random), coordinate(random));
        const double r = 0.5 + (random() % 30) / 10.0;
        std::vector<int> found;
        index.query(c, r, [&](int slot) { found.push_back(slot); });
        for (int slot = 0; slot < 200; ++slot) {
            if (slot == 9)
                continue;
            if (spheresCollide(c, r, centers[slot], radii[slot]))
                QVERIFY2(std::find(found.begin(), found.end(), slot) != found.end(),
                         qPrintable(QStringLiteral("query missed ball %1").arg(slot)));
        }
        QVERIFY(std::find(found.begin(), found.end(), 9) == found.end());
        // Each slot is reported once.
        std::sort(found.begin(), found.end());
        QVERIFY(std::adjacent_find(found.begin(), found.end()) == found.end());
    }
}

QTEST_GUILESS_MAIN(TestCollisions)
#include "tst_collisions.moc"
