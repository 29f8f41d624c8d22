// The built-in creatures (resources/creatures): each loads, has a frame range, and no unlinked
// pair collides and no ball is unsatisfied at any whole frame of that range.
#include "model/collisions.h"
#include "model/documentio.h"
#include "model/kinematics.h"
#include "tests/support/builtincreatures.h"

#include <QTest>

#include <cmath>

using namespace nereid;

class TestExamples : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void reefIsComplete();
    void collisionFree_data();
    void collisionFree();
};

void TestExamples::reefIsComplete()
{
    QStringList names;
    for (const QString &path : test::builtInCreatures())
        names << QFileInfo(path).completeBaseName();
    for (const char *name : {"eel", "fish", "jellyfish", "manta", "octopus"})
        QVERIFY2(names.contains(QLatin1String(name)), name);
}

void TestExamples::collisionFree_data()
{
    QTest::addColumn<QString>("path");
    for (const QString &path : test::builtInCreatures())
        QTest::newRow(qPrintable(QFileInfo(path).fileName())) << path;
}

void TestExamples::collisionFree()
{
    QFETCH(QString, path);
    const LoadResult loaded = loadDocument(path);
    QVERIFY2(loaded.document, qPrintable(loaded.error));
    const DocumentData &data = *loaded.document;
    QVERIFY(data.lastFrame >= data.firstFrame);
    const BallGraph &graph = data.graph;
    QVERIFY(graph.size() > 10);
    Pose pose;
    for (double frame = std::ceil(data.firstFrame); frame <= data.lastFrame; frame += 1) {
        evaluatePoseInto(pose, graph, frame);
        for (int slot : graph.order())
            QVERIFY2(pose.satisfied[slot],
                     qPrintable(QStringLiteral("frame %1: ball %2 is unsatisfied")
                                    .arg(frame)
                                    .arg(graph.atSlot(slot).id)));
        const auto pairs = collidingPairs(graph, pose);
        QVERIFY2(pairs.empty(),
                 qPrintable(QStringLiteral("frame %1: balls %2 and %3 collide")
                                .arg(frame)
                                .arg(pairs.empty() ? -1 : pairs.front().first)
                                .arg(pairs.empty() ? -1 : pairs.front().second)));
    }
}

QTEST_GUILESS_MAIN(TestExamples)
#include "tst_examples.moc"
