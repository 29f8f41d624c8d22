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

// Ball pivoting on from an open mesh: `faces`, over some of the samples, with holes cut in it
// (where a mesh was taken out to be made again). The front starts as their edges without a twin,
// and the balls roll on from there into the holes over the samples no face uses, which may seed
// pieces of their own too; pivots and seeds look among the `neighbours` of the samples they start
// from only, so those of the samples far from the holes may be left empty. Returns the faces made
// (not `faces`), or nothing if cancelled.
std::vector<SkinFace> pivotIntoHoles(const std::vector<SkinSample> &samples,
                                     const std::vector<Eigen::Vector3d> &points,
                                     const NeighbourLists &neighbours,
                                     const SkinSolid &solid,
                                     double radiusFactor,
                                     const std::vector<SkinFace> &faces,
                                     PivotStats *stats = nullptr,
                                     const std::atomic<bool> *cancel = nullptr);

} // namespace nereid
