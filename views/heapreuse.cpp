#include "views/heapreuse.h"

#include <cstddef>
#include <cstdint>
#include <cstdlib> // defines __GLIBC__ on glibc systems

#if defined(__GLIBC__)
#include <malloc.h>
#include <sys/mman.h>
#endif

namespace nereid {

namespace {
// The heap reserved for huge pages: two blocks under glibc's largest mmap threshold, so both come
// from the top of the heap. 60 MB holds a build of the octopus (peak about 47 MB).
constexpr std::size_t kReservedBlock = 30u << 20;
constexpr std::uintptr_t kHugePage = 2u << 20;
} // namespace

void keepFreedHeapForReuse()
{
#if defined(__GLIBC__)
    // Up to 64 MB of free memory stays at the top of the heap. Setting this turns off glibc's
    // own rising mmap threshold, so set that too: blocks up to 32 MB (the skin's largest arrays)
    // come from the heap rather than from fresh mappings. With the trim threshold alone a skin
    // build of the octopus faulted in about nine times the pages and took about 40% longer
    // (bench_skin: 490-520 ms against 355-375).
    // Sanitizer runtimes replace malloc and ignore both.
    mallopt(M_TRIM_THRESHOLD, 64 * 1024 * 1024);
    mallopt(M_MMAP_THRESHOLD, 32 * 1024 * 1024);
    // Grow the heap by two blocks, mark the span as wanting huge pages, and give it back to the
    // top of the heap (which the trim threshold keeps). Nothing in it is touched yet, so later
    // blocks there fault in 2 MB at a time: on a VM where a 4 KB fault cost 13 us, the octopus's
    // first build in a process faulted 6 900 times and took about 200 ms, against about 150 with
    // this and shareHeapAcrossThreads() (README, Performance).
    void *first = std::malloc(kReservedBlock);
    void *second = std::malloc(kReservedBlock);
    const auto a = reinterpret_cast<std::uintptr_t>(first);
    const auto b = reinterpret_cast<std::uintptr_t>(second);
    // Only where the two lie end to end (a chunk header apart), so the span is the heap's own.
    if (first && second && b > a && b - a < kReservedBlock + 64) {
        const std::uintptr_t begin = (a + kHugePage - 1) & ~(kHugePage - 1);
        const std::uintptr_t end = (b + kReservedBlock) & ~(kHugePage - 1);
        if (end > begin)
            madvise(reinterpret_cast<void *>(begin), end - begin, MADV_HUGEPAGE);
    }
    std::free(second);
    std::free(first);
#endif
}

void shareHeapAcrossThreads()
{
#if defined(__GLIBC__)
    mallopt(M_ARENA_MAX, 1);
#endif
}

} // namespace nereid
