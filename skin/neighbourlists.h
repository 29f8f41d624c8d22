#pragma once

#include <Eigen/Core>

#include <cstddef>
#include <vector>

namespace nereid {

// Each point's neighbours within its own radius: those of point i (never i itself) are
// list[start[i]] .. list[start[i + 1] - 1], ordered by the grid below (the same for any number of
// threads).
struct NeighbourLists
{
    std::vector<std::size_t> start;
    std::vector<int> list;
};

// The points within radius[i] of each point i (strictly: squared distance below radius[i]^2); a
// point whose radius is 0 (or not finite) gets an empty list but is found by the others.
// A uniform grid of cells the size of the median radius, filled by a counting sort, is built in
// a fraction of a kd-tree's time and answers these queries about twice as fast on the skin's
// samples (ball pivoting's neighbour lists, with radii that vary twentyfold over the octopus:
// 8.7 against 17 ms on one core). On all cores.
NeighbourLists neighboursWithin(const std::vector<Eigen::Vector3d> &points,
                                const std::vector<double> &radius);

} // namespace nereid
