// The skin worker: never blocks the caller, coalesces bursts, cancels stale builds, delivers
// generations in increasing order with the newest last, and shuts down cleanly.

#include "skin/skinscheduler.h"

#include "tests/skin/creatures.h"

#include <QElapsedTimer>
#include <QSignalSpy>
#include <QtTest>

using namespace nereid;

Q_DECLARE_METATYPE(std::shared_ptr<const nereid::SkinMesh>)

#if defined(__SANITIZE_THREAD__)
// QtTest's watchdog thread (started by QTest::qRun) synchronises inside the uninstrumented
// libQt6Core, which ThreadSanitizer cannot see; these reports involve no code of ours.
extern "C" const char *__tsan_default_suppressions()
{
    return "race:QWaitCondition::~QWaitCondition\nrace:QTest::qRun\n";
}
#endif

namespace {

// A chain whose tail bends by `step`, so every request is a different pose.
SkinInput bentChain(int step)
{
    SkinInput in;
    Eigen::Vector3d c(0, 0, 0);
    Eigen::Vector3d dir(1, 0, 0);
    double r = 0.8;
    in.balls.push_back({c, r});
    for (int i = 1; i < 8; ++i) {
        const double rr = r * 0.9;
        dir = (Eigen::AngleAxisd(0.02 * step, Eigen::Vector3d::UnitZ()) * dir).normalized();
        c += (r + rr) * dir;
        in.balls.push_back({c, rr});
        in.links.emplace_back(i - 1, i);
        r = rr;
    }
    return in;
}

} // namespace

class TestSkinScheduler : public QObject
{
    Q_OBJECT

private slots:
    void singleRequest();
    void burstDeliversNewestLast();
    void provisionalBeforeFinal();
    void requestNeverBlocks();
    void destroyWhileBusy();
};

void TestSkinScheduler::singleRequest()
{
    SkinScheduler scheduler;
    QSignalSpy spy(&scheduler, &SkinScheduler::meshReady);
    const quint64 g = scheduler.request(bentChain(0));
    QVERIFY(spy.wait(20000));
    QCOMPARE(spy.count(), 1);
    QCOMPARE(spy.at(0).at(1).value<quint64>(), g);
    const auto mesh = spy.at(0).at(0).value<std::shared_ptr<const SkinMesh>>();
    QVERIFY(mesh);
    QVERIFY(mesh->mesh.n_faces() > 100);
    QCOMPARE(scheduler.deliveredGeneration(), g);
}

void TestSkinScheduler::burstDeliversNewestLast()
{
    SkinScheduler scheduler;
    QSignalSpy spy(&scheduler, &SkinScheduler::meshReady);
    quint64 last = 0;
    for (int round = 0; round < 3; ++round) {
        // A burst of 30 edits, as a drag would make, with a little event processing between.
        for (int i = 0; i < 30; ++i) {
            last = scheduler.request(testing::octopus(10, 0.2 + 0.005 * (i + 30 * round)));
            if (i % 10 == 0)
                QCoreApplication::processEvents();
        }
        QTRY_COMPARE_WITH_TIMEOUT(scheduler.deliveredGeneration(), last, 60000);
    }
    QVERIFY(spy.count() >= 3);
    quint64 previous = 0;
    for (const auto &args : spy) {
        const quint64 g = args.at(1).value<quint64>();
        QVERIFY(g > previous); // increasing; stale ones were dropped
        previous = g;
        QVERIFY(args.at(0).value<std::shared_ptr<const SkinMesh>>() != nullptr);
    }
    QCOMPARE(previous, last);
    // Coalescing: far fewer builds than requests were delivered.
    QVERIFY(spy.count() < 90);
    QVERIFY(scheduler.cancelledCount() > 0);
    qInfo("90 requests, %lld delivered, %d cancelled or superseded",
          qlonglong(spy.count()),
          scheduler.cancelledCount());
}

// A pose whose first verified mesh misses the distance bound shows that mesh at once, then the
// closer one; never the other way round.
void TestSkinScheduler::provisionalBeforeFinal()
{
    // Independent radii, seed 7: its build needs two more passes for the bound.
    const auto in = testing::evaluate(testing::randomCreature(
        1007, testing::CreatureShape(3), 11, testing::RadiusSpread::Independent));
    QVERIFY(in);
    SkinScheduler scheduler;
    // What arrived, in order: generation, and whether provisional.
    std::vector<std::pair<quint64, bool>> arrivals;
    std::vector<std::shared_ptr<const SkinMesh>> meshes;
    const auto note = [&](std::shared_ptr<const SkinMesh> mesh, quint64 generation) {
        arrivals.emplace_back(generation, mesh->provisional);
        meshes.push_back(std::move(mesh));
    };
    connect(&scheduler, &SkinScheduler::meshReady, this, note);
    connect(&scheduler, &SkinScheduler::provisionalMeshReady, this, note);
    const quint64 g = scheduler.request(*in);
    QTRY_COMPARE_WITH_TIMEOUT(scheduler.deliveredGeneration(), g, 60000);
    QVERIFY(arrivals.size() >= 2);
    for (size_t i = 0; i < arrivals.size(); ++i) {
        QCOMPARE(arrivals[i].first, g);
        QCOMPARE(arrivals[i].second, i + 1 < arrivals.size()); // only the last one is final
        QVERIFY(meshes[i]->watertight);
        QVERIFY(meshes[i]->mesh.n_faces() > 100);
        if (i > 0)
            QVERIFY(boundsMiss(meshes[i]->standOff, meshes[i]->minAngle)
                    <= boundsMiss(meshes[i - 1]->standOff, meshes[i - 1]->minAngle));
    }
    QVERIFY(meshes.front()->ms < meshes.back()->ms); // out before the build ended
    // Nothing of that pose comes after its final mesh.
    const size_t arrived = arrivals.size();
    scheduler.waitForIdle();
    QCoreApplication::processEvents();
    QCOMPARE(arrivals.size(), arrived);
}

void TestSkinScheduler::requestNeverBlocks()
{
    SkinScheduler scheduler;
    QElapsedTimer timer;
    double worst = 0;
    for (int i = 0; i < 50; ++i) {
        SkinInput in = testing::octopus(12, 0.25 + 0.001 * i);
        timer.start();
        scheduler.request(std::move(in));
        worst = std::max(worst, timer.nsecsElapsed() / 1e6);
    }
    qInfo("worst request() %.3f ms while a build runs", worst);
    QVERIFY(worst < 20); // a copy and a lock, never a build
    scheduler.waitForIdle();
}

void TestSkinScheduler::destroyWhileBusy()
{
    for (int i = 0; i < 5; ++i) {
        auto scheduler = std::make_unique<SkinScheduler>();
        QSignalSpy spy(scheduler.get(), &SkinScheduler::meshReady);
        scheduler->request(testing::octopus());
        QTest::qWait(5 * i);
        scheduler.reset(); // cancels and joins the worker
        QCoreApplication::processEvents();
    }
}

QTEST_GUILESS_MAIN(TestSkinScheduler)
#include "tst_skinscheduler.moc"
