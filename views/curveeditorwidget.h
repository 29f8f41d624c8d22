#pragma once

#include "model/commands/channeledits.h"
#include "model/document.h"

#include <QPointer>
#include <QWidget>

#include <functional>
#include <map>
#include <set>

namespace nereid {

class TimeAxis;

/// The curve editor's plot: the F-curves of the shown channels painted directly (one colour
/// each, sampled per pixel column from Channel::evaluate), their keys, and the Bézier handles of
/// selected keys. Click and box select (Shift adds), drag keys and handles (whole frames unless
/// Alt is held; one undo step per drag), Ctrl+click on a curve or I inserts a key, X/Delete
/// deletes, Ctrl+C/Ctrl+V copy and paste at the current frame, T and V open the interpolation and
/// handle menus, Shift+E toggles cyclic extrapolation, Home frames all and F the selection.
/// Wheel zooms both axes (Ctrl: time only, Shift: values only), a middle drag pans.
class CurveEditorWidget : public QWidget
{
    Q_OBJECT

public:
    /// Which part of a key a selection entry or a hit means.
    enum class Part { Key, LeftHandle, RightHandle };
    struct KeyPoint
    {
        ChannelRef channel;
        int index = -1;
        Part part = Part::Key;
        auto operator<=>(const KeyPoint &) const = default;
    };

    explicit CurveEditorWidget(TimeAxis *axis, QWidget *parent = nullptr);
    void setDocument(Document *document);

    /// The channels drawn (visible ones), and which of them are locked (not editable).
    void setChannels(std::vector<ChannelRef> shown, std::set<ChannelRef> locked);
    const std::vector<ChannelRef> &channels() const { return m_channels; }
    /// The colour a channel is drawn in.
    static QColor channelColor(const ChannelRef &ref, int ballIndex);
    QColor colorOf(const ChannelRef &ref) const;

    const std::set<KeyPoint> &selection() const { return m_selection; }
    void setSelection(std::set<KeyPoint> selection);

    // View transforms: widget y of a value and back; x uses the shared TimeAxis.
    double y(double value) const;
    double valueAt(double y) const;
    QPointF pointOf(const KeyPoint &point) const;
    void setValueRange(double bottom, double top);

    // The commands behind the keys (public for the menus and the tests).
    void insertKeysAtCurrentFrame();
    void deleteSelectedKeys();
    void copySelectedKeys();
    void pasteKeys();
    void setSelectedInterpolation(Interpolation interp);
    void setSelectedHandleType(HandleType type);
    void toggleExtrapolation();
    void frameAll();
    void frameSelected();

protected:
    bool event(QEvent *event) override;
    void paintEvent(QPaintEvent *event) override;
    void mousePressEvent(QMouseEvent *event) override;
    void mouseMoveEvent(QMouseEvent *event) override;
    void mouseReleaseEvent(QMouseEvent *event) override;
    void wheelEvent(QWheelEvent *event) override;
    void keyPressEvent(QKeyEvent *event) override;

private:
    enum class Gesture { None, Box, MoveKeys, MoveHandle, Pan };

    const Channel *channel(const ChannelRef &ref) const;
    bool isLocked(const ChannelRef &ref) const { return m_locked.count(ref) != 0; }
    bool showsHandles(const ChannelRef &ref, int index) const;
    std::optional<KeyPoint> hit(const QPointF &pos) const;
    /// The editable shown channel whose curve passes nearest \a pos (within a few pixels).
    std::optional<ChannelRef> curveAt(const QPointF &pos) const;
    void pruneSelection();
    void dragTo(const QPointF &pos, Qt::KeyboardModifiers modifiers);
    void fitValues(const std::vector<std::pair<double, double>> &points, bool fitTime);
    void perform(const EditResult &edit, const QString &text, int mergeKey = -1);
    /// Applies \a edit to each selected key (with \a keysOnly, not to keys picked by a handle)
    /// of the unlocked channels, as one undo step named \a text.
    void editSelectedKeys(bool keysOnly,
                          const std::function<void(Key &)> &edit,
                          const QString &text);
    void showMenu(bool interpolation);

    TimeAxis *m_axis;
    QPointer<Document> m_document;
    std::vector<ChannelRef> m_channels;
    std::set<ChannelRef> m_locked;
    std::set<KeyPoint> m_selection;
    double m_valueCenter = 0;
    double m_pixelsPerValue = 2;

    Gesture m_gesture = Gesture::None;
    QPointF m_pressPos;
    QPointF m_lastPos;
    KeyPoint m_grabbed;
    std::map<ChannelRef, Channel> m_dragStart; ///< the edited channels as the drag began
    int m_mergeKey = 0;

    /// Copied keys: channel, frame offset from the first copied key, and the key.
    std::vector<std::pair<ChannelRef, Key>> m_clipboard;
};

} // namespace nereid
