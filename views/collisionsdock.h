#pragma once

#include <QDockWidget>
#include <QPointer>

class QLabel;
class QListWidget;
class QListWidgetItem;

namespace nereid {

class Document;

/// Collisions over time: checks every whole frame of the document's range and lists each frame
/// with colliding unlinked balls, one row per pair; activating a row goes to that frame and
/// selects the pair.
class CollisionsDock : public QDockWidget
{
    Q_OBJECT

public:
    explicit CollisionsDock(QWidget *parent = nullptr);
    void setDocument(Document *document);

    /// Evaluates every whole frame of the range (behind a progress dialog when there are many
    /// balls and frames) and fills the list; returns the number of frames with collisions, or -1
    /// when cancelled.
    int checkAnimation();
    /// The list of collisions (for tests): each item holds the frame (Qt::UserRole) and the two
    /// ball ids (Qt::UserRole + 1, + 2).
    QListWidget *list() const { return m_list; }

private:
    void goTo(QListWidgetItem *item);

    QPointer<Document> m_document;
    QLabel *m_summary;
    QListWidget *m_list;
};

} // namespace nereid
