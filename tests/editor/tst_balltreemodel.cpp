#include "model/balltreemodel.h"
#include "model/commands/keyedits.h"
#include "model/document.h"
#include "tests/support/randomcreature.h"

#include <QAbstractItemModelTester>
#include <QMimeData>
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
    }
    checkForest(model, document.graph());
}

QTEST_GUILESS_MAIN(TestBallTreeModel)
#include "tst_balltreemodel.moc"
