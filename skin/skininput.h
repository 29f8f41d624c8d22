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

// The box of the balls at full radius, [lo, hi] (an inverted box for none).
inline void ballsBox(const std::vector<SkinBall> &balls, Eigen::Vector3d *lo, Eigen::Vector3d *hi)
{
    *lo = Eigen::Vector3d::Constant(1e300);
    *hi = -*lo;
    for (const SkinBall &b : balls) {
        *lo = lo->cwiseMin(b.center - Eigen::Vector3d::Constant(b.radius));
        *hi = hi->cwiseMax(b.center + Eigen::Vector3d::Constant(b.radius));
    }
}

// An immutable snapshot of a pose: the balls and the linked pairs (indices into balls) whose
// convex hulls belong to the solid. A linked pair touches: |c_i - c_j| = r_i + r_j.
struct SkinInput
{
    std::vector<SkinBall> balls;
    std::vector<std::pair<int, int>> links;
};

// The coarsest resolution the skin is built at: buildSkin() takes a coarser one asked for as this.
// Spacing follows the local radius everywhere (0.3 of it at resolution 1), so below 0.5 the
// pivoting ball is wider than three quarters of every ball's radius and a small ball gets a
// handful of samples: arm tips were cut off (0.6-0.8 local radii at 0.3 and 0.4, no fewer faces
// than at 0.5 and four times its time on the octopus), at 0.2 the octopus's skin enclosed 3% too
// little at alpha 1, and at 0.1 no skin closed at all.
inline constexpr double kCoarsestResolution = 0.5;

// How to build the skin.
struct SkinOptions
{
    bool preserveVolume = true;         // search alpha so the mesh volume equals sum 4/3 pi r^3
    double resolution = 1.0;            // > 1 finer, < 1 coarser (to kCoarsestResolution)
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
