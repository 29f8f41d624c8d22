#pragma once

#include "skin/sampling.h"

#include <vector>

namespace nereid {

// Rounds of repulsion the pipeline runs. A second round left the meshes no better (of the
// random creatures, seeds 200-299 and example frames, 336 / 165 / 83 met every bound with two
// rounds, 341 / 165 / 81 with one) and cost the octopus 6 ms.
inline constexpr int kRepulsionRounds = 1;

// The paper's first remedy: samples near seams (where two primitives' lattices meet) repel
// their neighbours within one spacing, moving in their tangent plane and staying on their own
// primitive; a move that would put a sample under another primitive is not taken. Crease
// samples do not move. `iterations` rounds; each is O(n log n).
void relaxSamples(const SkinSolid &solid, std::vector<SkinSample> &samples, int iterations);

} // namespace nereid
