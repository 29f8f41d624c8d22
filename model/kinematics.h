#pragma once

#include "model/ballgraph.h"
#include "model/pose.h"

#include <Eigen/Geometry>

namespace nereid {

/// Where one ball sits given its parents' placements (spec section 1).
struct Placement
{
    Eigen::Vector3d center = Eigen::Vector3d::Zero();
    Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();
    double radius = 1;
    bool satisfied = true;
};

/// The world placement of the parents of a ball, primary first.
struct ParentPlacements
{
    const Eigen::Vector3d *centers[3] = {nullptr, nullptr, nullptr};
    const Eigen::Matrix3d *axes[3] = {nullptr, nullptr, nullptr};
    double radii[3] = {0, 0, 0};
};

/// Places \a ball at \a frame from its parents' placements.
Placement placeBall(const Ball &ball, const ParentPlacements &parents, double frame);

/// Evaluates the whole graph at \a frame, parents first (iterative: any depth).
Pose evaluatePose(const BallGraph &graph, double frame);
/// The same into \a pose, reusing its buffers (playback evaluates every frame this way).
void evaluatePoseInto(Pose &pose, const BallGraph &graph, double frame);

/// Re-evaluates only \a slotList (which must be listed parents first) into \a pose, reading every
/// other ball from \a pose as it is.
void updatePose(Pose &pose, const BallGraph &graph, const std::vector<int> &slotList);

/// Slots of the balls in \a slotList and of every ball that depends on them (transitively), parents
/// first. What an edit of those balls can move.
std::vector<int> affectedSlots(const BallGraph &graph, const std::vector<int> &slotList);

// Building blocks shared with the edits.
Eigen::Matrix3d rotationY(double degrees);
Eigen::Matrix3d rotationZ(double degrees);
/// Writes normalize(v − (v·u)u) to \a out; false (and nothing written) when that is shorter
/// than 1e-9.
bool orthogonalize(const Eigen::Vector3d &v, const Eigen::Vector3d &u, Eigen::Vector3d *out);
/// theta1/theta2 (degrees) that point a Ball1 of a parent with \a parentAxes along \a direction.
Eigen::Vector2d anglesForDirection(const Eigen::Matrix3d &parentAxes,
                                   const Eigen::Vector3d &direction);
/// The Ball2 `phi` (degrees) that puts the ball nearest \a point.
double phiNearest(const Eigen::Vector3d &point, const ParentPlacements &parents);

} // namespace nereid
