#pragma once

#include <Eigen/Core>

#include <algorithm>

namespace nereid {

// The point of triangle (a, b, c) nearest p: its projection onto the plane if that lies inside,
// else the nearest point of the nearest side.
inline Eigen::Vector3d nearestOnTriangle(const Eigen::Vector3d &p,
                                         const Eigen::Vector3d &a,
                                         const Eigen::Vector3d &b,
                                         const Eigen::Vector3d &c)
{
    using Vec = Eigen::Vector3d;
    const Vec n = (b - a).cross(c - a);
    const double area2 = n.squaredNorm();
    if (area2 > 0) {
        const Vec q = p - (p - a).dot(n) / area2 * n;
        const double u = (b - q).cross(c - q).dot(n) / area2;
        const double v = (c - q).cross(a - q).dot(n) / area2;
        if (u >= 0 && v >= 0 && u + v <= 1)
            return q;
    }
    const auto onSegment = [&](const Vec &x, const Vec &y) {
        const Vec d = y - x;
        const double t = std::clamp((p - x).dot(d) / std::max(d.squaredNorm(), 1e-300), 0.0, 1.0);
        return Vec(x + t * d);
    };
    Vec best = onSegment(a, b);
    for (const Vec &q : {onSegment(b, c), onSegment(c, a)})
        if ((q - p).squaredNorm() < (best - p).squaredNorm())
            best = q;
    return best;
}

} // namespace nereid
