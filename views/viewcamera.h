#pragma once

#include "views/picking.h"

#include <Eigen/Core>

#include <QMatrix4x4>
#include <QPointF>
#include <QSize>

namespace nereid {

/// The viewport's orbit camera, z up: it looks at `target` from `distance` away, turned `yaw`
/// degrees about z and `pitch` degrees above the ground plane. Plain value; all of the view's
/// geometry (matrices, projection of points, rays, framing, orbit/pan/zoom) lives here.
struct ViewCamera
{
    static constexpr double kFieldOfView = 40; ///< degrees, vertical

    Eigen::Vector3d target = Eigen::Vector3d::Zero();
    double yaw = -60;
    double pitch = 20;
    double distance = 15;
    QSize size{800, 600}; ///< of the view, in device-independent pixels

    Eigen::Vector3d eye() const;
    /// The view matrix of a drawing whose coordinates are relative to \a origin (the world point
    /// at its 0): the eye and target are taken relative to it before they become floats, so a
    /// drawing about a point near what it shows keeps its digits far from the world's origin.
    QMatrix4x4 viewMatrix(const Eigen::Vector3d &origin) const;
    QMatrix4x4 projectionMatrix() const;
    float nearPlane() const { return float(distance * 0.01); }

    /// Widget coordinates of world point \a p, and the ray through widget point \a pos (both
    /// worked out about the target, so as precise far from the world's origin as near it).
    QPointF project(const Eigen::Vector3d &p) const;
    Ray rayAt(const QPointF &pos) const;

    /// Turns the camera by a mouse move of \a delta pixels; pans by \a delta pixels; zooms by
    /// a wheel turn of \a angleDelta eighths of a degree.
    void orbit(const QPointF &delta);
    void pan(const QPointF &delta);
    void zoom(int angleDelta);
    /// Looks at the box [low, high] so that it fills the view; false when the box is empty.
    bool frameBox(const Eigen::Vector3d &low, const Eigen::Vector3d &high);
};

} // namespace nereid
