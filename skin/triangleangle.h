#pragma once

#include <Eigen/Core>

#include <algorithm>
#include <cmath>

namespace nereid {

// The cosine of the smallest angle of triangle (a, b, c): of the one opposite the shortest side,
// by the law of cosines (one square root). 1 for a degenerate triangle.
inline double smallestAngleCosine(const Eigen::Vector3d &a,
                                  const Eigen::Vector3d &b,
                                  const Eigen::Vector3d &c)
{
    const double ab = (b - a).squaredNorm(), bc = (c - b).squaredNorm(), ca = (a - c).squaredNorm();
    const double shortest = std::min({ab, bc, ca});
    const double product = ab * bc * ca / std::max(shortest, 1e-300); // the other two, multiplied
    if (!(product > 0))
        return 1;
    return std::clamp((ab + bc + ca - 2 * shortest) / (2 * std::sqrt(product)), -1.0, 1.0);
}

// The smallest angle (radians) of triangle (a, b, c), from smallestAngleCosine() (where three
// atan2 cost several times as much in the loops that ask this of every triangle). 0 for a
// degenerate triangle.
inline double smallestAngle(const Eigen::Vector3d &a,
                            const Eigen::Vector3d &b,
                            const Eigen::Vector3d &c)
{
    return std::acos(smallestAngleCosine(a, b, c));
}

} // namespace nereid
