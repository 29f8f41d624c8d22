#pragma once

#include "skin/ballpivoting.h"
#include "skin/meshrefine.h"
#include "skin/sampling.h"
#include "skin/solid.h"

#include <Eigen/Core>

#include <atomic>
#include <vector>

namespace nereid {

// Mends a closed mesh where its measures found it beyond the bounds, at the points `off` (points
// of the solid the mesh passes too far from, or points of the mesh too far from the solid), in
// place of sampling and pivoting it all again: the mesh is refined finer around each point (its
// vertices within a few spacings of one take half their spacing, so refinement splits the faces
// there), and the solid's point nearest each goes into it. Refinement runs twice: the first run
// splits, the second puts in the points no face was fine enough to take at first. As with
// refineMesh() every step keeps the mesh a closed, oriented 2-manifold that does not cross
// itself; `samples` and `points` are parallel (the samples at the solid's alpha), and new
// vertices are appended to both. The new samples carry the shorter spacing too.
RefineStats refineWhereOff(const SkinSolid &solid,
                           std::vector<SkinSample> &samples,
                           std::vector<Eigen::Vector3d> &points,
                           std::vector<SkinFace> &faces,
                           const std::vector<Eigen::Vector3d> &off,
                           double resolution,
                           const std::atomic<bool> *cancel = nullptr);

// Holes cut round points beyond the bounds, to be meshed again (pivotIntoHoles()), and the
// samples to mesh them over.
struct PatchCut
{
    std::vector<SkinFace> kept;    // the faces outside the holes
    std::vector<SkinSample> fresh; // samples of the solid inside the holes
};
// Cuts a hole round each point of `off`: the faces with a corner within kPatchReach of its
// spacings of one (times `reachFactor`) go. The solid is sampled again, finer near the points
// (sampleFinerNear() by `detailStep`, taken back after), and the samples inside the holes
// (nearer a vertex cut out than any kept) and clear of the faces kept are the fresh ones. Given
// no points, every face is kept. `samples` and `points` as for refineWhereOff(); empty if
// cancelled.
PatchCut cutPatches(SkinSolid &solid,
                    const std::vector<SkinSample> &samples,
                    const std::vector<Eigen::Vector3d> &points,
                    const std::vector<SkinFace> &faces,
                    const std::vector<Eigen::Vector3d> &off,
                    double resolution,
                    const std::atomic<bool> *cancel = nullptr,
                    double reachFactor = 1,
                    double detailStep = kDetailStep);

} // namespace nereid
