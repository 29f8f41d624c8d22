#include "views/historydock.h"

#include "model/document.h"

#include <QUndoView>

namespace nereid {

HistoryDock::HistoryDock(QWidget *parent)
    : QDockWidget(tr("History"), parent)
    , m_view(new QUndoView(this))
{
    setObjectName(QStringLiteral("HistoryDock"));
    m_view->setEmptyLabel(tr("<opened>"));
    m_view->setToolTip(tr("Every edit; click one to go back to it"));
    setWidget(m_view);
}

void HistoryDock::setDocument(Document *document)
{
    m_view->setStack(document ? document->undoStack() : nullptr);
}

} // namespace nereid
