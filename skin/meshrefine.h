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
    int leftOff = 0;  // samples pivoting passed over, off the mesh, that no insertion took
    int moves = 0;    // vertices moved onto the solid (or a crease) near an edge that stood off
    int flips = 0;    // edges flipped
    int relaxed = 0;  // corners of slivers or coarse patches moved towards their neighbours' middle
    int rejected = 0; // operations undone because a face would cross another or fold over
};

// Brings a closed mesh close to the solid where ball pivoting or hole closing left it coarse:
// first every unused sample that lies off the mesh (pivoting passed over it, in a crease's
// valley say) goes into the face nearest it; then, for a few rounds, faces that stand off the
// solid by more than a small fraction of the local radius, or have an edge long for its
// samples' spacing, or cut a corner off a crease that runs past them, or lie across a crease and
// stand off away from their centre (judged by the smaller primitive's radius), get a point of
// the solid (a sample on the primitive or crease it lands on, so it follows alpha like the
// others): in the face, on an edge, or by moving the edge's nearer end there; and edges flip
// where the other diagonal lies closer to the solid or fattens a thin triangle. Patches still
// off the solid after that are evened out (their corners moved towards their neighbours'
// middle) and split again.
// Each step keeps the mesh a closed, oriented 2-manifold and is taken back if a new face would
// cross another, turn over against the face it replaces or fold sharper against a neighbour than
// before. `samples` and `points` are parallel; new vertices are appended to both.
// `settled` (optional, per face): faces refined already, which the first round of splits passes
// over unless a change next to them reaches them (a patch meshed into a refined mesh).
// A face off the solid whose edges take no point gets the solid's point nearest its centre; with
// `pointInLongFaces`, so does a face too long for its spacing whose longest edge takes none, on
// the solid or off it (the mends after the passes ask for it).
RefineStats refineMesh(const SkinSolid &solid,
                       std::vector<SkinSample> &samples,
                       std::vector<Eigen::Vector3d> &points,
                       std::vector<SkinFace> &faces,
                       double resolution,
                       const std::atomic<bool> *cancel = nullptr,
                       const std::vector<char> *settled = nullptr,
                       bool pointInLongFaces = false);

// Puts p onto the solid's surface: onto the primitive nearest to it, or, where that point is
// covered by another primitive or (with snapToCrease) another's surface passes close by, onto
// their crease. Returns false if no such point was found within maxMove of p. On success `out`
// holds the sample (kind, parameters, normal, spacing).
bool sampleNear(const SkinSolid &solid,
                const Eigen::Vector3d &p,
                double maxMove,
                double resolution,
                SkinSample *out,
                bool snapToCrease = true);

} // namespace nereid
