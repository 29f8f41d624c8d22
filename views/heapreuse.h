#pragma once

namespace nereid {

/// Makes glibc keep freed heap memory in the process for reuse instead of handing it back to the
/// kernel, which would have every new block's pages faulted in and zeroed again. Two users make
/// and free tens of megabytes over and over: Mesa's software OpenGL (llvmpipe, the renderer
/// without a GPU) its binning memory every frame (with glibc's default trimming, ~25 of the ~30 ms
/// the drawing thread spent per frame at 10 000 balls), and the skin its samples, indices and
/// meshes at every build. It also asks for the first 60 MB the heap grows into to be backed by
/// transparent huge pages, so the first skin build in a process takes its memory in 2 MB faults
/// rather than 4 KB ones. Harmless with a GPU, and where huge pages are off. Call once, early in
/// main().
void keepFreedHeapForReuse();

/// For a process that builds skins and little else (the command line, the skin benchmarks): its
/// threads allocate from the one heap that keepFreedHeapForReuse() prepared (call that first)
/// instead of each from an arena of its own, whose fresh pages would be faulted in 4 KB at a
/// time. The editor leaves the renderer's threads their own arenas.
void shareHeapAcrossThreads();

} // namespace nereid
