#include "views/liveskin.h"

#include "skin/skinscheduler.h"
#include "views/skinsnapshot.h"

#include <cmath>

namespace nereid {

LiveSkin::LiveSkin(QObject *parent)
    : QObject(parent)
    , m_scheduler(new SkinScheduler(this))
{
    connect(m_scheduler, &SkinScheduler::meshReady, this, &LiveSkin::delivered);
    connect(m_scheduler, &SkinScheduler::provisionalMeshReady, this, &LiveSkin::delivered);
    m_settle.setSingleShot(true);
    m_settle.setInterval(kSettleMs);
    connect(&m_settle, &QTimer::timeout, this, [this] {
        if (m_enabled && m_requestedPreview)
            request();
    });
}

LiveSkin::~LiveSkin() = default;

void LiveSkin::setDocument(Document *document)
{
    if (m_document)
        m_document->disconnect(this);
    m_document = document;
    if (m_document) {
        connect(m_document, &Document::poseChanged, this, &LiveSkin::poseChanged);
        // Another setting gives another solid: the shown skin is stale.
        connect(m_document, &Document::preserveVolumeChanged, this, &LiveSkin::poseChanged);
    }
    poseChanged();
}

void LiveSkin::setEnabled(bool enabled)
{
    m_enabled = enabled;
    if (!m_enabled)
        m_settle.stop();
    else if (m_stale || m_requestedPreview)
        request();
}

void LiveSkin::setPreviewWhileEditing(bool on)
{
    m_previewWhileEditing = on;
    if (!on && m_enabled && m_requestedPreview)
        request(); // the full skin now, not after the burst
}

bool LiveSkin::isUpToDate() const
{
    return !m_stale && !m_requestedPreview && m_mesh && m_delivered == m_requested;
}

void LiveSkin::poseChanged()
{
    m_stale = true;
    const bool burst = m_sinceChange.isValid() && m_sinceChange.elapsed() < kBurstGapMs;
    m_sinceChange.start();
    if (m_enabled)
        request(burst && m_previewWhileEditing);
}

void LiveSkin::request(bool preview)
{
    if (!m_document || m_document->graph().isEmpty())
        return;
    SkinOptions options;
    options.preserveVolume = m_document->preserveVolume();
    // A preview takes the first verified mesh of a coarser sampling; the full skin follows
    // when the pose has rested (each new preview puts that off).
    options.resolution = preview ? kPreviewResolution : 1.0;
    options.retryForBounds = !preview;
    m_requestedPreview = preview;
    if (preview)
        m_settle.start();
    else
        m_settle.stop();
    // Starting from the last alpha spares the coarse estimate: poses change little at a time.
    if (options.preserveVolume && m_mesh && !m_mesh->cancelled)
        options.alphaHint = m_mesh->alpha;
    m_requestedPreservesVolume = options.preserveVolume;
    m_requested
        = m_scheduler->request(skinInputFromPose(m_document->graph(), m_document->pose()), options);
    m_stale = false;
}

void LiveSkin::delivered(std::shared_ptr<const SkinMesh> mesh, quint64 generation)
{
    if (!mesh || mesh->cancelled)
        return;
    m_mesh = mesh;
    // A provisional mesh is shown, but the pose's build goes on: not up to date yet.
    if (!mesh->provisional)
        m_delivered = generation;
    if (generation == m_requested)
        m_preserveVolume = m_requestedPreservesVolume;
    const QString volume = m_preserveVolume
                               ? tr("volume %1% of the balls'")
                                     .arg(100 * mesh->volume / mesh->targetVolume, 0, 'f', 1)
                               : tr("volume not preserved");
    QString summary = (mesh->resolution < 1 ? tr("Skin preview: %1 vertices, %2 faces, %3, %4")
                                            : tr("Skin: %1 vertices, %2 faces, %3, %4"))
                          .arg(mesh->mesh.n_vertices())
                          .arg(mesh->mesh.n_faces())
                          .arg(mesh->watertight ? tr("watertight") : tr("NOT watertight"))
                          .arg(volume);
    if (std::isfinite(mesh->standOff))
        summary += tr(", deviation ≤ %1% of the local radius")
                       .arg(100 * mesh->standOff, 0, 'f', mesh->standOff < 0.1 ? 1 : 0);
    summary += mesh->provisional
                   ? tr(", %1 ms; sampling again for a closer fit…").arg(qRound(mesh->ms))
                   : tr(", %1 ms").arg(qRound(mesh->ms));
    emit skinReady(skinGeometry(mesh->mesh), summary);
}

} // namespace nereid
