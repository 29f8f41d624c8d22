#include "skin/poseinput.h"

namespace nereid {

SkinInput skinInputFromPose(const BallGraph &graph, const Pose &pose)
{
    SkinInput input;
    input.balls.reserve(std::size_t(graph.size()));
    std::vector<int> indexOfSlot(std::size_t(graph.slotCount()), -1);
    for (int slot : graph.order()) {
        if (slot >= pose.slotCount())
            continue;
        indexOfSlot[std::size_t(slot)] = int(input.balls.size());
        input.balls.push_back({pose.centers[slot], pose.radii[slot]});
    }
    for (int slot : graph.order()) {
        const int index = indexOfSlot[std::size_t(slot)];
        if (index < 0)
            continue;
        for (int parentSlot : graph.parentSlots(slot)) {
            if (parentSlot >= 0 && indexOfSlot[std::size_t(parentSlot)] >= 0)
                input.links.emplace_back(indexOfSlot[std::size_t(parentSlot)], index);
        }
    }
    return input;
}

} // namespace nereid
