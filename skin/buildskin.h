#pragma once

#include "skin/skininput.h"
#include "skin/skinmesh.h"

#include <atomic>

namespace nereid {

// The whole skin of spec section 6: sampling and repulsion at a first alpha, ball pivoting, hole
// closing, then (with preserveVolume) the alpha search moving the vertices with their
// primitives, and the checks that set `watertight`. Without alphaHint, alpha is first guessed
// from the solid's own volume (solidvolume.h). If the moved mesh fails the checks, the surface is sampled and pivoted once more
// at the alpha found, and while no mesh has passed, up to twice more at a slightly different
// sampling density (SkinMesh::remeshes counts the extra passes). Returns a result with `cancelled` set (and an empty mesh) as soon
// as *cancel becomes true; safe to call from any thread.
SkinMesh buildSkin(const SkinInput &input,
                   const SkinOptions &options,
                   const std::atomic<bool> *cancel = nullptr);

} // namespace nereid
