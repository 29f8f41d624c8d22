#include "views/picking.h"

#include <cmath>
#include <limits>

namespace nereid {

std::optional<double> intersectSphere(const Ray &ray, const Eigen::Vector3d &center, double radius)
{
    // |o + t d - c|² = r²: a t² + 2 b t + k = 0.
    const Eigen::Vector3d oc = ray.origin - center;
    const double a = ray.direction.squaredNorm();
    const double b = oc.dot(ray.direction);
    const double k = oc.squaredNorm() - radius * radius;
    const double discriminant = b * b - a * k;
    if (a == 0 || discriminant < 0)
        return std::nullopt;
    const double root = std::sqrt(discriminant);
    double t = (-b - root) / a;
    if (t < 0)
        t = (-b + root) / a; // the origin is inside the sphere
    if (t < 0)
        return std::nullopt;
    return t;
}

std::optional<Eigen::Vector3d> intersectPlane(const Ray &ray,
                                              const Eigen::Vector3d &point,
                                              const Eigen::Vector3d &normal)
{
    const double denominator = ray.direction.dot(normal);
    if (std::abs(denominator) < 1e-12)
        return std::nullopt;
    const double t = (point - ray.origin).dot(normal) / denominator;
    if (t < 0)
        return std::nullopt;
    return ray.origin + t * ray.direction;
}

int pickBall(const BallGraph &graph, const Pose &pose, const Ray &ray)
{
    int best = -1;
    double bestT = std::numeric_limits<double>::infinity();
    for (int slot : graph.order()) {
        if (slot >= pose.slotCount())
            continue;
        const std::optional<double> t = intersectSphere(ray, pose.centers[slot], pose.radii[slot]);
        if (t && *t < bestT) {
            bestT = *t;
            best = graph.atSlot(slot).id;
        }
    }
    return best;
}

} // namespace nereid
