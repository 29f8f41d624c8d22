#include "views/heapreuse.h"

#include <cstdlib> // defines __GLIBC__ on glibc systems

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace nereid {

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
#endif
}

} // namespace nereid
