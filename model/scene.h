#pragma once

#include "model/ballgraph.h"
#include "model/collisionindex.h"
#include "model/pose.h"

#include <QString>

#include <optional>
#include <utility>
#include <vector>

namespace nereid {

/// Why an edit was not made: a sentence for the user, and the colliding pairs (ball ids) when
/// that was the reason.
struct Refusal
{
    QString reason;
    std::vector<std::pair<int, int>> collisions;
};

/// A graph posed at one frame, with the collision index of that pose. Applies changes
/// incrementally: only the balls a change moves are re-evaluated and checked against the rest.
/// The index is rebuilt lazily after setFrame(), at the first question that needs it, so
/// playback (a new frame every tick, no edits) never pays for it.
class Scene
{
public:
    Scene() = default;
    explicit Scene(BallGraph graph, double frame = 0);

    const BallGraph &graph() const { return m_graph; }
    /// Gives the graph away (the scene is empty afterwards).
    BallGraph takeGraph() { return std::move(m_graph); }
    const Pose &pose() const { return m_pose; }
    const CollisionIndex &index() const
    {
        ensureIndex();
        return m_index;
    }
    double frame() const { return m_pose.frame; }

    /// Re-evaluates every ball at \a frame; the index follows when next needed.
    void setFrame(double frame);

    /// Applies \a change unless it creates a colliding pair that did not collide before (spec
    /// section 5); then nothing changes and the refusal names the pairs.
    std::optional<Refusal> tryApply(const GraphChange &change);
    /// Applies or reverts a change known to be valid (undo and redo).
    void apply(const GraphChange &change);
    void revert(const GraphChange &change) { apply(change.inverted()); }

    /// Whether a ball (center, radius) would collide with some ball other than those in
    /// \a linkedIds, at the current pose.
    bool collidesWithOthers(const Eigen::Vector3d &center,
                            double radius,
                            const std::vector<int> &linkedIds) const;

    /// Every colliding unlinked pair at the current frame (ids, i < j).
    std::vector<std::pair<int, int>> collidingPairs() const;

private:
    struct Moved
    {
        std::vector<int> slotList;     ///< parents first
        std::vector<int> removedSlots; ///< slotList of balls the change removed (already freed)
    };
    Moved applyToGraphAndPose(const GraphChange &change);
    void updateIndex(const Moved &moved);
    void ensureIndex() const;

    BallGraph m_graph;
    Pose m_pose;
    mutable CollisionIndex m_index;
    mutable bool m_indexStale = true; ///< the pose moved on since the index was built
};

} // namespace nereid
