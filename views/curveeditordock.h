#pragma once

#include "model/commands/channeledits.h"
#include "model/document.h"

#include <QDockWidget>
#include <QPointer>

#include <set>

class QTreeWidget;
class QTreeWidgetItem;

namespace nereid {

class CurveEditorWidget;
class TimeAxis;

/// The curve editor (dockable): a channel list of the selected balls' DOFs (check to show,
/// second column to lock) beside a CurveEditorWidget sharing the timeline's time axis.
class CurveEditorDock : public QDockWidget
{
    Q_OBJECT

public:
    explicit CurveEditorDock(TimeAxis *axis, QWidget *parent = nullptr);
    void setDocument(Document *document);

    CurveEditorWidget *editor() const { return m_editor; }
    QTreeWidget *channelList() const { return m_list; }

    /// Shows or hides, locks or unlocks one channel (as the check boxes do).
    void setChannelVisible(const ChannelRef &ref, bool visible);
    void setChannelLocked(const ChannelRef &ref, bool locked);

private:
    void rebuild();
    void applyChecks();

    QPointer<Document> m_document;
    QTreeWidget *m_list;
    CurveEditorWidget *m_editor;
    std::set<ChannelRef> m_hidden;
    std::set<ChannelRef> m_locked;
    std::vector<int> m_shownBalls;
    bool m_rebuilding = false;
};

} // namespace nereid
