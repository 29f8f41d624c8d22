#pragma once

#include <QObject>

namespace nereid {

/// The time axis the timeline and the curve editor share: which frame sits at x = 0 of their
/// plots and how many pixels a frame takes. Zooming or panning one view moves the other.
class TimeAxis : public QObject
{
    Q_OBJECT

public:
    explicit TimeAxis(QObject *parent = nullptr);

    double leftFrame() const { return m_leftFrame; }
    double pixelsPerFrame() const { return m_pixelsPerFrame; }

    /// Widget x of \a frame, and the frame at widget x \a x.
    double x(double frame) const { return (frame - m_leftFrame) * m_pixelsPerFrame; }
    double frameAt(double x) const { return m_leftFrame + x / m_pixelsPerFrame; }

    /// Shows frames [first, last] across \a width pixels with a margin of \a margin pixels.
    void fit(double first, double last, double width, double margin = 20);
    /// Scales by \a factor (> 1 zooms in) keeping the frame under \a anchorX in place.
    void zoom(double factor, double anchorX);
    /// Moves the view by \a dx pixels (positive: later frames come in from the right).
    void pan(double dx);
    void set(double leftFrame, double pixelsPerFrame);

    /// A tick step in frames (1, 2, 5, 10, 20, 50, …) at least \a minPixels apart.
    double tickStep(double minPixels) const;

signals:
    void changed();

private:
    double m_leftFrame = -2;
    double m_pixelsPerFrame = 10;
};

} // namespace nereid
