#include "views/timelinedock.h"

#include "model/commands/channeledits.h"
#include "views/timeaxis.h"
#include "views/timelinewidget.h"

#include <QAction>
#include <QHBoxLayout>
#include <QLabel>
#include <QStyle>
#include <QTimer>
#include <QToolButton>
#include <QVBoxLayout>

#include <cmath>

namespace nereid {

double playbackFrame(double startFrame,
                     double seconds,
                     double fps,
                     double first,
                     double last,
                     bool loop,
                     bool *finished)
{
    if (finished)
        *finished = false;
    double frame = std::floor(startFrame + seconds * fps + 1e-9);
    if (frame <= last)
        return frame;
    if (!loop || last <= first) {
        if (finished)
            *finished = true;
        return last;
    }
    const double length = last - first + 1; // frames first..last are each shown once per loop
    return first + std::fmod(frame - first, length);
}

TimelineDock::TimelineDock(TimeAxis *axis, QWidget *parent)
    : QDockWidget(tr("Timeline"), parent)
    , m_timeline(new TimelineWidget(axis))
    , m_label(new QLabel)
    , m_timer(new QTimer(this))
{
    setObjectName(QStringLiteral("TimelineDock"));
    m_start = makeAction(
        tr("Jump to Start"), QKeySequence(Qt::SHIFT | Qt::Key_Left), tr("Go to the first frame"));
    m_previousKey = makeAction(tr("Previous Key"),
                               QKeySequence(Qt::Key_Down),
                               tr("Go to the previous key of the selected balls"));
    m_play = makeAction(tr("Play"), QKeySequence(Qt::Key_Space), tr("Play or pause"));
    m_play->setCheckable(true);
    m_nextKey = makeAction(
        tr("Next Key"), QKeySequence(Qt::Key_Up), tr("Go to the next key of the selected balls"));
    m_end = makeAction(
        tr("Jump to End"), QKeySequence(Qt::SHIFT | Qt::Key_Right), tr("Go to the last frame"));
    m_loop = makeAction(tr("Loop"), QKeySequence(), tr("Play the range over and over"));
    m_loop->setCheckable(true);
    m_loop->setChecked(true);
    m_start->setIcon(style()->standardIcon(QStyle::SP_MediaSkipBackward));
    m_previousKey->setIcon(style()->standardIcon(QStyle::SP_MediaSeekBackward));
    m_play->setIcon(style()->standardIcon(QStyle::SP_MediaPlay));
    m_nextKey->setIcon(style()->standardIcon(QStyle::SP_MediaSeekForward));
    m_end->setIcon(style()->standardIcon(QStyle::SP_MediaSkipForward));
    m_loop->setIcon(style()->standardIcon(QStyle::SP_BrowserReload));

    connect(m_start, &QAction::triggered, this, &TimelineDock::jumpToStart);
    connect(m_end, &QAction::triggered, this, &TimelineDock::jumpToEnd);
    connect(m_nextKey, &QAction::triggered, this, &TimelineDock::jumpToNextKey);
    connect(m_previousKey, &QAction::triggered, this, &TimelineDock::jumpToPreviousKey);
    connect(m_play, &QAction::toggled, this, &TimelineDock::setPlaying);

    auto *panel = new QWidget;
    auto *layout = new QVBoxLayout(panel);
    layout->setContentsMargins(2, 2, 2, 2);
    layout->setSpacing(2);
    auto *buttons = new QHBoxLayout;
    for (QAction *action : {m_start, m_previousKey, m_play, m_nextKey, m_end, m_loop}) {
        auto *button = new QToolButton;
        button->setDefaultAction(action);
        button->setAutoRaise(true);
        buttons->addWidget(button);
    }
    buttons->addSpacing(12);
    buttons->addWidget(m_label);
    buttons->addStretch();
    layout->addLayout(buttons);
    layout->addWidget(m_timeline, 1);
    setWidget(panel);

    m_timer->setTimerType(Qt::PreciseTimer);
    connect(m_timer, &QTimer::timeout, this, &TimelineDock::tick);
}

QAction *TimelineDock::makeAction(const QString &text, const QKeySequence &key, const QString &tip)
{
    auto *action = new QAction(text, this);
    action->setObjectName(QStringLiteral("action") + QString(text).remove(u' '));
    if (!key.isEmpty()) {
        action->setShortcut(key);
        action->setToolTip(tr("%1 (%2)").arg(tip, key.toString(QKeySequence::NativeText)));
    } else {
        action->setToolTip(tip);
    }
    action->setStatusTip(tip);
    return action;
}

QList<QAction *> TimelineDock::playbackActions() const
{
    return {m_play, m_loop, m_start, m_end, m_previousKey, m_nextKey};
}

void TimelineDock::setDocument(Document *document)
{
    setPlaying(false);
    if (m_document)
        disconnect(m_document, nullptr, this, nullptr);
    m_document = document;
    m_timeline->setDocument(document);
    if (m_document) {
        connect(m_document, &Document::frameChanged, this, &TimelineDock::updateLabel);
        connect(m_document, &Document::documentReset, this, [this] {
            setPlaying(false);
            updateLabel();
        });
    }
    updateLabel();
}

bool TimelineDock::isPlaying() const
{
    return m_timer->isActive();
}

void TimelineDock::setPlaying(bool playing)
{
    if (playing == isPlaying() || (playing && !m_document)) {
        const QSignalBlocker blocker(m_play);
        m_play->setChecked(isPlaying());
        return;
    }
    if (playing) {
        m_startFrame = m_document->frame();
        if (m_startFrame >= m_document->lastFrame() || m_startFrame < m_document->firstFrame())
            m_startFrame = m_document->firstFrame();
        m_document->setFrame(m_startFrame);
        m_shownFrames = 1;
        m_droppedFrames = 0;
        m_clock.start();
        // Twice the frame rate: a frame is shown within half a frame of its time.
        m_timer->start(std::max(1, int(500.0 / std::max(m_document->fps(), 1.0))));
    } else {
        m_timer->stop();
    }
    const QSignalBlocker blocker(m_play);
    m_play->setChecked(playing);
    m_play->setIcon(style()->standardIcon(playing ? QStyle::SP_MediaPause : QStyle::SP_MediaPlay));
    m_play->setText(playing ? tr("Pause") : tr("Play"));
}

void TimelineDock::tick()
{
    if (!m_document) {
        setPlaying(false);
        return;
    }
    bool finished = false;
    const double before = m_document->frame();
    const double frame = playbackFrame(m_startFrame,
                                       m_clock.nsecsElapsed() * 1e-9,
                                       m_document->fps(),
                                       m_document->firstFrame(),
                                       m_document->lastFrame(),
                                       m_loop->isChecked(),
                                       &finished);
    if (frame != before) {
        const double step = frame > before ? frame - before
                                           : frame - m_document->firstFrame()
                                                 + m_document->lastFrame() - before + 1;
        m_droppedFrames += std::max(0, int(step) - 1);
        ++m_shownFrames;
        m_document->setFrame(frame);
    }
    if (finished)
        setPlaying(false);
}

void TimelineDock::jumpToStart()
{
    if (m_document)
        m_document->setFrame(m_document->firstFrame());
}

void TimelineDock::jumpToEnd()
{
    if (m_document)
        m_document->setFrame(m_document->lastFrame());
}

namespace {
std::vector<double> jumpKeys(const Document &document)
{
    std::vector<int> ids = document.selection();
    if (ids.empty())
        for (int slot : document.graph().order())
            ids.push_back(document.graph().atSlot(slot).id);
    return keyFramesOf(document.graph(), ids);
}
} // namespace

void TimelineDock::jumpToNextKey()
{
    if (!m_document)
        return;
    for (double f : jumpKeys(*m_document))
        if (f > m_document->frame() + 1e-9) {
            m_document->setFrame(f);
            return;
        }
}

void TimelineDock::jumpToPreviousKey()
{
    if (!m_document)
        return;
    const std::vector<double> keys = jumpKeys(*m_document);
    for (auto it = keys.rbegin(); it != keys.rend(); ++it)
        if (*it < m_document->frame() - 1e-9) {
            m_document->setFrame(*it);
            return;
        }
}

void TimelineDock::updateLabel()
{
    if (!m_document) {
        m_label->clear();
        return;
    }
    m_label->setText(tr("Frame %1 of %2–%3 at %4 fps")
                         .arg(m_document->frame())
                         .arg(m_document->firstFrame())
                         .arg(m_document->lastFrame())
                         .arg(m_document->fps()));
    m_timeline->update();
}

} // namespace nereid
