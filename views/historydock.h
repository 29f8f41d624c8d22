#pragma once

#include <QDockWidget>

class QUndoView;

namespace nereid {

class Document;

/// The undo history (QUndoView on the document's stack): clicking a step goes back to it.
class HistoryDock : public QDockWidget
{
    Q_OBJECT

public:
    explicit HistoryDock(QWidget *parent = nullptr);
    void setDocument(Document *document);

private:
    QUndoView *m_view;
};

} // namespace nereid
