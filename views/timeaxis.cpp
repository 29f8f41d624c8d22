#include "views/timeaxis.h"

#include <QEvent>
#include <QWidget>

#include <algorithm>
#include <cmath>

namespace nereid {

namespace {
constexpr double kMinPixelsPerFrame = 1e-3;
constexpr double kMaxPixelsPerFrame = 1e4;
// Below this many shared pixels, fitting into the overlap of the views is not worth it.
constexpr double kMinSharedWidth = 120;
} // namespace

TimeAxis::TimeAxis(QObject *parent)
    : QObject(parent)
{}

double TimeAxis::origin(const QWidget *view)
{
    if (!view)
        return 0;
    return view->mapTo(view->window(), QPointF(0, 0)).x();
}

void TimeAxis::addView(QWidget *view)
{
    m_views.emplace_back(view);
    view->installEventFilter(this);
    watchAncestors(view);
}

void TimeAxis::watchAncestors(QWidget *view)
{
    // A view also moves within the window when a widget holding it moves (a dock, a splitter
    // pane): its frames then sit at other window x, so it must repaint.
    for (QWidget *w = view->parentWidget(); w && !w->isWindow(); w = w->parentWidget())
        w->installEventFilter(this);
}

bool TimeAxis::eventFilter(QObject *watched, QEvent *event)
{
    switch (event->type()) {
    case QEvent::ParentChange:
    case QEvent::Show:
        if (auto *view = qobject_cast<QWidget *>(watched))
            if (std::find(m_views.begin(), m_views.end(), view) != m_views.end())
                watchAncestors(view);
        [[fallthrough]];
    case QEvent::Move:
    case QEvent::Resize:
        if (m_autoFit && event->type() != QEvent::Move)
            refit();
        for (const QPointer<QWidget> &view : m_views)
            if (view)
                view->update();
        break;
    default:
        break;
    }
    return QObject::eventFilter(watched, event);
}

void TimeAxis::fit(double first, double last, const QWidget *view, double margin)
{
    m_fitFirst = first;
    m_fitLast = last;
    m_fitMargin = margin;
    m_fitView = view;
    m_autoFit = true;
    refit();
}

void TimeAxis::refit()
{
    if (m_refitting)
        return;
    const QWidget *view = m_fitView;
    double left = origin(view);
    double right = left + (view ? view->width() : 600);
    // The span every visible view of that window shows.
    double sharedLeft = left, sharedRight = right;
    for (const QPointer<QWidget> &other : m_views) {
        if (!other || other == view || !other->isVisible() || !view
            || other->window() != view->window())
            continue;
        sharedLeft = std::max(sharedLeft, origin(other));
        sharedRight = std::min(sharedRight, origin(other) + other->width());
    }
    if (sharedRight - sharedLeft >= kMinSharedWidth) {
        left = sharedLeft;
        right = sharedRight;
    }
    const double span = std::max(m_fitLast - m_fitFirst, 1.0);
    const double usable = std::max(right - left - 2 * m_fitMargin, 10.0);
    const double ppf = usable / span;
    m_refitting = true;
    const bool autoFit = m_autoFit;
    set(m_fitFirst - (left + m_fitMargin) / ppf, ppf);
    m_autoFit = autoFit;
    m_refitting = false;
}

void TimeAxis::zoom(double factor, double anchorX, const QWidget *view)
{
    const double windowX = anchorX + origin(view);
    const double anchor = frameAt(windowX);
    const double ppf
        = std::clamp(m_pixelsPerFrame * factor, kMinPixelsPerFrame, kMaxPixelsPerFrame);
    set(anchor - windowX / ppf, ppf);
}

void TimeAxis::pan(double dx)
{
    set(m_leftFrame + dx / m_pixelsPerFrame, m_pixelsPerFrame);
}

void TimeAxis::set(double leftFrame, double pixelsPerFrame)
{
    m_autoFit = false;
    pixelsPerFrame = std::clamp(pixelsPerFrame, kMinPixelsPerFrame, kMaxPixelsPerFrame);
    if (leftFrame == m_leftFrame && pixelsPerFrame == m_pixelsPerFrame)
        return;
    m_leftFrame = leftFrame;
    m_pixelsPerFrame = pixelsPerFrame;
    emit changed();
}

double TimeAxis::tickStep(double minPixels) const
{
    double step = 1;
    for (int i = 0; step * m_pixelsPerFrame < minPixels && i < 40; ++i)
        step *= (i % 3 == 1) ? 2.5 : 2; // 1, 2, 5, 10, 20, 50, ...
    return step;
}

} // namespace nereid
