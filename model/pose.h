#pragma once

#include <Eigen/Core>

#include <vector>

namespace nereid {

/// World placement of every ball at one frame, indexed by BallGraph slot. Plain values: the
/// skin worker and views take copies of it.
struct Pose
{
    double frame = 0;
    std::vector<Eigen::Vector3d> centers;
    std::vector<Eigen::Matrix3d> axes; ///< columns are the ball's local x, y, z axes
    std::vector<double> radii;
    std::vector<char> satisfied; ///< 0 where a Ball2/Ball3 cannot touch all its parents

    int slotCount() const { return static_cast<int>(centers.size()); }
    void resize(int slotList)
    {
        centers.resize(slotList, Eigen::Vector3d::Zero());
        axes.resize(slotList, Eigen::Matrix3d::Identity());
        radii.resize(slotList, 0.0);
        satisfied.resize(slotList, 1);
    }
};

} // namespace nereid
