#pragma once

#include "skin/neighbourlists.h"
#include "skin/sampling.h"

#include <array>
#include <atomic>
#include <vector>

namespace nereid {

using SkinFace = std::array<int, 3>; // vertex indices, counter-clockwise seen from outside

// Statistics of one ball-pivoting run.
struct PivotStats
{
    int seeds = 0;         // seed triangles (one per connected piece of surface)
    int pivots = 0;        // front edges pivoted
    int boundaryEdges = 0; // front edges where the ball found no admissible sample
};

// The samples each sample's pivots look among: those within two first-pass ball radii.
NeighbourLists pivotNeighbours(const std::vector<SkinSample> &samples,
                               const std::vector<Eigen::Vector3d> &points,
                               double radiusFactor);

// Ball pivoting (Bernardini et al. 1999; the paper's "ball rolling") over the samples.
// The ball radius for a front edge (a, b) is radiusFactor * max(spacing_a, spacing_b) (world
// units). Seeds start at the unused sample of largest z; a seed ball must be empty and its centre
// outside the solid. Every directed edge is used by at most one face, so edges are never shared
// by more than two faces and orientation is consistent; the result may still have holes and
// pinched vertices, which closeHoles() repairs. Large sample sets are cut into slabs whose first
// pass runs on all cores before one pivoter joins them (the same faces up to the order of ties).
// `points` are the samples' positions and `neighbours` their pivotNeighbours(). Returns faces
// over sample indices, or nothing if cancelled.
std::vector<SkinFace> pivotBall(const std::vector<SkinSample> &samples,
                                const std::vector<Eigen::Vector3d> &points,
                                const NeighbourLists &neighbours,
                                const SkinSolid &solid,
                                double radiusFactor,
                                PivotStats *stats = nullptr,
                                const std::atomic<bool> *cancel = nullptr);

} // namespace nereid
