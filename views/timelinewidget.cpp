#include "views/timelinewidget.h"

#include "model/commands/channeledits.h"
#include "views/timeaxis.h"

#include <QKeyEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <QWheelEvent>

#include <cmath>
#include <limits>

namespace nereid {

namespace {
constexpr int kRulerHeight = 22;
constexpr double kDiamondRadius = 6;
// Merge keys of timeline drags: far from the viewport's small counters.
constexpr int kMergeBase = 0x40000000;
} // namespace

TimelineWidget::TimelineWidget(TimeAxis *axis, QWidget *parent)
    : QWidget(parent)
    , m_axis(axis)
{
    setFocusPolicy(Qt::ClickFocus);
    setMinimumHeight(56);
    setMouseTracking(false);
    connect(m_axis, &TimeAxis::changed, this, qOverload<>(&QWidget::update));
    m_axis->addView(this);
}

void TimelineWidget::setDocument(Document *document)
{
    if (m_document)
        disconnect(m_document, nullptr, this, nullptr);
    m_document = document;
    m_selectedFrames.clear();
    if (m_document) {
        connect(m_document, &Document::poseChanged, this, qOverload<>(&QWidget::update));
        connect(m_document, &Document::selectionChanged, this, [this] {
            m_selectedFrames.clear();
            update();
        });
        connect(m_document, &Document::documentReset, this, [this] {
            m_selectedFrames.clear();
            frameRange();
        });
    }
    frameRange();
}

std::vector<double> TimelineWidget::keyFrames() const
{
    if (!m_document)
        return {};
    return keyFramesOf(m_document->graph(), m_document->selection());
}

void TimelineWidget::setSelectedFrames(std::set<double> frames)
{
    m_selectedFrames = std::move(frames);
    update();
}

int TimelineWidget::diamondRowY() const
{
    return kRulerHeight + (height() - kRulerHeight) / 2;
}

QPoint TimelineWidget::diamondPos(double frame) const
{
    return QPoint(qRound(m_axis->x(frame, this)), diamondRowY());
}

void TimelineWidget::frameRange()
{
    if (!m_document || width() <= 0)
        return;
    m_axis->fit(m_document->firstFrame(), m_document->lastFrame(), this);
    m_fitted = true;
}

void TimelineWidget::resizeEvent(QResizeEvent *event)
{
    QWidget::resizeEvent(event);
    if (!m_fitted)
        frameRange();
}

double TimelineWidget::diamondAt(const QPointF &pos) const
{
    if (std::abs(pos.y() - diamondRowY()) > kDiamondRadius + 2)
        return std::numeric_limits<double>::quiet_NaN();
    double best = std::numeric_limits<double>::quiet_NaN();
    double bestDistance = kDiamondRadius + 2;
    for (double frame : keyFrames()) {
        const double d = std::abs(m_axis->x(frame, this) - pos.x());
        if (d <= bestDistance) {
            bestDistance = d;
            best = frame;
        }
    }
    return best;
}

void TimelineWidget::scrubTo(double x)
{
    if (m_document)
        m_document->setFrame(std::round(m_axis->frameAt(x, this)));
}

void TimelineWidget::deleteSelectedKeys()
{
    if (!m_document || m_selectedFrames.empty())
        return;
    m_document->perform(
        deleteKeysAt(m_document->scene(), m_document->selection(), m_selectedFrames),
        tr("Delete Keys"));
    m_selectedFrames.clear();
    update();
}

bool TimelineWidget::event(QEvent *event)
{
    // Take Delete and X from the window's shortcuts while the timeline has the focus.
    if (event->type() == QEvent::ShortcutOverride) {
        auto *key = static_cast<QKeyEvent *>(event);
        if ((key->key() == Qt::Key_Delete || key->key() == Qt::Key_X)
            && key->modifiers() == Qt::NoModifier && !m_selectedFrames.empty()) {
            event->accept();
            return true;
        }
    }
    return QWidget::event(event);
}

void TimelineWidget::keyPressEvent(QKeyEvent *event)
{
    if (event->key() == Qt::Key_Delete || event->key() == Qt::Key_X) {
        deleteSelectedKeys();
        return;
    }
    QWidget::keyPressEvent(event);
}

void TimelineWidget::mousePressEvent(QMouseEvent *event)
{
    m_pressPos = event->position();
    if (event->button() == Qt::MiddleButton) {
        m_gesture = Gesture::Pan;
        return;
    }
    if (event->button() != Qt::LeftButton || !m_document)
        return;
    const double frame
        = event->position().y() > kRulerHeight ? diamondAt(event->position()) : std::nan("");
    if (std::isnan(frame)) {
        if (!(event->modifiers() & Qt::ShiftModifier))
            m_selectedFrames.clear();
        m_gesture = Gesture::Scrub;
        scrubTo(event->position().x());
        update();
        return;
    }
    if (event->modifiers() & Qt::ShiftModifier) {
        if (!m_selectedFrames.erase(frame))
            m_selectedFrames.insert(frame);
    } else if (!m_selectedFrames.count(frame)) {
        m_selectedFrames = {frame};
    }
    m_gesture = Gesture::Retime;
    m_pressFrame = frame;
    m_appliedDelta = 0;
    ++m_mergeKey;
    update();
}

void TimelineWidget::mouseMoveEvent(QMouseEvent *event)
{
    switch (m_gesture) {
    case Gesture::Scrub:
        scrubTo(event->position().x());
        break;
    case Gesture::Pan:
        m_axis->pan(m_pressPos.x() - event->position().x());
        m_pressPos = event->position();
        break;
    case Gesture::Retime: {
        if (!m_document || m_selectedFrames.empty())
            break;
        const double delta = std::round(m_axis->frameAt(event->position().x(), this)
                                        - m_axis->frameAt(m_pressPos.x(), this));
        if (delta == m_appliedDelta)
            break;
        const auto refused = m_document->perform(retimeKeys(m_document->scene(),
                                                            m_document->selection(),
                                                            m_selectedFrames,
                                                            delta - m_appliedDelta),
                                                 tr("Retime Keys"),
                                                 kMergeBase + m_mergeKey);
        if (!refused) {
            std::set<double> moved;
            for (double f : m_selectedFrames)
                moved.insert(f + delta - m_appliedDelta);
            m_selectedFrames = std::move(moved);
            m_appliedDelta = delta;
        }
        update();
        break;
    }
    case Gesture::None:
        break;
    }
}

void TimelineWidget::mouseReleaseEvent(QMouseEvent *)
{
    m_gesture = Gesture::None;
}

void TimelineWidget::wheelEvent(QWheelEvent *event)
{
    const double steps = event->angleDelta().y() / 120.0;
    if (event->modifiers() & Qt::ShiftModifier)
        m_axis->pan(-steps * 40);
    else
        m_axis->zoom(std::pow(1.2, steps), event->position().x(), this);
    event->accept();
}

void TimelineWidget::paintEvent(QPaintEvent *)
{
    QPainter p(this);
    const QPalette pal = palette();
    p.fillRect(rect(), pal.color(QPalette::Base));
    if (!m_document)
        return;
    const double first = m_document->firstFrame();
    const double last = m_document->lastFrame();

    // Outside the document's range is shaded.
    const QColor shade = pal.color(QPalette::AlternateBase).darker(110);
    p.fillRect(QRectF(0, 0, m_axis->x(first, this), height()), shade);
    p.fillRect(QRectF(m_axis->x(last, this), 0, width() - m_axis->x(last, this), height()), shade);

    // Ruler.
    p.fillRect(QRect(0, 0, width(), kRulerHeight), pal.color(QPalette::Button));
    const double step = m_axis->tickStep(50);
    const double minor = step >= 5 ? step / 5 : step;
    p.setPen(pal.color(QPalette::Mid));
    for (double f = std::floor(m_axis->frameAt(0, this) / minor) * minor;
         m_axis->x(f, this) < width();
         f += minor) {
        const double x = m_axis->x(f, this);
        p.drawLine(QPointF(x, kRulerHeight - 5), QPointF(x, kRulerHeight));
    }
    for (double f = std::floor(m_axis->frameAt(0, this) / step) * step;
         m_axis->x(f, this) < width();
         f += step) {
        const double x = m_axis->x(f, this);
        p.setPen(pal.color(QPalette::Mid));
        p.drawLine(QPointF(x, kRulerHeight - 10), QPointF(x, height()));
        p.setPen(pal.color(QPalette::ButtonText));
        p.drawText(QPointF(x + 3, kRulerHeight - 8), QString::number(f));
    }

    // Diamonds.
    p.setRenderHint(QPainter::Antialiasing);
    const double y = diamondRowY();
    for (double frame : keyFrames()) {
        const double x = m_axis->x(frame, this);
        QPainterPath diamond;
        diamond.moveTo(x, y - kDiamondRadius);
        diamond.lineTo(x + kDiamondRadius, y);
        diamond.lineTo(x, y + kDiamondRadius);
        diamond.lineTo(x - kDiamondRadius, y);
        diamond.closeSubpath();
        const bool selected = m_selectedFrames.count(frame) != 0;
        p.setPen(QPen(Qt::black, 1));
        p.setBrush(selected ? QColor(255, 190, 60) : QColor(220, 220, 220));
        p.drawPath(diamond);
    }

    // Current frame.
    const double x = m_axis->x(m_document->frame(), this);
    p.setRenderHint(QPainter::Antialiasing, false);
    const QColor cursor(70, 130, 230);
    p.setPen(QPen(cursor, 2));
    p.drawLine(QPointF(x, 0), QPointF(x, height()));
    const QString label = QString::number(m_document->frame());
    const QRectF box(x - 16, 2, 32, kRulerHeight - 6);
    p.fillRect(box, cursor);
    p.setPen(Qt::white);
    p.drawText(box, Qt::AlignCenter, label);
}

} // namespace nereid
