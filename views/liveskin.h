#pragma once

#include "model/document.h"
#include "views/viewportrenderer.h"

#include <QElapsedTimer>
#include <QObject>
#include <QPointer>
#include <QTimer>

#include <memory>

namespace nereid {

class SkinScheduler;
struct SkinMesh;

/// Keeps a skin of the document's current pose on its way: while enabled, every pose change
/// sends a snapshot to a SkinScheduler (which coalesces bursts and cancels stale builds on its
/// worker thread) and each delivered mesh comes out as geometry for the viewport, a provisional
/// one too (shown while the build samples again for a closer fit). Never blocks.
/// Builds with the document's preserve_volume setting, and rebuilds when it changes. While the
/// pose changes in quick succession (a drag, playback) it builds quicker previews at a coarser
/// sampling, and the full skin once the pose rests.
class LiveSkin : public QObject
{
    Q_OBJECT

public:
    explicit LiveSkin(QObject *parent = nullptr);
    ~LiveSkin() override;

    void setDocument(Document *document);
    /// Builds only while enabled (a view shows the skin); enabling requests a stale skin.
    void setEnabled(bool enabled);
    bool isEnabled() const { return m_enabled; }

    /// The newest mesh delivered (nullptr: none yet), and whether it is the current pose's final
    /// one (not a provisional mesh, nor an older pose's).
    std::shared_ptr<const SkinMesh> mesh() const { return m_mesh; }
    bool isUpToDate() const;
    /// Whether mesh() was built with the document's preserve_volume on (its alpha searched so
    /// the volume matches the balls'); the skin follows that setting as it changes.
    bool meshPreservesVolume() const { return m_preserveVolume; }
    SkinScheduler *scheduler() const { return m_scheduler; }

    /// Whether pose changes in quick succession get previews (on by default): built at
    /// kPreviewResolution, with the first verified mesh, in about half the time of the full skin.
    void setPreviewWhileEditing(bool on);
    bool previewsWhileEditing() const { return m_previewWhileEditing; }
    /// Whether the newest request is a preview: a burst of pose changes is under way, or its
    /// full skin is yet to be asked for.
    bool isPreviewing() const { return m_requestedPreview; }

    /// The previews' sampling resolution (SkinOptions::resolution; the full skin's is 1).
    static constexpr double kPreviewResolution = 0.7;
    /// Pose changes closer together than this are a burst (a drag or playback)...
    static constexpr int kBurstGapMs = 300;
    /// ...which has ended once the pose has rested this long: the full skin follows.
    static constexpr int kSettleMs = 250;
    /// Another rest than kSettleMs (a test's, so that a slow build's preview has time to come).
    void setSettleMs(int ms) { m_settle.setInterval(ms); }

signals:
    /// A new mesh arrived; \a summary says its size, verdict, deviation and build time, and
    /// whether a closer mesh of the same pose is on its way.
    void skinReady(std::shared_ptr<const nereid::SkinGeometry> geometry, const QString &summary);

private:
    void poseChanged();
    void request(bool preview = false);
    void delivered(std::shared_ptr<const SkinMesh> mesh, quint64 generation);

    QPointer<Document> m_document;
    SkinScheduler *m_scheduler;
    std::shared_ptr<const SkinMesh> m_mesh;
    bool m_enabled = false;
    bool m_stale = true;
    bool m_preserveVolume = true;
    bool m_requestedPreservesVolume = true;
    quint64 m_requested = 0;
    quint64 m_delivered = 0;
    bool m_previewWhileEditing = true;
    bool m_requestedPreview = false; // the newest request was a preview
    QElapsedTimer m_sinceChange;     // since the last pose change
    QTimer m_settle;                 // the full skin after a burst
};

} // namespace nereid
