#include "model/collisions.h"

#include <algorithm>

namespace nereid {

bool spheresCollide(const Eigen::Vector3d &c1, double r1, const Eigen::Vector3d &c2, double r2)
{
    const double reach = r1 + r2 - 1e-4 * std::min(r1, r2);
    return (c1 - c2).squaredNorm() < reach * reach && reach > 0;
}

bool isLinkedPair(const Ball &a, const Ball &b)
{
    return a.hasParent(b.id) || b.hasParent(a.id);
}

std::vector<std::pair<int, int>> collidingPairs(const BallGraph &graph,
                                                const Pose &pose,
                                                const CollisionIndex &index)
{
    std::vector<std::pair<int, int>> pairs;
    for (int a : graph.order()) {
        index.query(pose.centers[a], pose.radii[a], [&](int b) {
            if (b <= a || !graph.isSlotUsed(b))
                return;
            if (!spheresCollide(pose.centers[a], pose.radii[a], pose.centers[b], pose.radii[b]))
                return;
            const Ball &ballA = graph.atSlot(a);
            const Ball &ballB = graph.atSlot(b);
            if (!isLinkedPair(ballA, ballB))
                pairs.emplace_back(std::min(ballA.id, ballB.id), std::max(ballA.id, ballB.id));
        });
    }
    std::sort(pairs.begin(), pairs.end());
    return pairs;
}

std::vector<std::pair<int, int>> collidingPairs(const BallGraph &graph, const Pose &pose)
{
    CollisionIndex index;
    std::vector<double> radii = pose.radii;
    for (int slot = 0; slot < graph.slotCount(); ++slot) {
        if (!graph.isSlotUsed(slot))
            radii[slot] = 0;
    }
    index.build(pose.centers, radii);
    return collidingPairs(graph, pose, index);
}

} // namespace nereid
