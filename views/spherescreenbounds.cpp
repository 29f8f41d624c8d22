#include "views/spherescreenbounds.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace nereid {

namespace {

/// The larger distance, in view slope (x / depth), from the projected centre to an edge of the
/// silhouette along one screen axis. In the plane of that axis and the depth, the tangents from
/// the eye make angles θ ± α with the depth axis, where tan θ = t = offset / depth and
/// tan α = u = r / √(offset² + depth² − r²); tan(θ + α) − tan θ = u (1 + t²) / (1 − t u).
float silhouetteSlope(float offset, float depth, float radius)
{
    const float clearance = offset * offset + depth * depth - radius * radius;
    if (depth <= 0 || clearance <= 0)
        return std::numeric_limits<float>::infinity();
    const float t = std::abs(offset) / depth;
    const float u = radius / std::sqrt(clearance);
    const float denominator = 1 - t * u;
    if (denominator <= 0)
        return std::numeric_limits<float>::infinity();
    return u * (1 + t * t) / denominator;
}

} // namespace

float sphereScreenHalfSize(const Eigen::Vector3f &viewCenter,
                           float radius,
                           const Eigen::Vector2f &pixelScale)
{
    const float depth = -viewCenter.z();
    return std::max(silhouetteSlope(viewCenter.x(), depth, radius) * pixelScale.x(),
                    silhouetteSlope(viewCenter.y(), depth, radius) * pixelScale.y());
}

ImpostorKind impostorFor(const Eigen::Vector3f &viewCenter,
                         float radius,
                         const ScreenProjection &projection,
                         float maxPointSize)
{
    const float depth = -viewCenter.z();
    if (depth + radius <= projection.nearPlane)
        return ImpostorKind::Hidden;
    if (depth - radius < 1.5f * projection.nearPlane)
        return ImpostorKind::Quad;
    const float halfSize = sphereScreenHalfSize(viewCenter, radius, projection.pixelScale);
    if (!std::isfinite(halfSize))
        return ImpostorKind::Quad;
    // Where the square around the silhouette lies, against the viewport, per axis.
    bool inside = true;
    for (int axis = 0; axis < 2; ++axis) {
        const float offset = std::abs(viewCenter[axis] / depth * projection.pixelScale[axis]);
        const float halfViewport = projection.viewportSize[axis] / 2;
        if (offset - halfSize > halfViewport)
            return ImpostorKind::Hidden;
        inside = inside && offset + halfSize + 2 <= halfViewport;
    }
    // The shader asks for 2 · halfSize + 2 pixels; OpenGL would clamp a larger point to
    // maxPointSize and cut the silhouette.
    return inside && 2 * halfSize + 2 <= 0.9f * maxPointSize ? ImpostorKind::Point
                                                             : ImpostorKind::Quad;
}

} // namespace nereid
