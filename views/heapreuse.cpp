#include "views/heapreuse.h"

#include <cstdlib> // defines __GLIBC__ on glibc systems

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace nereid {

void keepFreedHeapForReuse()
{
#if defined(__GLIBC__)
    // Sanitizer runtimes replace malloc and ignore this.
    mallopt(M_TRIM_THRESHOLD, 64 * 1024 * 1024);
#endif
}

} // namespace nereid
