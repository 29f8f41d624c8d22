#pragma once

#include "model/document.h"

#include <QDockWidget>
#include <QPointer>

class QTreeView;

namespace nereid {

class BallTreeModel;

/// The outliner: a tree of the primary-parent forest (BallTreeModel), its selection shared with
/// the document's. Names and radii are edited in place; dragging a ball onto another re-parents.
class OutlinerDock : public QDockWidget
{
    Q_OBJECT

public:
    explicit OutlinerDock(QWidget *parent = nullptr);

    void setDocument(Document *document);
    QTreeView *treeView() const { return m_view; }

private:
    void selectionFromDocument();
    void selectionToDocument();

    QPointer<Document> m_document;
    BallTreeModel *m_model;
    QTreeView *m_view;
    bool m_syncing = false;
};

} // namespace nereid
