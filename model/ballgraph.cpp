#include "model/ballgraph.h"

#include <algorithm>
#include <unordered_set>

namespace nereid {

BallGraph::BallGraph(std::vector<Ball> balls)
{
    const int n = static_cast<int>(balls.size());
    m_slots = std::move(balls);
    m_used.assign(n, 1);
    m_order.resize(n);
    m_parentSlots.assign(n, {-1, -1, -1});
    m_dependents.assign(n, {});
    m_slotOfId.reserve(n);
    for (int slot = 0; slot < n; ++slot) {
        m_order[slot] = slot;
        m_slotOfId.emplace(m_slots[slot].id, slot);
        m_maxId = std::max(m_maxId, m_slots[slot].id);
    }
    // Ids are usually dense: resolve parents through a flat table rather than the hash map.
    std::vector<int> denseSlotOfId;
    if (m_maxId >= 0 && m_maxId < 8 * n + 1024) {
        denseSlotOfId.assign(static_cast<std::size_t>(m_maxId) + 1, -1);
        for (int slot = 0; slot < n; ++slot)
            denseSlotOfId[m_slots[slot].id] = slot;
    }
    for (int slot = 0; slot < n; ++slot) {
        if (denseSlotOfId.empty()) {
            link(slot);
            continue;
        }
        // link(), with the table.
        const Ball &ball = m_slots[slot];
        for (std::size_t i = 0; i < ball.parents.size() && i < 3; ++i) {
            const int id = ball.parents[i];
            const int parent
                = id >= 0 && id < static_cast<int>(denseSlotOfId.size()) ? denseSlotOfId[id] : -1;
            m_parentSlots[slot][i] = parent;
            if (parent >= 0)
                m_dependents[parent].push_back(slot);
        }
    }
    renumberPositions();
}

int BallGraph::slotOf(int id) const
{
    const auto it = m_slotOfId.find(id);
    return it == m_slotOfId.end() ? -1 : it->second;
}

const Ball *BallGraph::find(int id) const
{
    const int slot = slotOf(id);
    return slot < 0 ? nullptr : &m_slots[slot];
}

int BallGraph::positionOf(int id) const
{
    const int slot = slotOf(id);
    return slot < 0 ? -1 : m_positionOfSlot[slot];
}

std::vector<int> BallGraph::children(int id) const
{
    const int slot = slotOf(id);
    if (slot < 0)
        return {};
    std::vector<int> childSlots;
    for (int dependent : m_dependents[slot]) {
        if (m_parentSlots[dependent][0] == slot)
            childSlots.push_back(dependent);
    }
    std::sort(childSlots.begin(), childSlots.end(), [this](int a, int b) {
        return m_positionOfSlot[a] < m_positionOfSlot[b];
    });
    std::vector<int> ids;
    ids.reserve(childSlots.size());
    for (int child : childSlots)
        ids.push_back(m_slots[child].id);
    return ids;
}

std::vector<int> BallGraph::subtree(int id) const
{
    std::vector<int> result;
    if (!contains(id))
        return result;
    result.push_back(id);
    for (std::size_t i = 0; i < result.size(); ++i) {
        for (int child : children(result[i]))
            result.push_back(child);
    }
    return result;
}

bool BallGraph::isAncestor(int ancestorId, int id) const
{
    const int target = slotOf(ancestorId);
    const int start = slotOf(id);
    if (target < 0 || start < 0)
        return false;
    std::vector<int> stack{start};
    std::unordered_set<int> seen;
    while (!stack.empty()) {
        const int slot = stack.back();
        stack.pop_back();
        for (int parent : m_parentSlots[slot]) {
            if (parent < 0)
                break;
            if (parent == target)
                return true;
            if (seen.insert(parent).second)
                stack.push_back(parent);
        }
    }
    return false;
}

int BallGraph::nextId() const
{
    if (!m_maxIdValid) {
        m_maxId = -1;
        for (int slot : m_order)
            m_maxId = std::max(m_maxId, m_slots[slot].id);
        m_maxIdValid = true;
    }
    return m_maxId + 1;
}

const std::vector<int> &BallGraph::evaluationOrder() const
{
    if (m_evaluationOrderValid)
        return m_evaluationOrder;
    // Kahn's algorithm over document order; iterative, so any depth works.
    std::vector<int> pending(m_slots.size(), 0);
    for (int slot : m_order) {
        for (int parent : m_parentSlots[slot])
            pending[slot] += parent >= 0 ? 1 : 0;
    }
    m_evaluationOrder.clear();
    m_evaluationOrder.reserve(m_order.size());
    for (int slot : m_order) {
        if (pending[slot] == 0)
            m_evaluationOrder.push_back(slot);
    }
    for (std::size_t i = 0; i < m_evaluationOrder.size(); ++i) {
        for (int dependent : m_dependents[m_evaluationOrder[i]]) {
            if (--pending[dependent] == 0)
                m_evaluationOrder.push_back(dependent);
        }
    }
    m_evaluationOrderValid = true;
    return m_evaluationOrder;
}

const PoseProgram &BallGraph::poseProgram() const
{
    if (!m_poseProgram)
        m_poseProgram = std::make_shared<const PoseProgram>(buildPoseProgram(*this));
    return *m_poseProgram;
}

int BallGraph::allocateSlot()
{
    if (!m_freeSlots.empty()) {
        const int slot = m_freeSlots.back();
        m_freeSlots.pop_back();
        return slot;
    }
    m_slots.emplace_back();
    m_used.push_back(0);
    m_parentSlots.push_back({-1, -1, -1});
    m_dependents.emplace_back();
    m_positionOfSlot.push_back(-1);
    return static_cast<int>(m_slots.size()) - 1;
}

// Records the ball in `slot` as a dependent of each of its parents.
void BallGraph::link(int slot)
{
    const Ball &ball = m_slots[slot];
    std::array<int, 3> parents{-1, -1, -1};
    for (std::size_t i = 0; i < ball.parents.size() && i < 3; ++i) {
        parents[i] = slotOf(ball.parents[i]);
        if (parents[i] >= 0)
            m_dependents[parents[i]].push_back(slot);
    }
    m_parentSlots[slot] = parents;
}

void BallGraph::unlink(int slot)
{
    for (int parent : m_parentSlots[slot]) {
        if (parent < 0)
            continue;
        auto &dependents = m_dependents[parent];
        dependents.erase(std::remove(dependents.begin(), dependents.end(), slot), dependents.end());
    }
    m_parentSlots[slot] = {-1, -1, -1};
}

void BallGraph::renumberPositions()
{
    m_positionOfSlot.assign(m_slots.size(), -1);
    for (int i = 0; i < static_cast<int>(m_order.size()); ++i)
        m_positionOfSlot[m_order[i]] = i;
}

void BallGraph::apply(const GraphChange &change)
{
    m_poseProgram.reset();
    std::vector<const BallChange *> removals, insertions, replacements;
    for (const BallChange &ball : change.balls) {
        if (ball.isRemoval())
            removals.push_back(&ball);
        else if (ball.isInsertion())
            insertions.push_back(&ball);
        else if (ball.isReplacement())
            replacements.push_back(&ball);
    }
    std::sort(insertions.begin(), insertions.end(), [](auto *a, auto *b) {
        return a->position < b->position;
    });

    // Take removed balls out of document order first, so insert positions refer to the
    // final order; their slotList stay allocated until every reference is unlinked.
    std::vector<int> removedSlots;
    for (const BallChange *removal : removals) {
        const int slot = slotOf(removal->id);
        removedSlots.push_back(slot);
        m_order.erase(std::find(m_order.begin(), m_order.end(), slot));
    }
    std::vector<int> touchedSlots;
    for (const BallChange *insertion : insertions) {
        const int slot = allocateSlot();
        m_slots[slot] = *insertion->after;
        m_used[slot] = 1;
        m_slotOfId[insertion->id] = slot;
        const int position = std::clamp(insertion->position, 0, static_cast<int>(m_order.size()));
        m_order.insert(m_order.begin() + position, slot);
        m_maxId = std::max(m_maxId, insertion->id);
        touchedSlots.push_back(slot);
    }
    bool parentsChanged = !removals.empty() || !insertions.empty();
    for (const BallChange *replacement : replacements) {
        const int slot = slotOf(replacement->id);
        parentsChanged = parentsChanged || m_slots[slot].parents != replacement->after->parents;
        unlink(slot);
        m_slots[slot] = *replacement->after;
        touchedSlots.push_back(slot);
    }
    for (int slot : removedSlots) {
        unlink(slot);
        if (m_slots[slot].id == m_maxId)
            m_maxIdValid = false;
        m_slotOfId.erase(m_slots[slot].id);
        m_slots[slot] = Ball();
        m_used[slot] = 0;
        m_dependents[slot].clear();
        m_freeSlots.push_back(slot);
    }
    for (int slot : touchedSlots)
        link(slot);
    if (!removals.empty() || !insertions.empty())
        renumberPositions();
    if (parentsChanged)
        m_evaluationOrderValid = false;
}

} // namespace nereid
