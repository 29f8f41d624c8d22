#include "skin/workerpool.h"

#include "skin/parallel.h"

#include <array>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <thread>

namespace nereid {

namespace {

using Clock = std::chrono::steady_clock;

// Jobs open at once, at most (a job inside a task takes a second slot; one finding none runs on
// its caller alone).
constexpr std::size_t kSlots = 8;
// How long an idle worker keeps looking for a job before it sleeps: the serial stretches between
// the loops of one build are a few milliseconds long.
constexpr auto kLookFor = std::chrono::milliseconds(10);

// A job's place. `state` packs the workers inside (its low bits), whether the job is open to
// more of them, and a generation counted up at every job, so a worker that read the state of an
// earlier job fails to join. The slots live as long as the pool: a worker late for a job touches
// only `state`, and reads the job's fields only once it has joined an open job.
struct Slot
{
    static constexpr std::uint64_t kInside = (std::uint64_t(1) << 16) - 1;
    static constexpr std::uint64_t kOpen = std::uint64_t(1) << 16;
    static constexpr int kGenerationShift = 17;

    std::atomic<std::uint64_t> state{0};
    std::atomic<bool> taken{false}; // a caller owns the slot
    void (*call)(void *, std::size_t, int) = nullptr;
    void *context = nullptr;
    std::size_t count = 0;
    int participants = 1;
    std::atomic<std::size_t> next{0}; // the next task to hand out
    std::atomic<int> ids{1};          // the next worker number to hand out
};

// Runs tasks of `slot`'s job if it is open and has some left; true if it ran any.
bool helpWith(Slot &slot)
{
    std::uint64_t state = slot.state.load(std::memory_order_acquire);
    do {
        if (!(state & Slot::kOpen))
            return false;
    } while (!slot.state.compare_exchange_weak(
        state, state + 1, std::memory_order_acq_rel, std::memory_order_acquire));
    bool ran = false;
    const int id = slot.ids.fetch_add(1, std::memory_order_relaxed);
    if (id < slot.participants)
        for (std::size_t task = slot.next.fetch_add(1, std::memory_order_relaxed);
             task < slot.count;
             task = slot.next.fetch_add(1, std::memory_order_relaxed)) {
            slot.call(slot.context, task, id);
            ran = true;
        }
    slot.state.fetch_sub(1, std::memory_order_release);
    return ran;
}

class WorkerPool
{
public:
    static WorkerPool &instance()
    {
        // Never destroyed: the workers sleep on at exit, and no job outlives its caller.
        static WorkerPool *const pool = new WorkerPool(skinThreads() - 1);
        return *pool;
    }

    int workers() const { return m_workers; }

    // A free slot, now the caller's; nullptr if every one is taken.
    Slot *take()
    {
        for (Slot &slot : m_slots) {
            bool expected = false;
            if (slot.taken.compare_exchange_strong(expected, true, std::memory_order_acquire))
                return &slot;
        }
        return nullptr;
    }

    // Opens `slot`'s job (its fields set) to the workers.
    void open(Slot &slot)
    {
        const std::uint64_t generation
            = (slot.state.load(std::memory_order_relaxed) >> Slot::kGenerationShift) + 1;
        slot.state.store((generation << Slot::kGenerationShift) | Slot::kOpen,
                         std::memory_order_release);
        m_epoch.fetch_add(1, std::memory_order_seq_cst);
        if (m_sleepers.load(std::memory_order_seq_cst) > 0) {
            { // a worker between its last look and its wait sees the epoch moved
                const std::lock_guard<std::mutex> lock(m_mutex);
            }
            m_wake.notify_all();
        }
    }

    // Closes `slot`'s job, waits for the workers still inside it (helping with other jobs
    // meanwhile) and frees the slot.
    void close(Slot &slot)
    {
        slot.state.fetch_and(~Slot::kOpen, std::memory_order_acq_rel);
        while (slot.state.load(std::memory_order_acquire) & Slot::kInside) {
            bool helped = false;
            for (Slot &other : m_slots)
                if (&other != &slot)
                    helped = helpWith(other) || helped;
            if (!helped)
                std::this_thread::yield();
        }
        slot.taken.store(false, std::memory_order_release);
    }

private:
    explicit WorkerPool(int workers)
        : m_workers(std::max(0, workers))
    {
        for (int w = 0; w < m_workers; ++w)
            std::thread([this] { work(); }).detach();
    }

    void work()
    {
        auto idleSince = Clock::now();
        for (;;) {
            const std::uint64_t epoch = m_epoch.load(std::memory_order_seq_cst);
            bool ran = false;
            for (Slot &slot : m_slots)
                ran = helpWith(slot) || ran;
            const auto now = Clock::now();
            if (ran) {
                idleSince = now;
                continue;
            }
            if (now - idleSince < kLookFor) {
                std::this_thread::yield();
                continue;
            }
            std::unique_lock<std::mutex> lock(m_mutex);
            m_sleepers.fetch_add(1, std::memory_order_seq_cst);
            m_wake.wait(lock, [&] { return m_epoch.load(std::memory_order_seq_cst) != epoch; });
            m_sleepers.fetch_sub(1, std::memory_order_seq_cst);
            idleSince = Clock::now();
        }
    }

    const int m_workers;
    std::array<Slot, kSlots> m_slots;
    std::atomic<std::uint64_t> m_epoch{0}; // counts the jobs opened
    std::atomic<int> m_sleepers{0};
    std::mutex m_mutex;
    std::condition_variable m_wake;
};

} // namespace

void runOnWorkers(std::size_t count,
                  int participants,
                  void (*call)(void *context, std::size_t task, int worker),
                  void *context)
{
    const auto alone = [&] {
        for (std::size_t task = 0; task < count; ++task)
            call(context, task, 0);
    };
    if (count <= 1 || participants <= 1) {
        alone();
        return;
    }
    WorkerPool &pool = WorkerPool::instance();
    Slot *slot = pool.workers() > 0 ? pool.take() : nullptr;
    if (!slot) {
        alone();
        return;
    }
    slot->call = call;
    slot->context = context;
    slot->count = count;
    slot->participants = participants;
    slot->next.store(0, std::memory_order_relaxed);
    slot->ids.store(1, std::memory_order_relaxed);
    pool.open(*slot);
    for (std::size_t task = slot->next.fetch_add(1, std::memory_order_relaxed); task < count;
         task = slot->next.fetch_add(1, std::memory_order_relaxed))
        call(context, task, 0);
    pool.close(*slot);
}

} // namespace nereid
