#pragma once

namespace nereid {

/// Makes glibc keep freed heap memory in the process for reuse instead of handing it back to the
/// kernel, which would have every new block's pages faulted in and zeroed again. Two users make
/// and free tens of megabytes over and over: Mesa's software OpenGL (llvmpipe, the renderer
/// without a GPU) its binning memory every frame (with glibc's default trimming, ~25 of the ~30 ms
/// the drawing thread spent per frame at 10 000 balls), and the skin its samples, indices and
/// meshes at every build. Harmless with a GPU. Call once, early in main().
void keepFreedHeapForReuse();

} // namespace nereid
