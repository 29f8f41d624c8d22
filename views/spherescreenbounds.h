#pragma once

#include <Eigen/Core>

namespace nereid {

/// What a frame's perspective projection does to a sphere on screen, for choosing how to draw it.
/// The projection is symmetric (QMatrix4x4::perspective), the eye looks down −z.
struct ScreenProjection
{
    Eigen::Vector2f pixelScale;   ///< (width / 2 · P00, height / 2 · P11): view slope to pixels
    Eigen::Vector2f viewportSize; ///< pixels
    float nearPlane = 0;
};

/// Half the side, in pixels, of the smallest square centred on the projection of the sphere's
/// centre that holds its whole silhouette; infinite when the silhouette is unbounded (the sphere
/// reaches the plane of the eye). The sphere is at \a viewCenter (eye space) with \a radius.
/// The point-sprite vertex shader in viewportrenderer.cpp computes the same.
float sphereScreenHalfSize(const Eigen::Vector3f &viewCenter,
                           float radius,
                           const Eigen::Vector2f &pixelScale);

/// How to draw a sphere's impostor this frame.
enum class ImpostorKind {
    Hidden, ///< wholly off screen or behind the near plane: not at all
    Point,  ///< a point sprite
    Quad,   ///< a quad: too large for a point, near the near plane, or reaching off screen (a
            ///< point whose centre is off screen may be dropped whole)
};

/// The impostor for a sphere, for point sprites up to \a maxPointSize pixels. A point is chosen
/// with room to spare (size, near plane, screen edges) so that the size the shader computes in
/// its own precision still fits.
ImpostorKind impostorFor(const Eigen::Vector3f &viewCenter,
                         float radius,
                         const ScreenProjection &projection,
                         float maxPointSize);

} // namespace nereid
