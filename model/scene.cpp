#include "model/scene.h"

#include "model/collisions.h"
#include "model/kinematics.h"

#include <algorithm>
#include <unordered_map>

namespace nereid {

namespace {
constexpr std::size_t kMaxReportedPairs = 32;
// Below this many moved balls, the moved balls are checked against each other pairwise.
constexpr std::size_t kPairwiseLimit = 48;

struct SavedPlacement
{
    Eigen::Vector3d center;
    double radius;
    bool existed;
};
} // namespace

Scene::Scene(BallGraph graph, double frame)
    : m_graph(std::move(graph))
{
    setFrame(frame);
}

void Scene::setFrame(double frame)
{
    evaluatePoseInto(m_pose, m_graph, frame);
    m_indexStale = true;
}

void Scene::ensureIndex() const
{
    if (!m_indexStale)
        return;
    std::vector<double> radii = m_pose.radii;
    for (int slot = 0; slot < m_graph.slotCount(); ++slot) {
        if (!m_graph.isSlotUsed(slot))
            radii[slot] = 0;
    }
    m_index.build(m_pose.centers, radii);
    m_indexStale = false;
}

Scene::Moved Scene::applyToGraphAndPose(const GraphChange &change)
{
    Moved moved;
    for (const BallChange &ball : change.balls) {
        if (ball.isRemoval())
            moved.removedSlots.push_back(m_graph.slotOf(ball.id));
    }
    m_graph.apply(change);
    std::vector<int> changedSlots;
    for (const BallChange &ball : change.balls) {
        if (ball.after)
            changedSlots.push_back(m_graph.slotOf(ball.id));
    }
    moved.slotList = affectedSlots(m_graph, changedSlots);
    m_pose.resize(m_graph.slotCount());
    updatePose(m_pose, m_graph, moved.slotList);
    for (int slot : moved.removedSlots)
        m_pose.radii[slot] = 0;
    return moved;
}

void Scene::updateIndex(const Moved &moved)
{
    if (m_indexStale)
        return; // rebuilt from the new pose when next needed
    for (int slot : moved.removedSlots)
        m_index.remove(slot);
    for (int slot : moved.slotList)
        m_index.update(slot, m_pose.centers[slot], m_pose.radii[slot]);
}

void Scene::apply(const GraphChange &change)
{
    updateIndex(applyToGraphAndPose(change));
}

std::optional<Refusal> Scene::tryApply(const GraphChange &change)
{
    ensureIndex(); // the checks below query it with the places from before the change
    // Remember, before the change, what every ball it can move looked like.
    std::unordered_map<int, const Ball *> before;
    std::vector<int> oldSlotsOfChanged;
    for (const BallChange &ball : change.balls) {
        before.emplace(ball.id, ball.before ? &*ball.before : nullptr);
        if (ball.before)
            oldSlotsOfChanged.push_back(m_graph.slotOf(ball.id));
    }
    const std::vector<int> oldAffected = affectedSlots(m_graph, oldSlotsOfChanged);
    std::unordered_map<int, SavedPlacement> saved; // by id
    saved.reserve(oldAffected.size());
    for (int slot : oldAffected)
        saved.emplace(m_graph.atSlot(slot).id,
                      SavedPlacement{m_pose.centers[slot], m_pose.radii[slot], true});

    const Moved moved = applyToGraphAndPose(change);

    std::vector<char> isMoved(m_graph.slotCount(), 0);
    for (int slot : moved.slotList)
        isMoved[slot] = 1;
    for (int slot : moved.removedSlots)
        isMoved[slot] = 1; // freed: never a partner

    auto parentsBefore = [&](const Ball &ball) -> const Ball * {
        const auto it = before.find(ball.id);
        if (it == before.end())
            return &ball; // unchanged ball: same parents as before
        return it->second;
    };
    auto linkedBefore = [&](const Ball &a, const Ball &b) {
        const Ball *oldA = parentsBefore(a);
        const Ball *oldB = parentsBefore(b);
        return (oldA && oldA->hasParent(b.id)) || (oldB && oldB->hasParent(a.id));
    };
    auto oldPlacement = [&](int slot, const Ball &ball) -> SavedPlacement {
        if (!isMoved[slot])
            return {m_pose.centers[slot], m_pose.radii[slot], true};
        const auto it = saved.find(ball.id);
        return it == saved.end() ? SavedPlacement{{0, 0, 0}, 0, false} : it->second;
    };

    std::vector<std::pair<int, int>> newCollisions;
    auto check = [&](int a, int b) {
        if (newCollisions.size() >= kMaxReportedPairs)
            return;
        if (!spheresCollide(m_pose.centers[a], m_pose.radii[a], m_pose.centers[b], m_pose.radii[b]))
            return;
        const Ball &ballA = m_graph.atSlot(a);
        const Ball &ballB = m_graph.atSlot(b);
        if (isLinkedPair(ballA, ballB))
            return;
        const SavedPlacement oldA = oldPlacement(a, ballA);
        const SavedPlacement oldB = oldPlacement(b, ballB);
        const bool collidedBefore
            = oldA.existed && oldB.existed && !linkedBefore(ballA, ballB)
              && spheresCollide(oldA.center, oldA.radius, oldB.center, oldB.radius);
        if (!collidedBefore)
            newCollisions.emplace_back(std::min(ballA.id, ballB.id), std::max(ballA.id, ballB.id));
    };

    // Moved balls against the unmoved rest, through the index (which still holds old places).
    for (int a : moved.slotList) {
        m_index.query(m_pose.centers[a], m_pose.radii[a], [&](int b) {
            if (!isMoved[b])
                check(a, b);
        });
    }
    // Moved balls among themselves.
    if (moved.slotList.size() <= kPairwiseLimit) {
        for (std::size_t i = 0; i < moved.slotList.size(); ++i)
            for (std::size_t j = i + 1; j < moved.slotList.size(); ++j)
                check(moved.slotList[i], moved.slotList[j]);
    } else {
        CollisionIndex local;
        std::vector<Eigen::Vector3d> centers(m_graph.slotCount(), Eigen::Vector3d::Zero());
        std::vector<double> radii(m_graph.slotCount(), 0.0);
        for (int slot : moved.slotList) {
            centers[slot] = m_pose.centers[slot];
            radii[slot] = m_pose.radii[slot];
        }
        local.build(centers, radii);
        for (int a : moved.slotList) {
            local.query(m_pose.centers[a], m_pose.radii[a], [&](int b) {
                if (b > a)
                    check(a, b);
            });
        }
    }

    if (newCollisions.empty()) {
        updateIndex(moved);
        return std::nullopt;
    }

    // Refused: put the graph back and re-place what moved.
    const GraphChange inverse = change.inverted();
    m_graph.apply(inverse);
    std::vector<int> restoredSlots;
    for (const BallChange &ball : inverse.balls) {
        if (ball.after)
            restoredSlots.push_back(m_graph.slotOf(ball.id));
    }
    const std::vector<int> toRestore = affectedSlots(m_graph, restoredSlots);
    updatePose(m_pose, m_graph, toRestore);
    for (int slot = 0; slot < m_graph.slotCount(); ++slot) {
        if (!m_graph.isSlotUsed(slot) && slot < m_pose.slotCount())
            m_pose.radii[slot] = 0;
    }
    std::sort(newCollisions.begin(), newCollisions.end());
    newCollisions.erase(std::unique(newCollisions.begin(), newCollisions.end()),
                        newCollisions.end());
    Refusal refusal;
    const auto [first, second] = newCollisions.front();
    refusal.reason
        = newCollisions.size() == 1
              ? QStringLiteral("ball %1 would collide with ball %2").arg(first).arg(second)
              : QStringLiteral("ball %1 would collide with ball %2 (and %3 more pairs)")
                    .arg(first)
                    .arg(second)
                    .arg(newCollisions.size() - 1);
    refusal.collisions = std::move(newCollisions);
    return refusal;
}

bool Scene::collidesWithOthers(const Eigen::Vector3d &center,
                               double radius,
                               const std::vector<int> &linkedIds) const
{
    bool collides = false;
    index().query(center, radius, [&](int slot) {
        if (collides || !m_graph.isSlotUsed(slot))
            return;
        const int id = m_graph.atSlot(slot).id;
        if (std::find(linkedIds.begin(), linkedIds.end(), id) != linkedIds.end())
            return;
        collides = spheresCollide(center, radius, m_pose.centers[slot], m_pose.radii[slot]);
    });
    return collides;
}

std::vector<std::pair<int, int>> Scene::collidingPairs() const
{
    return nereid::collidingPairs(m_graph, m_pose, index());
}

} // namespace nereid
