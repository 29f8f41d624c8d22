#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <cstdlib>
#include <thread>
#include <vector>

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

// Runs body(begin, end, chunk) over [0, n) cut into contiguous chunks, one per thread, with at
// least minChunk items each; the calling thread takes chunk 0 and returns when all are done.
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
    const auto bound = [&](int c) { return n * std::size_t(c) / std::size_t(chunks); };
    std::vector<std::thread> workers;
    workers.reserve(std::size_t(chunks - 1));
    for (int c = 1; c < chunks; ++c)
        workers.emplace_back([&body, &bound, c] { body(bound(c), bound(c + 1), c); });
    body(bound(0), bound(1), 0);
    for (auto &w : workers)
        w.join();
    return chunks;
}

// Runs body(task, worker) for every task in [0, count), handing the tasks out one by one to up
// to skinThreads() workers (worker 0 is the calling thread), for work of uneven size.
// Returns the number of workers used.
template<typename Body>
int parallelTasks(std::size_t count, Body &&body)
{
    const int workers = int(std::min<std::size_t>(std::size_t(skinThreads()), count));
    if (workers <= 1) {
        for (std::size_t t = 0; t < count; ++t)
            body(t, 0);
        return 1;
    }
    std::atomic<std::size_t> next{0};
    const auto run = [&](int worker) {
        for (std::size_t t = next.fetch_add(1, std::memory_order_relaxed); t < count;
             t = next.fetch_add(1, std::memory_order_relaxed))
            body(t, worker);
    };
    std::vector<std::thread> threads;
    threads.reserve(std::size_t(workers - 1));
    for (int w = 1; w < workers; ++w)
        threads.emplace_back(run, w);
    run(0);
    for (auto &t : threads)
        t.join();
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

// Runs `side` on a thread of its own while the calling thread runs `main` (one after the other
// when the pipeline may use only one thread), and returns when both are done.
template<typename Side, typename Main>
void runSideBySide(Side &&side, Main &&main)
{
    if (skinThreads() <= 1) {
        side();
        main();
        return;
    }
    std::thread worker(side);
    main();
    worker.join();
}

} // namespace nereid
