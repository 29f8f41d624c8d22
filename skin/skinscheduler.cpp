#include "skin/skinscheduler.h"

#include "skin/buildskin.h"

#include <QMetaObject>

namespace nereid {

SkinScheduler::SkinScheduler(QObject *parent)
    : QObject(parent)
{
    qRegisterMetaType<std::shared_ptr<const nereid::SkinMesh>>();
    m_pool.setMaxThreadCount(1);
    m_pool.setObjectName(QStringLiteral("SkinScheduler"));
}

SkinScheduler::~SkinScheduler()
{
    {
        std::lock_guard lock(m_mutex);
        m_shuttingDown = true;
        m_pending.reset();
        if (m_cancel)
            m_cancel->store(true);
    }
    m_pool.waitForDone();
}

quint64 SkinScheduler::request(SkinInput snapshot, SkinOptions options)
{
    const quint64 generation = ++m_latest;
    bool start = false;
    {
        std::lock_guard lock(m_mutex);
        if (m_pending)
            m_cancelled.fetch_add(1); // superseded before it started
        m_pending = Job{std::move(snapshot), options, generation};
        if (m_cancel)
            m_cancel->store(true); // the running build is stale now
        if (!m_running) {
            m_running = true;
            start = true;
        }
    }
    if (start)
        m_pool.start([this] { work(); });
    return generation;
}

void SkinScheduler::waitForIdle()
{
    std::unique_lock lock(m_mutex);
    m_idle.wait(lock, [this] { return !m_running && !m_pending; });
}

void SkinScheduler::work()
{
    while (true) {
        Job job;
        std::shared_ptr<std::atomic<bool>> cancel;
        {
            std::lock_guard lock(m_mutex);
            if (!m_pending || m_shuttingDown) {
                m_running = false;
                m_cancel.reset();
                m_idle.notify_all();
                return;
            }
            job = std::move(*m_pending);
            m_pending.reset();
            cancel = std::make_shared<std::atomic<bool>>(false);
            m_cancel = cancel;
        }
        // Over an animation or a drag alpha hardly moves: the last one spares the coarse guess.
        if (job.options.preserveVolume && job.options.alphaHint <= 0)
            job.options.alphaHint = m_lastAlpha;
        const quint64 generation = job.generation;
        const auto shown = [this, generation, &cancel](SkinMesh provisional) {
            if (cancel->load())
                return; // stale already
            auto result = std::make_shared<const SkinMesh>(std::move(provisional));
            QMetaObject::invokeMethod(
                this,
                [this, result, generation] { deliverProvisional(result, generation); },
                Qt::QueuedConnection);
        };
        auto mesh
            = std::make_shared<SkinMesh>(buildSkin(job.input, job.options, cancel.get(), shown));
        if (!mesh->cancelled && mesh->watertight && job.options.preserveVolume)
            m_lastAlpha = mesh->alpha;
        if (cancel->load() || mesh->cancelled) {
            m_cancelled.fetch_add(1);
            continue;
        }
        std::shared_ptr<const SkinMesh> result = std::move(mesh);
        QMetaObject::invokeMethod(
            this,
            [this, result, generation] { deliver(result, generation); },
            Qt::QueuedConnection);
    }
}

void SkinScheduler::deliver(std::shared_ptr<const SkinMesh> mesh, quint64 generation)
{
    if (generation <= m_delivered)
        return; // a newer mesh is already out
    m_delivered = generation;
    emit meshReady(std::move(mesh), generation);
}

void SkinScheduler::deliverProvisional(std::shared_ptr<const SkinMesh> mesh, quint64 generation)
{
    if (generation <= m_delivered)
        return; // its final mesh, or a newer one, is already out
    emit provisionalMeshReady(std::move(mesh), generation);
}

} // namespace nereid
