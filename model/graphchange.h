#pragma once

#include "model/ball.h"

#include <optional>
#include <vector>

namespace nereid {

/// One ball's part of a change: inserted (no before), removed (no after) or replaced (both).
/// `position` is the ball's place in document order: in the state after the change for an
/// inserted ball, in the state before it for a removed one; unused for a replacement.
struct BallChange
{
    int id = -1;
    std::optional<Ball> before;
    std::optional<Ball> after;
    int position = -1;

    bool isInsertion() const { return !before && after; }
    bool isRemoval() const { return before && !after; }
    bool isReplacement() const { return before && after; }
};

/// A reversible change to a BallGraph: the delta an edit produces, applied and reverted by the
/// graph and owned by the undo command. Holds only the balls it touches, never a whole copy.
struct GraphChange
{
    std::vector<BallChange> balls;

    bool isEmpty() const { return balls.empty(); }
    /// The change that undoes this one.
    GraphChange inverted() const;
    /// Adds a replacement of \a before by \a after (merging with an earlier entry of that id).
    void replace(const Ball &before, const Ball &after);
};

} // namespace nereid
