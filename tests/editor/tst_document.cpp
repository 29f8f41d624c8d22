#include "model/commands/applygraphchange.h"
#include "model/commands/keyedits.h"
#include "model/document.h"
#include "model/documentio.h"
#include "tests/support/randomcreature.h"

#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>

#include <random>

using namespace nereid;

namespace {

DocumentData creatureData(std::uint32_t seed, int balls)
{
    DocumentData data;
    data.name = QStringLiteral("random");
    data.graph = test::randomCreature(seed, balls);
    return data;
}

/// One random edit of any kind on a random ball (may be refused or a no-op).
EditResult randomEdit(const Document &document, std::mt19937 &rng, QString *text)
{
    const BallGraph &graph = document.graph();
    const std::vector<int> &order = graph.order();
    std::uniform_int_distribution<int> pick(0, static_cast<int>(order.size()) - 1);
    const int id = order.empty() ? 0 : graph.atSlot(order[pick(rng)]).id;
    const Scene &scene = document.scene();
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    switch (std::uniform_int_distribution<int>(0, 11)(rng)) {
    case 0:
        *text = QStringLiteral("add");
        return addBall(scene, id);
    case 1:
        *text = QStringLiteral("insert");
        return insertBall(scene, id);
    case 2:
        *text = QStringLiteral("delete");
        return order.size() > 2 ? deleteBall(scene, id) : EditResult();
    case 3:
        *text = QStringLiteral("triplet");
        return makeTriplet(scene, id);
    case 4:
        *text = QStringLiteral("quadruplet");
        return makeQuadruplet(scene, id);
    case 5:
        *text = QStringLiteral("smooth");
        return scaleAngles(scene, id, kSmoothFactor);
    case 6:
        *text = QStringLiteral("unsmooth");
        return scaleAngles(scene, std::nullopt, 1 / kSmoothFactor);
    case 7: {
        *text = QStringLiteral("radius");
        const Ball *ball = graph.find(id);
        return setDof(scene,
                      id,
                      Dof::Radius,
                      ball->radius.evaluate(0) * (1 + 0.2 * unit(rng)),
                      unit(rng) > 0);
    }
    case 8: {
        *text = QStringLiteral("move");
        const Eigen::Vector3d target = document.pose().centers[graph.slotOf(id)]
                                       + Eigen::Vector3d(unit(rng), unit(rng), unit(rng));
        return moveTowardPoint(scene, id, target, unit(rng) > 0);
    }
    case 9: {
        *text = QStringLiteral("reparent");
        const int other = graph.atSlot(order[pick(rng)]).id;
        return reparentBall(scene, id, other);
    }
    case 10:
        *text = QStringLiteral("rename");
        return renameBall(scene, id, QStringLiteral("b%1").arg(rng() % 100));
    default:
        *text = QStringLiteral("key");
        return toggleKey(scene, id, Dof::Radius);
    }
}

} // namespace

/// Document, undo commands and merging.
class TestDocument : public QObject
{
    Q_OBJECT

private slots:
    void everyCommandRoundTrips_data();
    void everyCommandRoundTrips();
    void dragMergesIntoOneStep();
    void mergeBackToStartIsObsolete();
    void refusedEditPushesNothing();
    void composeReplacementsKeepsFirstBefore();
    void loadErrorKeepsDocument();
    void saveTracksCleanState();
    void randomCommandsUndoRedo_data();
    void randomCommandsUndoRedo();
};

void TestDocument::everyCommandRoundTrips_data()
{
    QTest::addColumn<QString>("operation");
    for (const char *op : {"add",
                           "insert",
                           "delete",
                           "triplet",
                           "quadruplet",
                           "smooth",
                           "unsmooth",
                           "radius",
                           "theta",
                           "move",
                           "rename",
                           "reparent",
                           "key"})
        QTest::newRow(op) << QString::fromLatin1(op);
}

