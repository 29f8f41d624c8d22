#pragma once

#include <QObject>
#include <QPointer>

#include <vector>

class QWidget;

namespace nereid {

/// The time axis the timeline and the curve editor share. A frame maps to an x in the
/// coordinates of the views' window, not of each view, so views docked one above the other draw
/// the same frame at the same x whatever sits left of their plots (the curve editor's channel
/// list); each view converts with its own origin. Zooming or panning one view moves the others.
class TimeAxis : public QObject
{
    Q_OBJECT

public:
    explicit TimeAxis(QObject *parent = nullptr);

    /// The frame at window x = 0, and pixels per frame.
    double leftFrame() const { return m_leftFrame; }
    double pixelsPerFrame() const { return m_pixelsPerFrame; }

    /// Window x of \a frame, and the frame at window x \a x.
    double x(double frame) const { return (frame - m_leftFrame) * m_pixelsPerFrame; }
    double frameAt(double x) const { return m_leftFrame + x / m_pixelsPerFrame; }
    /// The same in \a view's own coordinates.
    double x(double frame, const QWidget *view) const { return x(frame) - origin(view); }
    double frameAt(double x, const QWidget *view) const { return frameAt(x + origin(view)); }
    /// The left edge of \a view in its window's coordinates.
    static double origin(const QWidget *view);

    /// A view drawing on this axis: repainted when it (or a widget holding it) moves, and part
    /// of the span fit() fills.
    void addView(QWidget *view);

    /// Shows frames [first, last] with a margin of \a margin pixels across the part of \a view's
    /// window that every visible view there shows (or across \a view alone when they do not
    /// overlap). Until the next zoom or pan, the fit is kept as the views are resized.
    void fit(double first, double last, const QWidget *view, double margin = 20);
    /// Scales by \a factor (> 1 zooms in) keeping the frame under \a view's x \a anchorX in place.
    void zoom(double factor, double anchorX, const QWidget *view);
    /// Moves the view by \a dx pixels (positive: later frames come in from the right).
    void pan(double dx);
    void set(double leftFrame, double pixelsPerFrame);

    /// A tick step in frames (1, 2, 5, 10, 20, 50, …) at least \a minPixels apart.
    double tickStep(double minPixels) const;

signals:
    void changed();

protected:
    bool eventFilter(QObject *watched, QEvent *event) override;

private:
    void refit();
    void watchAncestors(QWidget *view);

    double m_leftFrame = -2;
    double m_pixelsPerFrame = 10;
    std::vector<QPointer<QWidget>> m_views;
    // The last fit, redone on resizes until the user zooms or pans.
    bool m_autoFit = false;
    double m_fitFirst = 0;
    double m_fitLast = 0;
    double m_fitMargin = 20;
    QPointer<const QWidget> m_fitView;
    bool m_refitting = false;
};

} // namespace nereid
