#pragma once

#include "model/ballgraph.h"
#include "model/collisionindex.h"
#include "model/pose.h"

#include <utility>
#include <vector>

namespace nereid {

/// The collision rule of spec section 5 for two balls that are not a linked pair:
/// |c_i − c_j| < r_i + r_j − ε with ε = 1e-4 · min(r_i, r_j).
bool spheresCollide(const Eigen::Vector3d &c1, double r1, const Eigen::Vector3d &c2, double r2);

/// Whether one of the two balls is a parent of the other.
bool isLinkedPair(const Ball &a, const Ball &b);

/// Every colliding unlinked pair of \a pose, as ball ids (i < j), sorted; uses \a index, which
/// must hold the pose's balls.
std::vector<std::pair<int, int>> collidingPairs(const BallGraph &graph,
                                                const Pose &pose,
                                                const CollisionIndex &index);

/// As above, building an index for the pose first.
std::vector<std::pair<int, int>> collidingPairs(const BallGraph &graph, const Pose &pose);

} // namespace nereid
