#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <utility>
#include <vector>

namespace nereid {

// One ball of a pose, in world units, at its full (unshrunk) radius.
struct SkinBall
{
    Eigen::Vector3d center = Eigen::Vector3d::Zero();
    double radius = 1.0;
};

// An immutable snapshot of a pose: the balls and the linked pairs (indices into balls) whose
// convex hulls belong to the solid. A linked pair touches: |c_i - c_j| = r_i + r_j.
struct SkinInput
{
    std::vector<SkinBall> balls;
    std::vector<std::pair<int, int>> links;
};

// How to build the skin.
struct SkinOptions
{
    bool preserveVolume = true;         // search alpha so the mesh volume equals sum 4/3 pi r^3
    double resolution = 1.0;            // > 1 finer, < 1 coarser; samples scale with resolution^2
    double alpha = 1.0;                 // shrink factor used when !preserveVolume
    double alphaHint = 0.0;             // a previous frame's alpha (0: none); saves a re-mesh
    bool checkSelfIntersections = true; // part of the `watertight` verdict (costs a few ms)
    // Sample again while a verified mesh misses the bounds: strays from the solid by more
    // than 5% of the local radius (SkinMesh::standOff; more at a coarser resolution,
    // standOffBoundAt()) or has a triangle under 5 degrees. Off, the first verified mesh is the
    // result, as a quick preview wants.
    bool retryForBounds = true;
};

} // namespace nereid
