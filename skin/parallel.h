#pragma once

#include "skin/workerpool.h"

#include <algorithm>
#include <cstddef>
#include <cstdlib>
#include <thread>

namespace nereid {

// Threads the skin pipeline may use for its data-parallel loops: the hardware's, at most 8;
// NEREID_SKIN_THREADS overrides it (1 runs everything on the calling thread).
inline int skinThreads()
{
    static const int threads = [] {
        if (const char *env = std::getenv("NEREID_SKIN_THREADS")) {
            const int n = std::atoi(env);
            if (n >= 1)
                return std::min(n, 64);
        }
        return std::clamp(int(std::thread::hardware_concurrency()), 1, 8);
    }();
    return threads;
}

// Runs task(t, worker) for t in [0, count) on up to `participants` threads: see runOnWorkers().
template<typename Task>
void runTasks(std::size_t count, int participants, Task &task)
{
    runOnWorkers(
        count,
        participants,
        [](void *context, std::size_t t, int worker) {
            (*static_cast<Task *>(context))(t, worker);
        },
        &task);
}

// Runs body(begin, end, chunk) over [0, n) cut into contiguous chunks, one per thread, with at
// least minChunk items each; the calling thread takes a chunk too and returns when all are done.
// Chunks never overlap, so a body that writes only items of its own range needs no locking.
// Returns the number of chunks used.
template<typename Body>
int parallelChunks(std::size_t n, std::size_t minChunk, Body &&body)
{
    const std::size_t byWork = std::max<std::size_t>(1, n / std::max<std::size_t>(1, minChunk));
    const int chunks = int(std::min<std::size_t>(std::size_t(skinThreads()), byWork));
    if (chunks <= 1) {
        body(std::size_t(0), n, 0);
        return 1;
    }
    const auto bound = [&](std::size_t c) { return n * c / std::size_t(chunks); };
    auto task = [&](std::size_t c, int) { body(bound(c), bound(c + 1), int(c)); };
    runTasks(std::size_t(chunks), chunks, task);
    return chunks;
}

// Runs body(task, worker) for every task in [0, count), handing the tasks out one by one to up
// to skinThreads() workers (worker 0 is the calling thread; each worker number is one thread's
// at a time), for work of uneven size. Returns the number of workers it may have used.
template<typename Body>
int parallelTasks(std::size_t count, Body &&body)
{
    const int workers = int(std::min<std::size_t>(std::size_t(skinThreads()), count));
    if (workers <= 1) {
        for (std::size_t t = 0; t < count; ++t)
            body(t, 0);
        return 1;
    }
    auto task = [&](std::size_t t, int worker) { body(t, worker); };
    runTasks(count, workers, task);
    return workers;
}

// Runs body(begin, end, block) over [0, n) cut into contiguous blocks of blockSize items (the
// last one shorter), handed out one by one to the workers. Blocks never overlap and are numbered
// in order. Returns the number of blocks.
template<typename Body>
std::size_t parallelBlocks(std::size_t n, std::size_t blockSize, Body &&body)
{
    blockSize = std::max<std::size_t>(1, blockSize);
    const std::size_t blocks = (n + blockSize - 1) / blockSize;
    parallelTasks(blocks, [&](std::size_t block, int) {
        body(block * blockSize, std::min(n, (block + 1) * blockSize), block);
    });
    return blocks;
}

// Runs `side` and `main` side by side (one after the other when the pipeline may use only one
// thread, or no worker is idle), and returns when both are done.
template<typename Side, typename Main>
void runSideBySide(Side &&side, Main &&main)
{
    auto task = [&](std::size_t t, int) {
        if (t == 0)
            main();
        else
            side();
    };
    runTasks(2, skinThreads(), task);
}

} // namespace nereid
