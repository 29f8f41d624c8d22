#pragma once

#include "skin/ballpivoting.h"
#include "skin/sampling.h"

#include <Eigen/Core>

#include <atomic>
#include <vector>

namespace nereid {

// What refineMesh() did.
struct RefineStats
{
    int splits = 0;   // edges split (each adds one vertex on the solid)
    int inserted = 0; // samples pivoting passed over, put into the mesh
    int moves = 0;    // vertices moved onto the solid (or a crease) near an edge that stood off
    int flips = 0;    // edges flipped
    int rejected = 0; // operations undone because a face would cross another or fold over
};

// Brings a closed mesh close to the solid where ball pivoting or hole closing left it coarse:
// splits every edge that is long for its samples' spacing, or whose faces stand off the solid
// by more than a small fraction of the local radius, putting the new vertex on the solid (as a
// sample on the primitive, or on the crease, it lands on, so it follows alpha like the others);
// then flips edges whose triangles have small angles where the flipped faces lie as close to
// the solid. Each step keeps the mesh a closed, oriented 2-manifold (edges without a twin are
// left alone) and is taken back if a new face would cross another or disagree with its
// vertices' normals. `samples` and `points` are parallel; new vertices are appended to both.
RefineStats refineMesh(const SkinSolid &solid,
                       std::vector<SkinSample> &samples,
                       std::vector<Eigen::Vector3d> &points,
                       std::vector<SkinFace> &faces,
                       double resolution,
                       const std::atomic<bool> *cancel = nullptr);

// Puts p onto the solid's surface: onto the primitive nearest to it, or, where that point is
// covered by another primitive, onto their crease. Returns false if no such point was found
// within maxMove of p. On success `out` holds the sample (kind, parameters, normal, spacing).
bool sampleNear(const SkinSolid &solid,
                const Eigen::Vector3d &p,
                double maxMove,
                double resolution,
                SkinSample *out);

} // namespace nereid
