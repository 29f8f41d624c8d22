#include "model/balltreemodel.h"
#include "model/commands/keyedits.h"
#include "model/document.h"
#include "tests/support/randomcreature.h"

#include <QAbstractItemModelTester>
#include <QMimeData>
#include <QSignalSpy>
#include <QTest>

#include <random>

using namespace nereid;

/// BallTreeModel: structure, editing, drag and drop, checked by QAbstractItemModelTester.
class TestBallTreeModel : public QObject
{
    Q_OBJECT

private slots:
    void forestMatchesGraph();
    void setDataPushesCommands();
    void dropReparents();
    void randomEditsKeepModelValid_data();
    void randomEditsKeepModelValid();
    void persistentIndexesSurviveEdits_data();
    void persistentIndexesSurviveEdits();
    void renameAndRadiusEmitDataChanged();
};

namespace {

DocumentData creature(std::uint32_t seed, int balls)
{
    DocumentData data;
    data.graph = test::randomCreature(seed, balls);
    return data;
}

/// Checks every ball's index and parent against the graph.
void checkForest(const BallTreeModel &model, const BallGraph &graph)
{
    int total = 0;
    std::vector<QModelIndex> stack{QModelIndex()};
    while (!stack.empty()) {
        const QModelIndex parent = stack.back();
        stack.pop_back();
        const int parentId = BallTreeModel::ballId(parent);
        const int rows = model.rowCount(parent);
        if (parent.isValid())
            QCOMPARE(rows, static_cast<int>(graph.children(parentId).size()));
        for (int row = 0; row < rows; ++row) {
            const QModelIndex child = model.index(row, 0, parent);
            const Ball *ball = graph.find(BallTreeModel::ballId(child));
            QVERIFY(ball);
            QCOMPARE(ball->primaryParent(), parentId);
            QCOMPARE(model.indexOfBall(ball->id), child);
            ++total;
            stack.push_back(child);
        }
    }
    QCOMPARE(total, graph.size());
}

} // namespace

void TestBallTreeModel::forestMatchesGraph()
{
    Document document(creature(11, 40));
    BallTreeModel model;
    QAbstractItemModelTester tester(&model, QAbstractItemModelTester::FailureReportingMode::QtTest);
    model.setDocument(&document);
    checkForest(model, document.graph());
    const QModelIndex root = model.index(0, BallTreeModel::KindColumn);
    QCOMPARE(root.data().toString(), QStringLiteral("Ball0"));
}

void TestBallTreeModel::setDataPushesCommands()
{
    Document document(creature(11, 20));
    BallTreeModel model;
    model.setDocument(&document);
    const QModelIndex root = model.index(0, BallTreeModel::NameColumn);
    QVERIFY(model.setData(root, QStringLiteral("body")));
    QCOMPARE(root.data().toString(), QStringLiteral("body"));
    QCOMPARE(document.undoStack()->count(), 1);
    const QModelIndex radius = root.siblingAtColumn(BallTreeModel::RadiusColumn);
    const double r = radius.data().toDouble();
    QVERIFY(model.setData(radius, r * 0.5));
    QCOMPARE(radius.data().toDouble(), r * 0.5);
    QVERIFY(!model.setData(radius, -1.0));
    QCOMPARE(document.undoStack()->count(), 2);
    document.undoStack()->undo();
    document.undoStack()->undo();
    QCOMPARE(root.data(Qt::EditRole).toString(), QString());
}

