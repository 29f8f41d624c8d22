#include "views/timeaxis.h"

#include <algorithm>
#include <cmath>

namespace nereid {

namespace {
constexpr double kMinPixelsPerFrame = 1e-3;
constexpr double kMaxPixelsPerFrame = 1e4;
} // namespace

TimeAxis::TimeAxis(QObject *parent)
    : QObject(parent)
{}

void TimeAxis::fit(double first, double last, double width, double margin)
{
    const double span = std::max(last - first, 1.0);
    const double usable = std::max(width - 2 * margin, 10.0);
    const double ppf = usable / span;
    set(first - margin / ppf, ppf);
}

void TimeAxis::zoom(double factor, double anchorX)
{
    const double anchor = frameAt(anchorX);
    const double ppf
        = std::clamp(m_pixelsPerFrame * factor, kMinPixelsPerFrame, kMaxPixelsPerFrame);
    set(anchor - anchorX / ppf, ppf);
}

void TimeAxis::pan(double dx)
{
    set(m_leftFrame + dx / m_pixelsPerFrame, m_pixelsPerFrame);
}

void TimeAxis::set(double leftFrame, double pixelsPerFrame)
{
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
