#pragma once

#include "skin/ballpivoting.h"

#include <Eigen/Core>

#include <vector>

namespace nereid {

// What closeHoles() did.
struct HoleStats
{
    int loops = 0;           // boundary loops found (after splitting at pinched vertices)
    int facesAdded = 0;
    int removedPieces = 0;   // tiny disconnected pieces dropped (stray seed triangles)
    int unclosed = 0;        // loops it could not close without breaking manifoldness
};

// Closes every hole that ball pivoting left. Boundary loops are walked along the missing
// directed edges, split at repeated (pinched) vertices into simple loops, and each is filled by
// ear clipping: always the ear of smallest angle whose triangle faces the loop's outward side
// and whose new edge does not already exist. Every ear shortens a loop by one, so the pass
// terminates in at most (boundary edges) steps; a loop with no admissible ear is left open and
// counted in `unclosed` (the mesh is then reported not watertight, never patched over).
// Pieces with fewer than `minPieceFaces` faces are removed first. `points` are world positions.
HoleStats closeHoles(const std::vector<Eigen::Vector3d> &points, std::vector<SkinFace> &faces,
                     int minPieceFaces = 8);

} // namespace nereid