void TestDocument::everyCommandRoundTrips()
{
    QFETCH(QString, operation);
    Document document(creatureData(7, 40));
    const QByteArray initial = document.serialize();
    const Scene &scene = document.scene();
    int done = 0;
    // Try the edit on every ball until one is accepted, checking each round trip.
    for (int slot : std::vector<int>(document.graph().order())) {
        if (done >= 3)
            break;
        const Ball ball = document.graph().atSlot(slot);
        const int id = ball.id;
        EditResult edit;
        if (operation == u"add")
            edit = addBall(scene, id);
        else if (operation == u"insert")
            edit = insertBall(scene, id);
        else if (operation == u"delete")
            edit = deleteBall(scene, id);
        else if (operation == u"triplet")
            edit = makeTriplet(scene, id);
        else if (operation == u"quadruplet")
            edit = makeQuadruplet(scene, id);
        else if (operation == u"smooth")
            edit = scaleAngles(scene, id, kSmoothFactor);
        else if (operation == u"unsmooth")
            edit = scaleAngles(scene, id, 1 / kSmoothFactor);
        else if (operation == u"radius")
            edit = setDof(scene, id, Dof::Radius, ball.radius.evaluate(0) * 0.9, false);
        else if (operation == u"theta")
            edit = setDof(scene, id, Dof::Theta1, 5, true);
        else if (operation == u"move")
            edit = moveTowardPoint(
                scene, id, document.pose().centers[slot] + Eigen::Vector3d(0.1, 0.2, 0), false);
        else if (operation == u"rename")
            edit = renameBall(scene, id, QStringLiteral("renamed"));
        else if (operation == u"reparent")
            edit = reparentBall(scene, id, document.graph().atSlot(document.graph().order()[0]).id);
        else
            edit = toggleKey(scene, id, Dof::Radius);
        if (edit.isRefused() || edit.change.isEmpty())
            continue;
        const QByteArray before = document.serialize();
        const int count = document.undoStack()->count();
        if (document.perform(edit, operation))
            continue;
        QCOMPARE(document.undoStack()->count(), count + 1);
        const QByteArray after = document.serialize();
        QVERIFY(after != before);
        document.undoStack()->undo();
        QCOMPARE(document.serialize(), before);
        document.undoStack()->redo();
        QCOMPARE(document.serialize(), after);
        ++done;
    }
    QVERIFY2(done > 0, "no ball accepted the edit");
    while (document.undoStack()->canUndo())
        document.undoStack()->undo();
    QCOMPARE(document.serialize(), initial);
}

void TestDocument::dragMergesIntoOneStep()
{
    Document document(creatureData(3, 20));
    Scene &probe = const_cast<Scene &>(document.scene());
    const BallGraph &graph = document.graph();
    const QByteArray before = document.serialize();
    const auto stepOf = [&](int id) {
        const int slot = graph.slotOf(id);
        const Eigen::Vector3d target
            = document.pose().centers[slot] + 0.02 * document.pose().axes[slot].col(1);
        return moveTowardPoint(document.scene(), id, target, false);
    };
    // A Ball1 that can move a little.
    int id = -1;
    for (int slot : graph.order()) {
        const Ball &ball = graph.atSlot(slot);
        if (ball.kind() == BallKind::Ball1 && !probe.tryApply(stepOf(ball.id).change)) {
            id = ball.id;
            break;
        }
    }
    QVERIFY(id >= 0);
    document.reset(creatureData(3, 20));
    // An earlier, unrelated step with the same merge key must not absorb the drag's first step.
    QVERIFY(!document.perform(renameBall(document.scene(), id, QStringLiteral("x")), {}, 1));
    const int count = document.undoStack()->count();
    int accepted = 0;
    for (int step = 0; step < 5; ++step)
        if (!document.perform(stepOf(id), QStringLiteral("drag"), 2))
            ++accepted;
    QVERIFY(accepted > 1);
    QCOMPARE(document.undoStack()->count(), count + 1);
    document.undoStack()->undo();
    document.undoStack()->undo();
    QCOMPARE(document.serialize(), before);
}

void TestDocument::mergeBackToStartIsObsolete()
{
    Document document(creatureData(5, 10));
    const int id = document.graph().atSlot(document.graph().order()[1]).id;
    const double r = document.graph().find(id)->radius.evaluate(0);
    QVERIFY(!document.perform(setDof(document.scene(), id, Dof::Radius, r * 0.9, false), {}, 4));
    QCOMPARE(document.undoStack()->count(), 1);
    QVERIFY(!document.perform(setDof(document.scene(), id, Dof::Radius, r, false), {}, 4));
    QCOMPARE(document.undoStack()->count(), 0);
}

