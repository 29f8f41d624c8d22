#pragma once

#include "skin/sampling.h"

#include <vector>

namespace nereid {

// The paper's first remedy: samples near seams (where two primitives' lattices meet) repel
// their neighbours within one spacing, moving in their tangent plane and staying on their own
// primitive; a move that would put a sample under another primitive is not taken. Crease
// samples do not move. `iterations` rounds; each is O(n log n).
void relaxSamples(const SkinSolid &solid, std::vector<SkinSample> &samples, int iterations);

} // namespace nereid
