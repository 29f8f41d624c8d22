#pragma once

#include "model/ballgraph.h"
#include "model/pose.h"

#include <Eigen/Core>

#include <optional>

namespace nereid {

/// A half line: origin + t · direction, t ≥ 0 (direction need not be unit).
struct Ray
{
    Eigen::Vector3d origin = Eigen::Vector3d::Zero();
    Eigen::Vector3d direction = Eigen::Vector3d::UnitZ();
};

/// The smallest t ≥ 0 at which \a ray enters the sphere (\a center, \a radius), or nullopt.
std::optional<double> intersectSphere(const Ray &ray, const Eigen::Vector3d &center, double radius);

/// The point where \a ray meets the plane through \a point with \a normal, or nullopt when it
/// runs parallel to it or the plane is behind the origin.
std::optional<Eigen::Vector3d> intersectPlane(const Ray &ray,
                                              const Eigen::Vector3d &point,
                                              const Eigen::Vector3d &normal);

/// The id of the ball of \a pose nearest along \a ray, or -1. Linear in the balls: fine for a
/// click.
int pickBall(const BallGraph &graph, const Pose &pose, const Ray &ray);

} // namespace nereid
