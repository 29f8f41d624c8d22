#include "views/curveeditorwidget.h"

#include "views/timeaxis.h"

#include <QActionGroup>
#include <QCursor>
#include <QKeyEvent>
#include <QMenu>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>
#include <limits>

namespace nereid {

namespace {

constexpr double kPickRadius = 7;
constexpr double kKeySize = 4;
// Merge keys of curve editor drags: apart from the viewport's and the timeline's.
constexpr int kMergeBase = 0x50000000;

int baseHue(Dof dof)
{
    switch (dof) {
    case Dof::Theta1:
        return 0;
    case Dof::Theta2:
        return 120;
    case Dof::Phi:
        return 215;
    case Dof::Radius:
        return 48;
    case Dof::TranslationX:
        return 330;
    case Dof::TranslationY:
        return 165;
    case Dof::TranslationZ:
        return 260;
    case Dof::Rotation:
        return 30;
    }
    return 0;
}

// A "nice" step (1, 2 or 5 times a power of ten) near \a rough.
double niceStep(double rough)
{
    if (!(rough > 0) || !std::isfinite(rough))
        return 1;
    const double power = std::pow(10.0, std::floor(std::log10(rough)));
    for (double m : {1.0, 2.0, 5.0})
        if (m * power >= rough)
            return m * power;
    return 10 * power;
}

} // namespace

CurveEditorWidget::CurveEditorWidget(TimeAxis *axis, QWidget *parent)
    : QWidget(parent)
    , m_axis(axis)
{
    setFocusPolicy(Qt::ClickFocus);
    setMinimumSize(200, 120);
    connect(m_axis, &TimeAxis::changed, this, qOverload<>(&QWidget::update));
    m_axis->addView(this);
}

void CurveEditorWidget::setDocument(Document *document)
{
    if (m_document)
        disconnect(m_document, nullptr, this, nullptr);
    m_document = document;
    m_selection.clear();
    m_channels.clear();
    if (m_document) {
        connect(m_document, &Document::poseChanged, this, [this] {
            pruneSelection();
            update();
        });
        connect(m_document, &Document::documentReset, this, [this] { m_selection.clear(); });
    }
    update();
}

void CurveEditorWidget::setChannels(std::vector<ChannelRef> shown, std::set<ChannelRef> locked)
{
    m_channels = std::move(shown);
    m_locked = std::move(locked);
    pruneSelection();
    update();
}

QColor CurveEditorWidget::channelColor(const ChannelRef &ref, int ballIndex)
{
    const int hue = (baseHue(ref.dof) + 17 * (ballIndex % 6)) % 360;
    return QColor::fromHsv(hue, 190 - 15 * (ballIndex % 3), 235);
}

QColor CurveEditorWidget::colorOf(const ChannelRef &ref) const
{
    std::vector<int> balls;
    for (const ChannelRef &c : m_channels)
        if (std::find(balls.begin(), balls.end(), c.ballId) == balls.end())
            balls.push_back(c.ballId);
    const auto it = std::find(balls.begin(), balls.end(), ref.ballId);
    return channelColor(ref, int(it - balls.begin()));
}

void CurveEditorWidget::setSelection(std::set<KeyPoint> selection)
{
    m_selection = std::move(selection);
    pruneSelection();
    update();
}

double CurveEditorWidget::y(double value) const
{
    return height() / 2.0 - (value - m_valueCenter) * m_pixelsPerValue;
}

double CurveEditorWidget::valueAt(double yy) const
{
    return m_valueCenter + (height() / 2.0 - yy) / m_pixelsPerValue;
}

void CurveEditorWidget::setValueRange(double bottom, double top)
{
    if (!(top > bottom))
        return;
    m_valueCenter = (top + bottom) / 2;
    m_pixelsPerValue = std::max(height(), 1) / (top - bottom);
    update();
}

const Channel *CurveEditorWidget::channel(const ChannelRef &ref) const
{
    return m_document ? findChannel(m_document->graph(), ref) : nullptr;
}

QPointF CurveEditorWidget::pointOf(const KeyPoint &point) const
{
    const Channel *c = channel(point.channel);
    if (!c || point.index < 0 || point.index >= int(c->keys().size()))
        return {};
    const Key &key = c->keys()[point.index];
    Eigen::Vector2d p(key.frame, key.value);
    if (point.part == Part::LeftHandle)
        p += key.left;
    else if (point.part == Part::RightHandle)
        p += key.right;
    return QPointF(m_axis->x(p.x(), this), y(p.y()));
}

bool CurveEditorWidget::showsHandles(const ChannelRef &ref, int index) const
{
    const Channel *c = channel(ref);
    if (!c || index < 0 || index >= int(c->keys().size()))
        return false;
    const auto it = m_selection.lower_bound(KeyPoint{ref, index, Part::Key});
    if (it == m_selection.end() || it->channel != ref || it->index != index)
        return false;
    const auto &keys = c->keys();
    return keys[index].interp == Interpolation::Bezier
           || (index > 0 && keys[index - 1].interp == Interpolation::Bezier);
}

std::optional<CurveEditorWidget::KeyPoint> CurveEditorWidget::hit(const QPointF &pos) const
{
    std::optional<KeyPoint> best;
    double bestDistance = kPickRadius;
    const auto consider = [&](const KeyPoint &kp) {
        const QPointF d = pointOf(kp) - pos;
        const double distance = std::hypot(d.x(), d.y());
        if (distance <= bestDistance) {
            bestDistance = distance;
            best = kp;
        }
    };
    for (const ChannelRef &ref : m_channels) {
        const Channel *c = channel(ref);
        if (!c)
            continue;
        for (int i = 0; i < int(c->keys().size()); ++i) {
            if (showsHandles(ref, i)) {
                consider({ref, i, Part::LeftHandle});
                consider({ref, i, Part::RightHandle});
            }
        }
    }
    // Keys win over handles at the same distance: they are checked last with <=.
    for (const ChannelRef &ref : m_channels)
        if (const Channel *c = channel(ref))
            for (int i = 0; i < int(c->keys().size()); ++i)
                consider({ref, i, Part::Key});
    return best;
}

std::optional<ChannelRef> CurveEditorWidget::curveAt(const QPointF &pos) const
{
    std::optional<ChannelRef> best;
    double bestDistance = kPickRadius;
    const double frame = m_axis->frameAt(pos.x(), this);
    for (const ChannelRef &ref : m_channels) {
        const Channel *c = channel(ref);
        if (!c || isLocked(ref))
            continue;
        const double d = std::abs(y(c->evaluate(frame)) - pos.y());
        if (d <= bestDistance) {
            bestDistance = d;
            best = ref;
        }
    }
    return best;
}

void CurveEditorWidget::pruneSelection()
{
    for (auto it = m_selection.begin(); it != m_selection.end();) {
        const Channel *c = channel(it->channel);
        const bool shown
            = std::find(m_channels.begin(), m_channels.end(), it->channel) != m_channels.end();
        if (!c || !shown || it->index >= int(c->keys().size()))
            it = m_selection.erase(it);
        else
            ++it;
    }
}

void CurveEditorWidget::perform(const EditResult &edit, const QString &text, int mergeKey)
{
    if (!m_document)
        return;
    m_document->perform(edit, text, mergeKey);
    pruneSelection();
    update();
}

// ---- commands ------------------------------------------------------------------------------

void CurveEditorWidget::insertKeysAtCurrentFrame()
{
    if (!m_document)
        return;
    const double frame = m_document->frame();
    std::vector<std::pair<ChannelRef, Channel>> changed;
    for (const ChannelRef &ref : m_channels) {
        const Channel *c = channel(ref);
        if (!c || isLocked(ref))
            continue;
        Channel next = *c;
        next.setKey(frame, c->evaluate(frame));
        changed.emplace_back(ref, std::move(next));
    }
    perform(replaceChannels(m_document->scene(), changed), tr("Insert Keys"));
    m_selection.clear();
    for (const auto &entry : changed)
        if (const Channel *c = channel(entry.first))
            m_selection.insert({entry.first, c->keyIndexAt(frame), Part::Key});
    pruneSelection();
    update();
}

void CurveEditorWidget::deleteSelectedKeys()
{
    if (!m_document)
        return;
    std::map<ChannelRef, std::set<int>> doomed;
    for (const KeyPoint &kp : m_selection)
        if (kp.part == Part::Key && !isLocked(kp.channel))
            doomed[kp.channel].insert(kp.index);
    std::vector<std::pair<ChannelRef, Channel>> changed;
    for (const auto &[ref, indices] : doomed) {
        Channel next = *channel(ref);
        for (auto it = indices.rbegin(); it != indices.rend(); ++it)
            next.removeKey(*it);
        changed.emplace_back(ref, std::move(next));
    }
    m_selection.clear();
    perform(replaceChannels(m_document->scene(), changed), tr("Delete Keys"));
}

void CurveEditorWidget::copySelectedKeys()
{
    m_clipboard.clear();
    double first = std::numeric_limits<double>::infinity();
    for (const KeyPoint &kp : m_selection)
        if (kp.part == Part::Key)
            first = std::min(first, channel(kp.channel)->keys()[kp.index].frame);
    for (const KeyPoint &kp : m_selection) {
        if (kp.part != Part::Key)
            continue;
        Key key = channel(kp.channel)->keys()[kp.index];
        key.frame -= first;
        m_clipboard.emplace_back(kp.channel, key);
    }
}

void CurveEditorWidget::pasteKeys()
{
    if (!m_document || m_clipboard.empty())
        return;
    std::map<ChannelRef, std::vector<Key>> keysOf;
    for (const auto &[ref, key] : m_clipboard) {
        const Channel *c = channel(ref);
        if (!c || isLocked(ref))
            continue;
        auto it = keysOf.try_emplace(ref, c->keys()).first;
        std::vector<Key> &keys = it->second;
        Key pasted = key;
        pasted.frame += m_document->frame();
        const auto at = std::find_if(keys.begin(), keys.end(), [&](const Key &k) {
            return std::abs(k.frame - pasted.frame) <= 1e-9;
        });
        if (at != keys.end())
            *at = pasted;
        else
            keys.insert(
                std::upper_bound(keys.begin(),
                                 keys.end(),
                                 pasted,
                                 [](const Key &a, const Key &b) { return a.frame < b.frame; }),
                pasted);
    }
    std::vector<std::pair<ChannelRef, Channel>> changed;
    for (auto &[ref, keys] : keysOf) {
        Channel next = *channel(ref);
        next.setKeys(std::move(keys));
        changed.emplace_back(ref, std::move(next));
    }
    m_selection.clear();
    perform(replaceChannels(m_document->scene(), changed), tr("Paste Keys"));
}

void CurveEditorWidget::setSelectedInterpolation(Interpolation interp)
{
    editSelectedKeys(
        true,
        [interp](Key &key) { key.interp = interp; },
        tr("Set Interpolation to %1").arg(QString::fromLatin1(interpolationName(interp))));
}

void CurveEditorWidget::setSelectedHandleType(HandleType type)
{
    editSelectedKeys(
        false,
        [type](Key &key) { key.handles = type; },
        tr("Set Handles to %1").arg(QString::fromLatin1(handleTypeName(type))));
}

void CurveEditorWidget::editSelectedKeys(bool keysOnly,
                                         const std::function<void(Key &)> &edit,
                                         const QString &text)
{
    if (!m_document)
        return;
    std::map<ChannelRef, std::vector<Key>> keysOf;
    for (const KeyPoint &kp : m_selection) {
        if ((keysOnly && kp.part != Part::Key) || isLocked(kp.channel))
            continue;
        auto it = keysOf.try_emplace(kp.channel, channel(kp.channel)->keys()).first;
        edit(it->second[kp.index]);
    }
    std::vector<std::pair<ChannelRef, Channel>> changed;
    for (auto &[ref, keys] : keysOf) {
        Channel next = *channel(ref);
        next.setKeys(std::move(keys));
        changed.emplace_back(ref, std::move(next));
    }
    perform(replaceChannels(m_document->scene(), changed), text);
}

void CurveEditorWidget::toggleExtrapolation()
{
    if (!m_document)
        return;
    std::set<ChannelRef> refs;
    for (const KeyPoint &kp : m_selection)
        refs.insert(kp.channel);
    if (refs.empty())
        refs.insert(m_channels.begin(), m_channels.end());
    std::vector<ChannelRef> editable;
    bool anyConstant = false;
    for (const ChannelRef &ref : refs) {
        const Channel *c = channel(ref);
        if (!c || isLocked(ref))
            continue;
        editable.push_back(ref);
        anyConstant = anyConstant || c->extrapolation() == Extrapolation::Constant;
    }
    const Extrapolation mode = anyConstant ? Extrapolation::Cycle : Extrapolation::Constant;
    perform(setExtrapolation(m_document->scene(), editable, mode),
            tr("Set Extrapolation to %1").arg(QString::fromLatin1(extrapolationName(mode))));
}

void CurveEditorWidget::fitValues(const std::vector<std::pair<double, double>> &points,
                                  bool fitTime)
{
    if (points.empty())
        return;
    double f0 = points.front().first, f1 = f0, v0 = points.front().second, v1 = v0;
    for (const auto &[f, v] : points) {
        f0 = std::min(f0, f);
        f1 = std::max(f1, f);
        v0 = std::min(v0, v);
        v1 = std::max(v1, v);
    }
    if (v1 - v0 < 1e-6) {
        v0 -= 1;
        v1 += 1;
    }
    const double pad = (v1 - v0) * 0.1;
    setValueRange(v0 - pad, v1 + pad);
    if (fitTime)
        m_axis->fit(f0, f1, this, 30);
}

void CurveEditorWidget::frameAll()
{
    if (!m_document)
        return;
    std::vector<std::pair<double, double>> points;
    const double first = m_document->firstFrame();
    const double last = m_document->lastFrame();
    for (const ChannelRef &ref : m_channels) {
        const Channel *c = channel(ref);
        if (!c)
            continue;
        for (int i = 0; i <= 64; ++i) {
            const double f = first + (last - first) * i / 64.0;
            points.emplace_back(f, c->evaluate(f));
        }
        for (const Key &k : c->keys())
            points.emplace_back(k.frame, k.value);
    }
    if (points.empty())
        points = {{first, -1}, {last, 1}};
    fitValues(points, true);
}

void CurveEditorWidget::frameSelected()
{
    std::vector<std::pair<double, double>> points;
    for (const KeyPoint &kp : m_selection) {
        const Key &k = channel(kp.channel)->keys()[kp.index];
        points.emplace_back(k.frame, k.value);
    }
    if (points.size() == 1) {
        points.emplace_back(points[0].first - 5, points[0].second - 1);
        points.emplace_back(points[0].first + 5, points[0].second + 1);
    }
    fitValues(points, true);
}

void CurveEditorWidget::showMenu(bool interpolation)
{
    auto *menu = new QMenu(this);
    menu->setAttribute(Qt::WA_DeleteOnClose);
    if (interpolation) {
        menu->setObjectName(QStringLiteral("interpolationMenu"));
        menu->setTitle(tr("Interpolation"));
        for (Interpolation mode : {Interpolation::Constant,
                                   Interpolation::Linear,
                                   Interpolation::CatmullRom,
                                   Interpolation::Bezier}) {
            QAction *a = menu->addAction(QString::fromLatin1(interpolationName(mode)));
            connect(a, &QAction::triggered, this, [this, mode] { setSelectedInterpolation(mode); });
        }
    } else {
        menu->setObjectName(QStringLiteral("handleMenu"));
        menu->setTitle(tr("Handles"));
        for (HandleType type : {HandleType::AutoClamped,
                                HandleType::Auto,
                                HandleType::Vector,
                                HandleType::Aligned,
                                HandleType::Free}) {
            QAction *a = menu->addAction(QString::fromLatin1(handleTypeName(type)));
            connect(a, &QAction::triggered, this, [this, type] { setSelectedHandleType(type); });
        }
    }
    menu->popup(QCursor::pos());
}

// ---- events --------------------------------------------------------------------------------

bool CurveEditorWidget::event(QEvent *event)
{
    // While the plot has the focus its keys win over the window's shortcuts (I, T, Delete, …).
    if (event->type() == QEvent::ShortcutOverride) {
        auto *key = static_cast<QKeyEvent *>(event);
        const auto mods = key->modifiers() & ~Qt::KeypadModifier;
        const bool plain = mods == Qt::NoModifier;
        switch (key->key()) {
        case Qt::Key_I:
        case Qt::Key_X:
        case Qt::Key_Delete:
        case Qt::Key_T:
        case Qt::Key_V:
        case Qt::Key_Home:
        case Qt::Key_F:
        case Qt::Key_A:
            if (plain) {
                event->accept();
                return true;
            }
            break;
        case Qt::Key_E:
            if (mods == Qt::ShiftModifier) {
                event->accept();
                return true;
            }
            break;
        default:
            break;
        }
        if (mods == Qt::ControlModifier && (key->key() == Qt::Key_C || key->key() == Qt::Key_V)) {
            event->accept();
            return true;
        }
    }
    return QWidget::event(event);
}

void CurveEditorWidget::keyPressEvent(QKeyEvent *event)
{
    const auto mods = event->modifiers() & ~Qt::KeypadModifier;
    if (mods == Qt::ControlModifier && event->key() == Qt::Key_C)
        return copySelectedKeys();
    if (mods == Qt::ControlModifier && event->key() == Qt::Key_V)
        return pasteKeys();
    if (mods == Qt::ShiftModifier && event->key() == Qt::Key_E)
        return toggleExtrapolation();
    if (mods != Qt::NoModifier)
        return QWidget::keyPressEvent(event);
    switch (event->key()) {
    case Qt::Key_I:
        return insertKeysAtCurrentFrame();
    case Qt::Key_X:
    case Qt::Key_Delete:
        return deleteSelectedKeys();
    case Qt::Key_T:
        return showMenu(true);
    case Qt::Key_V:
        return showMenu(false);
    case Qt::Key_Home:
        return frameAll();
    case Qt::Key_F:
        return frameSelected();
    case Qt::Key_A: {
        std::set<KeyPoint> all;
        for (const ChannelRef &ref : m_channels)
            if (const Channel *c = channel(ref))
                for (int i = 0; i < int(c->keys().size()); ++i)
                    all.insert({ref, i, Part::Key});
        return setSelection(all == m_selection ? std::set<KeyPoint>() : all);
    }
    default:
        QWidget::keyPressEvent(event);
    }
}

void CurveEditorWidget::mousePressEvent(QMouseEvent *event)
{
    m_pressPos = m_lastPos = event->position();
    if (event->button() == Qt::MiddleButton) {
        m_gesture = Gesture::Pan;
        return;
    }
    if (event->button() != Qt::LeftButton || !m_document)
        return;
    const bool extend = event->modifiers() & Qt::ShiftModifier;
    if (event->modifiers() & Qt::ControlModifier) {
        if (const std::optional<ChannelRef> ref = curveAt(event->position())) {
            double frame = m_axis->frameAt(event->position().x(), this);
            if (!(event->modifiers() & Qt::AltModifier))
                frame = std::round(frame);
            const Channel *c = channel(*ref);
            Channel next = *c;
            next.setKey(frame, c->evaluate(frame));
            perform(replaceChannels(m_document->scene(), {{*ref, next}}), tr("Insert Key"));
            m_selection = {{*ref, channel(*ref)->keyIndexAt(frame), Part::Key}};
            update();
        }
        return;
    }
    const std::optional<KeyPoint> target = hit(event->position());
    if (!target) {
        if (!extend)
            m_selection.clear();
        m_gesture = Gesture::Box;
        update();
        return;
    }
    if (extend) {
        if (!m_selection.erase(*target))
            m_selection.insert(*target);
    } else if (!m_selection.count(*target)) {
        m_selection = {*target};
    }
    m_grabbed = *target;
    m_gesture = target->part == Part::Key ? Gesture::MoveKeys : Gesture::MoveHandle;
    m_dragStart.clear();
    for (const KeyPoint &kp : m_selection)
        if (!isLocked(kp.channel))
            m_dragStart.try_emplace(kp.channel, *channel(kp.channel));
    ++m_mergeKey;
    update();
}

void CurveEditorWidget::mouseMoveEvent(QMouseEvent *event)
{
    const QPointF pos = event->position();
    switch (m_gesture) {
    case Gesture::Pan:
        m_axis->pan(m_lastPos.x() - pos.x());
        m_valueCenter += (pos.y() - m_lastPos.y()) / m_pixelsPerValue;
        update();
        break;
    case Gesture::Box:
        update();
        break;
    case Gesture::MoveKeys:
    case Gesture::MoveHandle:
        dragTo(pos, event->modifiers());
        break;
    case Gesture::None:
        break;
    }
    m_lastPos = pos;
}

void CurveEditorWidget::dragTo(const QPointF &pos, Qt::KeyboardModifiers modifiers)
{
    if (!m_document || !m_dragStart.count(m_grabbed.channel))
        return;
    const bool snap = !(modifiers & Qt::AltModifier);
    std::vector<std::pair<ChannelRef, Channel>> changed;
    if (m_gesture == Gesture::MoveHandle) {
        const Channel &start = m_dragStart.at(m_grabbed.channel);
        std::vector<Key> keys = start.keys();
        Key &key = keys[m_grabbed.index];
        Eigen::Vector2d offset(m_axis->frameAt(pos.x(), this) - key.frame,
                               valueAt(pos.y()) - key.value);
        const bool left = m_grabbed.part == Part::LeftHandle;
        offset.x() = left ? std::min(offset.x(), 0.0) : std::max(offset.x(), 0.0);
        if (key.handles == HandleType::Auto || key.handles == HandleType::AutoClamped)
            key.handles = HandleType::Aligned;
        else if (key.handles == HandleType::Vector)
            key.handles = HandleType::Free;
        Eigen::Vector2d &mine = left ? key.left : key.right;
        Eigen::Vector2d &other = left ? key.right : key.left;
        mine = offset;
        if (key.handles == HandleType::Aligned && offset.norm() > 1e-12) {
            // The other handle keeps its frame reach and turns to stay on one line.
            if (std::abs(offset.x()) > 1e-9 && std::abs(other.x()) > 1e-9)
                other = -offset * (std::abs(other.x()) / std::abs(offset.x()));
            else
                other = -offset.normalized() * other.norm();
        }
        Channel next = start;
        next.setKeys(std::move(keys));
        changed.emplace_back(m_grabbed.channel, std::move(next));
        perform(replaceChannels(m_document->scene(), changed),
                tr("Move Handle"),
                kMergeBase + m_mergeKey);
        return;
    }

    double dframe = m_axis->frameAt(pos.x(), this) - m_axis->frameAt(m_pressPos.x(), this);
    const double dvalue = valueAt(pos.y()) - valueAt(m_pressPos.y());
    const double grabFrame = m_dragStart.at(m_grabbed.channel).keys()[m_grabbed.index].frame;
    if (snap)
        dframe = std::round(grabFrame + dframe) - grabFrame;
    // Keys never pass a key that stays: the frames keep their order.
    double low = -std::numeric_limits<double>::infinity();
    double high = std::numeric_limits<double>::infinity();
    const double gap = snap ? 1.0 : 1e-3;
    for (const auto &[ref, start] : m_dragStart) {
        const auto &keys = start.keys();
        const auto selected = [&](int i) {
            return m_selection.count(KeyPoint{ref, i, Part::Key}) != 0;
        };
        for (int i = 0; i < int(keys.size()); ++i) {
            if (!selected(i))
                continue;
            int j = i - 1;
            while (j >= 0 && selected(j))
                --j;
            if (j >= 0)
                low = std::max(low, keys[j].frame - keys[i].frame + gap);
            j = i + 1;
            while (j < int(keys.size()) && selected(j))
                ++j;
            if (j < int(keys.size()))
                high = std::min(high, keys[j].frame - keys[i].frame - gap);
        }
    }
    dframe = low > high ? 0 : std::clamp(dframe, low, high);
    for (const auto &[ref, start] : m_dragStart) {
        std::vector<Key> keys = start.keys();
        bool any = false;
        for (int i = 0; i < int(keys.size()); ++i) {
            if (m_selection.count(KeyPoint{ref, i, Part::Key})) {
                keys[i].frame += dframe;
                keys[i].value += dvalue;
                any = true;
            }
        }
        if (!any)
            continue;
        Channel next = start;
        next.setKeys(std::move(keys));
        changed.emplace_back(ref, std::move(next));
    }
    perform(
        replaceChannels(m_document->scene(), changed), tr("Move Keys"), kMergeBase + m_mergeKey);
}

void CurveEditorWidget::mouseReleaseEvent(QMouseEvent *event)
{
    if (m_gesture == Gesture::Box) {
        const QRectF box = QRectF(m_pressPos, event->position()).normalized();
        for (const ChannelRef &ref : m_channels)
            if (const Channel *c = channel(ref))
                for (int i = 0; i < int(c->keys().size()); ++i)
                    if (box.contains(pointOf({ref, i, Part::Key})))
                        m_selection.insert({ref, i, Part::Key});
        update();
    }
    m_gesture = Gesture::None;
    m_dragStart.clear();
}

void CurveEditorWidget::wheelEvent(QWheelEvent *event)
{
    const double factor = std::pow(1.2, event->angleDelta().y() / 120.0);
    const QPointF pos = event->position();
    if (!(event->modifiers() & Qt::ShiftModifier))
        m_axis->zoom(factor, pos.x(), this);
    if (!(event->modifiers() & Qt::ControlModifier)) {
        const double anchor = valueAt(pos.y());
        m_pixelsPerValue = std::clamp(m_pixelsPerValue * factor, 1e-6, 1e6);
        m_valueCenter += anchor - valueAt(pos.y());
    }
    update();
    event->accept();
}

// ---- painting ------------------------------------------------------------------------------

void CurveEditorWidget::paintEvent(QPaintEvent *)
{
    QPainter p(this);
    const QColor background(42, 42, 46);
    p.fillRect(rect(), background);
    if (!m_document)
        return;

    // Outside the document's range is darker.
    const double x0 = m_axis->x(m_document->firstFrame(), this);
    const double x1 = m_axis->x(m_document->lastFrame(), this);
    p.fillRect(QRectF(0, 0, x0, height()), background.darker(130));
    p.fillRect(QRectF(x1, 0, width() - x1, height()), background.darker(130));

    // Grid with labels.
    const QColor grid(62, 62, 68);
    const QColor label(150, 150, 160);
    const double step = m_axis->tickStep(60);
    for (double f = std::floor(m_axis->frameAt(0, this) / step) * step;
         m_axis->x(f, this) < width();
         f += step) {
        const double x = m_axis->x(f, this);
        p.setPen(grid);
        p.drawLine(QPointF(x, 0), QPointF(x, height()));
        p.setPen(label);
        p.drawText(QPointF(x + 2, height() - 4), QString::number(f));
    }
    const double vstep = niceStep(40 / m_pixelsPerValue);
    for (double v = std::floor(valueAt(height()) / vstep) * vstep; y(v) > 0; v += vstep) {
        p.setPen(grid);
        p.drawLine(QPointF(0, y(v)), QPointF(width(), y(v)));
        p.setPen(label);
        // Summed steps leave rounding noise where the label should read 0.
        p.drawText(QPointF(2, y(v) - 2), QString::number(std::abs(v) < vstep * 1e-6 ? 0.0 : v));
    }

    // Current frame.
    p.setPen(QPen(QColor(70, 130, 230), 2));
    const double xf = m_axis->x(m_document->frame(), this);
    p.drawLine(QPointF(xf, 0), QPointF(xf, height()));

    p.setRenderHint(QPainter::Antialiasing);
    // Curves: one sample per pixel column, straight from the channel's own evaluation.
    for (const ChannelRef &ref : m_channels) {
        const QColor color = colorOf(ref);
        if (ref.dof == Dof::Rotation) {
            // A rotation shows as its keys along the bottom edge.
            const Ball *ball = m_document->graph().find(ref.ballId);
            if (!ball)
                continue;
            p.setPen(QPen(color, 1));
            p.setBrush(color);
            for (const QuatChannel::Key &k : ball->rotation.keys()) {
                const double x = m_axis->x(k.frame, this);
                const QPointF d[] = {{x, height() - 22.0},
                                     {x + 5, height() - 17.0},
                                     {x, height() - 12.0},
                                     {x - 5, height() - 17.0}};
                p.drawPolygon(d, 4);
            }
            continue;
        }
        const Channel *c = channel(ref);
        if (!c)
            continue;
        QPainterPath path;
        for (int x = 0; x <= width(); ++x) {
            const QPointF point(x, y(c->evaluate(m_axis->frameAt(x, this))));
            if (x == 0)
                path.moveTo(point);
            else
                path.lineTo(point);
        }
        QPen pen(color, 2);
        if (isLocked(ref))
            pen.setStyle(Qt::DashLine);
        p.setPen(pen);
        p.setBrush(Qt::NoBrush);
        p.drawPath(path);
    }

    // Keys and the handles of selected keys.
    for (const ChannelRef &ref : m_channels) {
        const Channel *c = channel(ref);
        if (!c)
            continue;
        for (int i = 0; i < int(c->keys().size()); ++i) {
            const QPointF key = pointOf({ref, i, Part::Key});
            if (showsHandles(ref, i)) {
                for (Part part : {Part::LeftHandle, Part::RightHandle}) {
                    const QPointF h = pointOf({ref, i, part});
                    const bool selected = m_selection.count({ref, i, part}) != 0;
                    p.setPen(QPen(QColor(200, 200, 200), 1));
                    p.drawLine(key, h);
                    p.setBrush(selected ? QColor(255, 190, 60) : QColor(30, 30, 30));
                    p.drawEllipse(h, 3.5, 3.5);
                }
            }
            const bool selected = m_selection.count({ref, i, Part::Key}) != 0;
            p.setPen(QPen(Qt::black, 1));
            p.setBrush(selected ? QColor(255, 190, 60) : QColor(235, 235, 235));
            p.drawRect(QRectF(key.x() - kKeySize, key.y() - kKeySize, 2 * kKeySize, 2 * kKeySize));
        }
    }

    if (m_gesture == Gesture::Box) {
        p.setRenderHint(QPainter::Antialiasing, false);
        p.setPen(QPen(QColor(220, 220, 220), 1, Qt::DashLine));
        p.setBrush(QColor(255, 255, 255, 25));
        p.drawRect(QRectF(m_pressPos, m_lastPos).normalized());
    }
}

} // namespace nereid