void TestBallTreeModel::dropReparents()
{
    Document document(creature(13, 30));
    BallTreeModel model;
    QAbstractItemModelTester tester(&model, QAbstractItemModelTester::FailureReportingMode::QtTest);
    model.setDocument(&document);
    const BallGraph &graph = document.graph();
    // A root onto its own child is a cycle: refused.
    const int root = BallTreeModel::ballId(model.index(0, 0));
    const int child = graph.children(root).front();
    std::unique_ptr<QMimeData> data(model.mimeData({model.indexOfBall(root)}));
    model.dropMimeData(data.get(), Qt::MoveAction, -1, 0, model.indexOfBall(child));
    QCOMPARE(document.undoStack()->count(), 0);
    // Try Ball1s onto other balls until one re-parents without colliding.
    bool moved = false;
    const std::vector<int> order = graph.order();
    for (int slot : order) {
        const Ball ball = graph.atSlot(slot);
        if (ball.kind() != BallKind::Ball1 || moved)
            continue;
        for (int targetSlot : order) {
            const int target = graph.atSlot(targetSlot).id;
            if (target == ball.primaryParent() || target == ball.id)
                continue;
            data.reset(model.mimeData({model.indexOfBall(ball.id)}));
            model.dropMimeData(data.get(), Qt::MoveAction, -1, 0, model.indexOfBall(target));
            if (document.undoStack()->count() == 1) {
                QCOMPARE(graph.find(ball.id)->primaryParent(), target);
                QCOMPARE(model.parent(model.indexOfBall(ball.id)), model.indexOfBall(target));
                moved = true;
                break;
            }
        }
    }
    QVERIFY(moved);
    checkForest(model, graph);
}

void TestBallTreeModel::randomEditsKeepModelValid_data()
{
    QTest::addColumn<uint>("seed");
    for (uint seed : {21u, 22u})
        QTest::newRow(qPrintable(QString::number(seed))) << seed;
}

void TestBallTreeModel::randomEditsKeepModelValid()
{
    QFETCH(uint, seed);
    Document document(creature(seed, 30));
    BallTreeModel model;
    QAbstractItemModelTester tester(&model, QAbstractItemModelTester::FailureReportingMode::QtTest);
    model.setDocument(&document);
    std::mt19937 rng(seed);
    for (int i = 0; i < 150; ++i) {
        const std::vector<int> &order = document.graph().order();
        const int id = document.graph().atSlot(order[rng() % order.size()]).id;
        const Scene &scene = document.scene();
        EditResult edit;
        switch (rng() % 7) {
        case 0:
            edit = addBall(scene, id);
            break;
        case 1:
            edit = insertBall(scene, id);
            break;
        case 2:
            edit = order.size() > 3 ? deleteBall(scene, id) : EditResult();
            break;
        case 3:
            edit = makeTriplet(scene, id);
            break;
        case 4:
            edit = renameBall(scene, id, QString::number(i));
            break;
        case 5:
            edit = reparentBall(scene, id, document.graph().atSlot(order[rng() % order.size()]).id);
            break;
        default:
            if (document.undoStack()->canUndo() && rng() % 2)
                document.undoStack()->undo();
            else
                document.undoStack()->redo();
            continue;
        }
        document.perform(edit, QStringLiteral("edit"));
        if (i % 30 == 0)
            document.setFrame(i % 48);
        if (i % 10 == 0)
            checkForest(model, document.graph());
    }
    checkForest(model, document.graph());
    // Replacing the whole document is the one reset.
    QSignalSpy resets(&model, &QAbstractItemModel::modelReset);
    document.reset(creature(seed + 100, 20));
    QCOMPARE(resets.count(), 1);
    checkForest(model, document.graph());
}

void TestBallTreeModel::persistentIndexesSurviveEdits_data()
{
    QTest::addColumn<uint>("seed");
    QTest::addColumn<QString>("operation");
    for (uint seed : {31u, 32u, 33u})
        for (const char *operation : {"insert", "delete", "add", "reparent", "triplet"})
            QTest::newRow(
                qPrintable(QStringLiteral("%1 %2").arg(QLatin1String(operation)).arg(seed)))
                << seed << QString::fromLatin1(operation);
}

