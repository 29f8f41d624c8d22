#pragma once

namespace nereid {

/// Keeps up to 64 MB of freed heap memory in the process for reuse instead of handing it back to
/// the kernel after every free. Mesa's software OpenGL (llvmpipe, the renderer without a GPU)
/// allocates and frees megabytes of binning memory each frame, and glibc's default trimming made
/// every frame fault those pages in again: at 10 000 balls that was ~25 of the ~30 ms the
/// drawing thread spent per frame. Harmless with a GPU. Call once, early in main().
void keepFreedHeapForReuse();

} // namespace nereid
