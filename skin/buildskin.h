#pragma once

#include "skin/skininput.h"
#include "skin/skinmesh.h"

#include <atomic>
#include <functional>

namespace nereid {

// The whole skin of spec section 6: sampling and repulsion at a first alpha, ball pivoting, hole
// closing, then (with preserveVolume) the alpha search moving the vertices with their
// primitives, and the checks that set `watertight`. Without alphaHint, alpha is first guessed
// from the solid's own volume (solidvolume.h). The surface is sampled and pivoted again at the
// alpha found if the moved mesh fails the checks or alpha moved far, and at slightly different
// sampling densities while no verified mesh keeps within 0.05 local radii of the solid
// (SkinMesh::standOff) with no triangle under 5 degrees, then once more with the primitives near
// where those passes missed sampled more finely (SkinSolid::detail()); the verified mesh that
// misses those bounds least is returned (SkinMesh::remeshes counts the extra passes). Returns a
// result with `cancelled` set (and an empty mesh) as soon as *cancel becomes true; safe to call
// from any thread. A creature farther from the origin than its own size is skinned about its
// centre and the mesh moved back, so it comes out as precise there as at the origin.
//
// `provisional`, if set, is called (on the calling thread) with each verified mesh that another
// pass will try to better, if it misses the bounds by less than any before it: a result with
// SkinMesh::provisional set, for an editor to show while the build goes on.
using ProvisionalSkin = std::function<void(SkinMesh)>;
SkinMesh buildSkin(const SkinInput &input,
                   const SkinOptions &options,
                   const std::atomic<bool> *cancel = nullptr,
                   const ProvisionalSkin &provisional = {});

} // namespace nereid