void TestBallTreeModel::persistentIndexesSurviveEdits()
{
    QFETCH(uint, seed);
    QFETCH(QString, operation);
    Document document(creature(seed, 40));
    BallTreeModel model;
    QAbstractItemModelTester tester(&model, QAbstractItemModelTester::FailureReportingMode::QtTest);
    model.setDocument(&document);
    QSignalSpy resets(&model, &QAbstractItemModel::modelReset);

    // Try balls until the edit is accepted (some collide, some are impossible).
    std::mt19937 rng(seed);
    const std::vector<int> order = document.graph().order();
    int touched = -1;
    GraphChange change;
    std::vector<std::pair<int, QPersistentModelIndex>> kept;
    for (int attempt = 0; attempt < 200 && touched < 0; ++attempt) {
        const int id = document.graph().atSlot(order[rng() % order.size()]).id;
        const Scene &scene = document.scene();
        EditResult edit;
        if (operation == QLatin1String("insert"))
            edit = insertBall(scene, id);
        else if (operation == QLatin1String("delete"))
            edit = deleteBall(scene, id);
        else if (operation == QLatin1String("add"))
            edit = addBall(scene, id);
        else if (operation == QLatin1String("triplet"))
            edit = makeTriplet(scene, id);
        else
            edit = reparentBall(scene, id, document.graph().atSlot(order[rng() % order.size()]).id);
        if (edit.isRefused() || edit.change.isEmpty())
            continue;
        // Persistent indexes of every ball, taken before the edit.
        kept.clear();
        for (int slot : order) {
            const int ball = document.graph().atSlot(slot).id;
            kept.emplace_back(ball, QPersistentModelIndex(model.indexOfBall(ball, 1)));
        }
        if (document.perform(edit, operation))
            continue;
        touched = id;
        change = edit.change;
    }
    QVERIFY2(touched >= 0, "no edit of that kind was accepted");
    // Every ball the edit did not remove keeps its index, even one it re-parented (a row move).
    const auto untouched = [&](int id) {
        return std::none_of(change.balls.begin(), change.balls.end(), [id](const BallChange &b) {
            return b.id == id && b.isRemoval();
        });
    };
    const auto check = [&](const char *when) {
        int checked = 0;
        for (const auto &[id, index] : kept) {
            if (!document.graph().contains(id)) {
                QVERIFY2(!index.isValid(), when);
                continue;
            }
            if (!untouched(id))
                continue;
            QVERIFY2(index.isValid(),
                     qPrintable(QStringLiteral("%1: ball %2").arg(QLatin1String(when)).arg(id)));
            QCOMPARE(BallTreeModel::ballId(index), id);
            QCOMPARE(QModelIndex(index), model.indexOfBall(id, 1));
            ++checked;
        }
        QVERIFY(checked > 20);
    };
    check("after the edit");
    checkForest(model, document.graph());
    document.undoStack()->undo();
    check("after undo");
    checkForest(model, document.graph());
    document.undoStack()->redo();
    check("after redo");
    checkForest(model, document.graph());
    QCOMPARE(resets.count(), 0);
}

void TestBallTreeModel::renameAndRadiusEmitDataChanged()
{
    Document document(creature(11, 20));
    BallTreeModel model;
    QAbstractItemModelTester tester(&model, QAbstractItemModelTester::FailureReportingMode::QtTest);
    model.setDocument(&document);
    QSignalSpy resets(&model, &QAbstractItemModel::modelReset);
    QSignalSpy changed(&model, &QAbstractItemModel::dataChanged);
    QSignalSpy moved(&model, &QAbstractItemModel::rowsMoved);
    const int id = document.graph().atSlot(document.graph().order()[3]).id;
    const QPersistentModelIndex index(model.indexOfBall(id));
    QVERIFY(model.setData(index, QStringLiteral("fin")));
    const QModelIndex radius = QModelIndex(index).siblingAtColumn(BallTreeModel::RadiusColumn);
    QVERIFY(model.setData(radius, radius.data().toDouble() * 0.98));
    document.undoStack()->undo();
    QCOMPARE(changed.count(), 3);
    for (const QList<QVariant> &args : std::as_const(changed))
        QCOMPARE(BallTreeModel::ballId(args[0].toModelIndex()), id);
    QCOMPARE(resets.count(), 0);
    QCOMPARE(moved.count(), 0);
    QCOMPARE(index.data(Qt::EditRole).toString(), QStringLiteral("fin"));
}

QTEST_GUILESS_MAIN(TestBallTreeModel)
#include "tst_balltreemodel.moc"
