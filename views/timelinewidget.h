#pragma once

#include "model/document.h"

#include <QPointer>
#include <QWidget>

#include <set>

namespace nereid {

class TimeAxis;

/// The timeline's plot: a frame ruler over the document's range, the current-frame cursor
/// (click or drag on the ruler or empty space to scrub) and a diamond for each frame at which a
/// selected ball has a key. Diamonds are selected by clicking (Shift adds), dragged to retime
/// (whole frames, one undo step per drag) and deleted with X or Delete. Wheel zooms time,
/// Shift+wheel or a middle drag pans.
class TimelineWidget : public QWidget
{
    Q_OBJECT

public:
    explicit TimelineWidget(TimeAxis *axis, QWidget *parent = nullptr);
    void setDocument(Document *document);

    /// Frames of the shown diamonds (keys of the selected balls), and the selected ones.
    std::vector<double> keyFrames() const;
    const std::set<double> &selectedFrames() const { return m_selectedFrames; }
    void setSelectedFrames(std::set<double> frames);

    /// Widget centre of the diamond of \a frame, and the row they sit on.
    QPoint diamondPos(double frame) const;
    int diamondRowY() const;
    /// Removes the keys of the selected diamonds (one undo step).
    void deleteSelectedKeys();
    /// Fits the document's frame range into the width.
    void frameRange();

    QSize sizeHint() const override { return {600, 70}; }

protected:
    bool event(QEvent *event) override;
    void paintEvent(QPaintEvent *event) override;
    void mousePressEvent(QMouseEvent *event) override;
    void mouseMoveEvent(QMouseEvent *event) override;
    void mouseReleaseEvent(QMouseEvent *event) override;
    void wheelEvent(QWheelEvent *event) override;
    void keyPressEvent(QKeyEvent *event) override;
    void resizeEvent(QResizeEvent *event) override;

private:
    enum class Gesture { None, Scrub, Retime, Pan };
    double diamondAt(const QPointF &pos) const; ///< frame of the diamond under pos, or NaN
    void scrubTo(double x);

    TimeAxis *m_axis;
    QPointer<Document> m_document;
    std::set<double> m_selectedFrames;
    Gesture m_gesture = Gesture::None;
    QPointF m_pressPos;
    double m_pressFrame = 0;
    double m_appliedDelta = 0; ///< whole frames the current retime drag has moved so far
    int m_mergeKey = 0;
    bool m_fitted = false;
};

} // namespace nereid
