#pragma once

#include "model/document.h"

#include <QDockWidget>
#include <QElapsedTimer>
#include <QPointer>

class QAction;
class QLabel;
class QTimer;

namespace nereid {

class TimeAxis;
class TimelineWidget;

/// The frame the playback shows \a seconds after it started at \a startFrame: wall-clock time
/// at \a fps, whole frames (frames are dropped, never queued), wrapped into [first, last] when
/// \a loop, otherwise held at \a last. \a finished is set when a non-looping playback ended.
double playbackFrame(double startFrame,
                     double seconds,
                     double fps,
                     double first,
                     double last,
                     bool loop,
                     bool *finished = nullptr);

/// The timeline (bottom dock): buttons and actions for play/pause (Space), loop, jump to start
/// or end (Shift+Left/Right) and to the previous/next key (Down/Up) over a TimelineWidget.
/// Playback follows the document's fps by wall clock and drops frames rather than lag.
class TimelineDock : public QDockWidget
{
    Q_OBJECT

public:
    explicit TimelineDock(TimeAxis *axis, QWidget *parent = nullptr);
    void setDocument(Document *document);

    TimelineWidget *timeline() const { return m_timeline; }
    /// The dock's actions, for the main window's Playback menu.
    QList<QAction *> playbackActions() const;
    QAction *playAction() const { return m_play; }
    QAction *loopAction() const { return m_loop; }

    bool isPlaying() const;
    void setPlaying(bool playing);
    /// Frames shown and dropped since playback last started.
    int shownFrames() const { return m_shownFrames; }
    int droppedFrames() const { return m_droppedFrames; }

    void jumpToStart();
    void jumpToEnd();
    /// Goes to the nearest key after / before the current frame (keys of the selected balls, or
    /// of all balls when none is selected).
    void jumpToNextKey();
    void jumpToPreviousKey();

private:
    void tick();
    void updateLabel();
    QAction *makeAction(const QString &text, const QKeySequence &key, const QString &tip);

    QPointer<Document> m_document;
    TimelineWidget *m_timeline;
    QLabel *m_label;
    QAction *m_play;
    QAction *m_loop;
    QAction *m_start;
    QAction *m_end;
    QAction *m_previousKey;
    QAction *m_nextKey;
    QTimer *m_timer;
    QElapsedTimer m_clock;
    double m_startFrame = 0;
    int m_shownFrames = 0;
    int m_droppedFrames = 0;
};

} // namespace nereid
