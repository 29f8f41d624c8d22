#pragma once

#include "model/ball.h"
#include "model/graphchange.h"
#include "model/poseprogram.h"

#include <array>
#include <memory>
#include <unordered_map>
#include <vector>

namespace nereid {

/// The balls of a model in a flat store. Each ball lives in a slot (an index that stays put
/// while the ball exists); ids map to slotList; document order is a list of slotList. Parent slotList,
/// dependents and a parents-first evaluation order are kept as caches. No pointer tree.
class BallGraph
{
public:
    BallGraph() = default;
    /// Builds a graph from balls in document order. Precondition: ids unique, every parent
    /// exists and the parent graph is acyclic (the loader checks these first).
    explicit BallGraph(std::vector<Ball> balls);

    int size() const { return static_cast<int>(m_order.size()); }
    bool isEmpty() const { return m_order.empty(); }
    bool contains(int id) const { return m_slotOfId.count(id) != 0; }
    /// The slot of \a id, or -1.
    int slotOf(int id) const;
    /// The ball with \a id, or nullptr.
    const Ball *find(int id) const;
    const Ball &atSlot(int slot) const { return m_slots[slot]; }
    /// One past the highest slot in use: the size pose arrays need.
    int slotCount() const { return static_cast<int>(m_slots.size()); }
    bool isSlotUsed(int slot) const { return m_used[slot]; }

    /// Slots in document order.
    const std::vector<int> &order() const { return m_order; }
    /// Place of the ball \a id in document order, or -1.
    int positionOf(int id) const;
    /// Parent slotList of the ball in \a slot, primary first (-1 past its kind).
    const std::array<int, 3> &parentSlots(int slot) const { return m_parentSlots[slot]; }
    /// Slots of the balls that have the ball in \a slot among their parents.
    const std::vector<int> &dependentSlots(int slot) const { return m_dependents[slot]; }
    /// Ids of the balls whose primary parent is \a id, in document order.
    std::vector<int> children(int id) const;
    /// Ids of \a id and every ball below it along primary parents, parents first.
    std::vector<int> subtree(int id) const;
    /// Whether \a ancestorId is reachable from \a id by following parents (any of them).
    bool isAncestor(int ancestorId, int id) const;
    /// An id no ball has: one more than the largest.
    int nextId() const;

    /// Slots, parents before children (document order where free to choose).
    const std::vector<int> &evaluationOrder() const;
    /// The graph compiled for posing (see PoseProgram), rebuilt after the graph changed.
    const PoseProgram &poseProgram() const;

    /// Applies \a change (see GraphChange) / undoes it.
    void apply(const GraphChange &change);
    void revert(const GraphChange &change) { apply(change.inverted()); }

private:
    int allocateSlot();
    void link(int slot);
    void unlink(int slot);
    void renumberPositions();

    std::vector<Ball> m_slots;
    std::vector<char> m_used;
    std::vector<int> m_freeSlots;
    std::vector<int> m_order;
    std::vector<int> m_positionOfSlot;
    std::vector<std::array<int, 3>> m_parentSlots;
    std::vector<std::vector<int>> m_dependents;
    std::unordered_map<int, int> m_slotOfId;
    mutable int m_maxId = -1;
    mutable bool m_maxIdValid = true;
    mutable std::vector<int> m_evaluationOrder;
    mutable bool m_evaluationOrderValid = false;
    // Immutable once built, so copies of the graph share it until one of them changes.
    mutable std::shared_ptr<const PoseProgram> m_poseProgram;
};

} // namespace nereid
