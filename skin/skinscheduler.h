#pragma once

#include "skin/skininput.h"
#include "skin/skinmesh.h"

#include <QObject>
#include <QThreadPool>

#include <atomic>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <optional>

namespace nereid {

// Keeps the skin of the current pose up to date on a worker thread. request() copies an
// immutable snapshot, never blocks and returns its generation; a burst of requests is coalesced
// (only the newest pending one is built next) and the build in progress is cancelled when a
// newer request arrives. Results arrive through a queued meshReady() in the scheduler's thread,
// in increasing generation order; older results are dropped, and the newest request is always
// delivered last. While a build samples again for a mesh closer to the solid, the verified mesh
// it already has comes out through provisionalMeshReady(), so an edit shows at once; those are
// dropped once that generation's or a newer final mesh is out. The destructor cancels and
// waits for the worker.
class SkinScheduler : public QObject
{
    Q_OBJECT

public:
    explicit SkinScheduler(QObject *parent = nullptr);
    ~SkinScheduler() override;

    quint64 request(SkinInput snapshot, SkinOptions options = {});
    // The newest generation requested so far (0: none).
    quint64 latestGeneration() const { return m_latest.load(); }
    // The generation of the last mesh delivered (0: none).
    quint64 deliveredGeneration() const { return m_delivered; }
    // Builds that were cancelled or superseded before delivery.
    int cancelledCount() const { return m_cancelled.load(); }
    // Blocks until no build is pending or running (for tests and shutdown).
    void waitForIdle();

signals:
    void meshReady(std::shared_ptr<const nereid::SkinMesh> mesh, quint64 generation);
    // A verified mesh of `generation` (SkinMesh::provisional set) while its build goes on; its
    // meshReady() follows unless a newer request cancels it.
    void provisionalMeshReady(std::shared_ptr<const nereid::SkinMesh> mesh, quint64 generation);

private:
    struct Job
    {
        SkinInput input;
        SkinOptions options;
        quint64 generation = 0;
    };
    void work();
    void deliver(std::shared_ptr<const SkinMesh> mesh, quint64 generation);
    void deliverProvisional(std::shared_ptr<const SkinMesh> mesh, quint64 generation);

    QThreadPool m_pool;
    std::mutex m_mutex;
    std::condition_variable m_idle;
    std::optional<Job> m_pending;                // guarded by m_mutex
    std::shared_ptr<std::atomic<bool>> m_cancel; // of the running build, guarded by m_mutex
    bool m_running = false;                      // guarded by m_mutex
    bool m_shuttingDown = false;                 // guarded by m_mutex
    std::atomic<quint64> m_latest{0};
    std::atomic<int> m_cancelled{0};
    quint64 m_delivered = 0; // scheduler thread only
    double m_lastAlpha = 0;  // worker thread only: alpha of the last mesh built
};

} // namespace nereid
