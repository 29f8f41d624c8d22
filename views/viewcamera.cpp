#include "views/viewcamera.h"

#include <QtMath>

#include <algorithm>
#include <cmath>

namespace nereid {

namespace {

QVector3D toQt(const Eigen::Vector3d &v)
{
    return QVector3D(float(v.x()), float(v.y()), float(v.z()));
}

} // namespace

Eigen::Vector3d ViewCamera::eye() const
{
    const double y = qDegreesToRadians(yaw), p = qDegreesToRadians(pitch);
    return target
           + distance
                 * Eigen::Vector3d(
                     std::cos(p) * std::cos(y), std::cos(p) * std::sin(y), std::sin(p));
}

QMatrix4x4 ViewCamera::viewMatrix(const Eigen::Vector3d &origin) const
{
    QMatrix4x4 view;
    view.lookAt(toQt(eye() - origin), toQt(target - origin), QVector3D(0, 0, 1));
    return view;
}

QMatrix4x4 ViewCamera::projectionMatrix() const
{
    QMatrix4x4 projection;
    const float aspect = size.height() > 0 ? float(size.width()) / float(size.height()) : 1.0f;
    projection.perspective(float(kFieldOfView), aspect, nearPlane(), float(distance * 100));
    return projection;
}

QPointF ViewCamera::project(const Eigen::Vector3d &p) const
{
    const QVector3D ndc = (projectionMatrix() * viewMatrix(target)).map(toQt(p - target));
    return QPointF((ndc.x() + 1) / 2 * size.width(), (1 - ndc.y()) / 2 * size.height());
}

Ray ViewCamera::rayAt(const QPointF &pos) const
{
    const QMatrix4x4 inverse = (projectionMatrix() * viewMatrix(target)).inverted();
    const float x = float(2 * pos.x() / std::max(1, size.width()) - 1);
    const float y = float(1 - 2 * pos.y() / std::max(1, size.height()));
    const QVector3D nearPoint = inverse.map(QVector3D(x, y, -1));
    const QVector3D farPoint = inverse.map(QVector3D(x, y, 1));
    // Both relative to the target (the view's own origin above).
    const Eigen::Vector3d nearFromTarget(nearPoint.x(), nearPoint.y(), nearPoint.z());
    Ray ray;
    ray.origin = target + nearFromTarget;
    ray.direction = Eigen::Vector3d(farPoint.x(), farPoint.y(), farPoint.z()) - nearFromTarget;
    ray.direction.normalize();
    return ray;
}

void ViewCamera::orbit(const QPointF &delta)
{
    yaw -= 0.4 * delta.x();
    pitch = std::clamp(pitch + 0.4 * delta.y(), -89.0, 89.0);
}

void ViewCamera::pan(const QPointF &delta)
{
    const Eigen::Vector3d forward = (target - eye()).normalized();
    const Eigen::Vector3d right = forward.cross(Eigen::Vector3d::UnitZ()).normalized();
    const Eigen::Vector3d up = right.cross(forward);
    // One pixel moves the target by the size of one pixel at the target's distance.
    const double scale
        = 2 * distance * std::tan(qDegreesToRadians(kFieldOfView / 2)) / std::max(1, size.height());
    target += scale * (-delta.x() * right + delta.y() * up);
}

void ViewCamera::zoom(int angleDelta)
{
    distance = std::clamp(distance * std::pow(0.999, angleDelta), 1e-3, 1e6);
}

bool ViewCamera::frameBox(const Eigen::Vector3d &low, const Eigen::Vector3d &high)
{
    if (!low.allFinite() || !high.allFinite())
        return false;
    target = (low + high) / 2;
    const double radius = std::max(0.5 * (high - low).norm(), 1e-3);
    distance = 1.1 * radius / std::sin(qDegreesToRadians(kFieldOfView / 2));
    return true;
}

} // namespace nereid
