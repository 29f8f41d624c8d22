#pragma once

#include <Eigen/Core>

namespace nereid {

/// The world point a drawing of the box [lo, hi] is made relative to, so that its floats keep
/// their digits wherever the creature stands: \a current while the box's centre lies within the
/// box's size of it (a drawing near it stays as it was, and edits do not move it), else the
/// box's centre. A float holds a coordinate to one part in 10^7 of its size: 10^7 units from the
/// world's origin, one drawn from there would fall on a grid a unit wide.
inline Eigen::Vector3d drawingOrigin(const Eigen::Vector3d &lo,
                                     const Eigen::Vector3d &hi,
                                     const Eigen::Vector3d &current)
{
    const Eigen::Vector3d centre = (lo + hi) / 2;
    if (!centre.allFinite() || (centre - current).norm() <= (hi - lo).norm())
        return current;
    return centre;
}

} // namespace nereid