void TestDocument::refusedEditPushesNothing()
{
    Document document(creatureData(5, 10));
    QSignalSpy refused(&document, &Document::editRefused);
    const QByteArray before = document.serialize();
    // A root has no grandparent: triplet is refused.
    const int root = document.graph().atSlot(document.graph().order()[0]).id;
    QVERIFY(document.perform(makeTriplet(document.scene(), root), QStringLiteral("t")));
    QCOMPARE(refused.count(), 1);
    QCOMPARE(document.undoStack()->count(), 0);
    QCOMPARE(document.serialize(), before);
}

void TestDocument::composeReplacementsKeepsFirstBefore()
{
    Ball a;
    a.id = 1;
    Ball b = a;
    b.radius = Channel(2);
    Ball c = a;
    c.radius = Channel(3);
    GraphChange first, second, other;
    first.replace(a, b);
    second.replace(b, c);
    other.replace(c, a);
    other.balls.front().id = 2;
    const auto composed = composeReplacements(first, second);
    QVERIFY(composed);
    QCOMPARE(composed->balls.size(), std::size_t(1));
    QVERIFY(*composed->balls.front().before == a);
    QVERIFY(*composed->balls.front().after == c);
    QVERIFY(!composeReplacements(first, other));
    QVERIFY(!isNoOpChange(*composed));
    QVERIFY(isNoOpChange(*composeReplacements(first, first.inverted())));
}

void TestDocument::loadErrorKeepsDocument()
{
    QTemporaryDir dir;
    const QString bad = dir.filePath(QStringLiteral("bad.nereid"));
    QFile file(bad);
    QVERIFY(file.open(QIODevice::WriteOnly));
    file.write("{\"format\": \"nereid\", \"version\": 1, \"balls\": [{\"id\": 0}]}");
    file.close();
    Document document(creatureData(5, 10));
    const QByteArray before = document.serialize();
    QString error;
    QVERIFY(!document.load(bad, &error));
    QVERIFY(!error.isEmpty());
    QCOMPARE(document.serialize(), before);
    QVERIFY(document.load(QFINDTESTDATA("../data/spec-example.nereid"), &error));
    QCOMPARE(document.graph().size(), 4);
}

void TestDocument::saveTracksCleanState()
{
    QTemporaryDir dir;
    Document document(creatureData(5, 10));
    QSignalSpy modified(&document, &Document::modifiedChanged);
    const int id = document.graph().atSlot(document.graph().order()[0]).id;
    QVERIFY(!document.perform(renameBall(document.scene(), id, QStringLiteral("n")), {}));
    QVERIFY(document.isModified());
    QString error;
    const QString path = dir.filePath(QStringLiteral("a.nereid"));
    QVERIFY2(document.saveAs(path, &error), qPrintable(error));
    QVERIFY(!document.isModified());
    QCOMPARE(document.filePath(), path);
    QVERIFY(modified.count() >= 2);
    Document reloaded;
    QVERIFY(reloaded.load(path, &error));
    QCOMPARE(reloaded.serialize(), document.serialize());
}

void TestDocument::randomCommandsUndoRedo_data()
{
    QTest::addColumn<uint>("seed");
    for (uint seed : {1u, 2u, 3u})
        QTest::newRow(qPrintable(QStringLiteral("seed %1").arg(seed))) << seed;
}

void TestDocument::randomCommandsUndoRedo()
{
    QFETCH(uint, seed);
    Document document(creatureData(seed, 60));
    const QByteArray initial = document.serialize();
    std::mt19937 rng(seed);
    int refused = 0;
    for (int i = 0; i < 500; ++i) {
        QString text;
        const EditResult edit = randomEdit(document, rng, &text);
        // Some drags with a merge key, as the viewport makes them.
        const int mergeId = (text == u"move" && rng() % 2) ? 9 : -1;
        if (document.perform(edit, text, mergeId))
            ++refused;
        if (i % 50 == 0)
            document.setFrame(static_cast<double>(rng() % 48));
    }
    QVERIFY(refused > 0);
    QVERIFY(document.undoStack()->count() > 50);
    const QByteArray final = document.serialize();
    while (document.undoStack()->canUndo())
        document.undoStack()->undo();
    QCOMPARE(document.serialize(), initial);
    while (document.undoStack()->canRedo())
        document.undoStack()->redo();
    QCOMPARE(document.serialize(), final);
}

QTEST_GUILESS_MAIN(TestDocument)
#include "tst_document.moc"
