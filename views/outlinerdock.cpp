#include "views/outlinerdock.h"

#include "model/balltreemodel.h"
#include "model/document.h"

#include <QHeaderView>
#include <QItemSelectionModel>
#include <QTreeView>

namespace nereid {

OutlinerDock::OutlinerDock(QWidget *parent)
    : QDockWidget(tr("Outliner"), parent)
    , m_model(new BallTreeModel(this))
    , m_view(new QTreeView(this))
{
    setObjectName(QStringLiteral("OutlinerDock"));
    m_view->setModel(m_model);
    m_view->setSelectionMode(QAbstractItemView::ExtendedSelection);
    m_view->setSelectionBehavior(QAbstractItemView::SelectRows);
    m_view->setDragDropMode(QAbstractItemView::DragDrop);
    m_view->setDefaultDropAction(Qt::MoveAction);
    m_view->setEditTriggers(QAbstractItemView::DoubleClicked | QAbstractItemView::EditKeyPressed);
    m_view->setUniformRowHeights(true);
    m_view->header()->setStretchLastSection(false);
    m_view->header()->setSectionResizeMode(BallTreeModel::NameColumn, QHeaderView::Stretch);
    m_view->header()->setSectionResizeMode(BallTreeModel::KindColumn,
                                           QHeaderView::ResizeToContents);
    m_view->header()->setSectionResizeMode(BallTreeModel::RadiusColumn,
                                           QHeaderView::ResizeToContents);
    m_view->setToolTip(tr("The balls by primary parent; drag a ball onto another to re-parent"));
    setWidget(m_view);
    connect(m_view->selectionModel(),
            &QItemSelectionModel::selectionChanged,
            this,
            &OutlinerDock::selectionToDocument);
    connect(m_model, &QAbstractItemModel::modelReset, this, [this] {
        m_view->expandAll();
        selectionFromDocument();
    });
    // A new ball shows; the rows already there keep whatever the user expanded or collapsed.
    connect(m_model,
            &QAbstractItemModel::rowsInserted,
            this,
            [this](const QModelIndex &parent, int first, int last) {
                for (int row = first; row <= last; ++row)
                    m_view->expand(m_model->index(row, 0, parent));
            });
}

void OutlinerDock::setDocument(Document *document)
{
    if (m_document)
        m_document->disconnect(this);
    m_document = document;
    m_model->setDocument(document);
    if (m_document)
        connect(
            m_document, &Document::selectionChanged, this, &OutlinerDock::selectionFromDocument);
}

void OutlinerDock::selectionFromDocument()
{
    if (m_syncing || !m_document)
        return;
    m_syncing = true;
    QItemSelection selection;
    for (int id : m_document->selection()) {
        const QModelIndex index = m_model->indexOfBall(id);
        if (index.isValid())
            selection.select(index, index.siblingAtColumn(BallTreeModel::ColumnCount - 1));
    }
    m_view->selectionModel()->select(selection, QItemSelectionModel::ClearAndSelect);
    if (!m_document->selection().empty()) {
        const QModelIndex current = m_model->indexOfBall(m_document->currentBall());
        m_view->selectionModel()->setCurrentIndex(current, QItemSelectionModel::NoUpdate);
        m_view->scrollTo(current);
    }
    m_syncing = false;
}

void OutlinerDock::selectionToDocument()
{
    if (m_syncing || !m_document)
        return;
    m_syncing = true;
    std::vector<int> ids;
    const int current = BallTreeModel::ballId(m_view->selectionModel()->currentIndex());
    const QModelIndexList rows = m_view->selectionModel()->selectedRows();
    for (const QModelIndex &index : rows)
        ids.push_back(BallTreeModel::ballId(index));
    // The current row (last clicked) leads: it is what the properties and edits act on.
    const auto it = std::find(ids.begin(), ids.end(), current);
    if (it != ids.end())
        std::rotate(ids.begin(), it, it + 1);
    m_document->setSelection(ids);
    m_syncing = false;
}

} // namespace nereid
