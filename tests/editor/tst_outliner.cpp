#include "model/balltreemodel.h"
#include "model/commands/keyedits.h"
#include "model/document.h"
#include "tests/support/randomcreature.h"
#include "views/outlinerdock.h"

#include <QItemSelectionModel>
#include <QTest>
#include <QTreeView>

#include <random>

using namespace nereid;

/// The outliner keeps what the user expanded, collapsed and selected across edits elsewhere and
/// their undo and redo: the tree model moves rows instead of resetting.
class TestOutliner : public QObject
{
    Q_OBJECT

private slots:
    void keepsExpansionAndSelection_data();
    void keepsExpansionAndSelection();
};

namespace {

std::map<int, bool> expansion(const QTreeView &view,
                              const BallTreeModel &model,
                              const BallGraph &graph)
{
    std::map<int, bool> state;
    for (int slot : graph.order()) {
        const int id = graph.atSlot(slot).id;
        if (!graph.children(id).empty())
            state[id] = view.isExpanded(model.indexOfBall(id));
    }
    return state;
}

std::vector<int> selectedIds(const QTreeView &view)
{
    std::vector<int> ids;
    for (const QModelIndex &index : view.selectionModel()->selectedRows())
        ids.push_back(BallTreeModel::ballId(index));
    std::sort(ids.begin(), ids.end());
    return ids;
}

} // namespace

void TestOutliner::keepsExpansionAndSelection_data()
{
    QTest::addColumn<uint>("seed");
    QTest::addColumn<QString>("operation");
    for (uint seed : {51u, 52u})
        for (const char *operation : {"delete", "reparent", "triplet", "rename"})
            QTest::newRow(
                qPrintable(QStringLiteral("%1 %2").arg(QLatin1String(operation)).arg(seed)))
                << seed << QString::fromLatin1(operation);
}

void TestOutliner::keepsExpansionAndSelection()
{
    QFETCH(uint, seed);
    QFETCH(QString, operation);
    DocumentData data;
    data.graph = test::randomCreature(seed, 50);
    Document document(std::move(data));
    OutlinerDock dock;
    dock.setDocument(&document);
    dock.resize(400, 800);
    dock.show();
    QTreeView &view = *dock.treeView();
    const auto *model = static_cast<const BallTreeModel *>(view.model());
    const BallGraph &graph = document.graph();

    // Collapse two balls that have children and select two others.
    std::vector<int> parents, leaves;
    for (int slot : graph.order()) {
        const int id = graph.atSlot(slot).id;
        (graph.children(id).empty() ? leaves : parents).push_back(id);
    }
    QVERIFY(parents.size() > 4 && leaves.size() > 6);
    view.collapse(model->indexOfBall(parents[1]));
    view.collapse(model->indexOfBall(parents[3]));
    document.setSelection({leaves[0], leaves[1]});
    const std::vector<int> selected = selectedIds(view);
    QCOMPARE(selected.size(), std::size_t(2));

    // An accepted edit of the wanted kind on some other ball.
    std::mt19937 rng(seed);
    bool done = false;
    for (int attempt = 0; attempt < 300 && !done; ++attempt) {
        const int id = graph.atSlot(graph.order()[rng() % graph.size()]).id;
        if (id == leaves[0] || id == leaves[1] || id == parents[1] || id == parents[3])
            continue;
        const Scene &scene = document.scene();
        EditResult edit;
        if (operation == QLatin1String("delete"))
            edit = graph.children(id).empty() ? deleteBall(scene, id) : EditResult();
        else if (operation == QLatin1String("reparent"))
            edit = reparentBall(scene, id, graph.atSlot(graph.order()[rng() % graph.size()]).id);
        else if (operation == QLatin1String("triplet"))
            edit = makeTriplet(scene, id);
        else
            edit = renameBall(scene, id, QStringLiteral("renamed"));
        if (edit.isRefused() || edit.change.isEmpty())
            continue;
        done = !document.perform(edit, operation);
    }
    QVERIFY(done);
    const std::map<int, bool> afterEdit = expansion(view, *model, graph);
    QVERIFY(!afterEdit.at(parents[1]));
    QVERIFY(!afterEdit.at(parents[3]));
    QCOMPARE(selectedIds(view), selected);
    QCOMPARE(BallTreeModel::ballId(view.selectionModel()->currentIndex()), document.currentBall());

    document.undoStack()->undo();
    QVERIFY(!view.isExpanded(model->indexOfBall(parents[1])));
    QVERIFY(!view.isExpanded(model->indexOfBall(parents[3])));
    QVERIFY(view.isExpanded(model->index(0, 0)));
    QCOMPARE(selectedIds(view), selected);
    document.undoStack()->redo();
    QCOMPARE(expansion(view, *model, graph), afterEdit);
    QCOMPARE(selectedIds(view), selected);
}

QTEST_MAIN(TestOutliner)
#include "tst_outliner.moc"
