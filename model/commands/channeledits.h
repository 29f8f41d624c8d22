#pragma once

#include "model/edits.h"

#include <set>
#include <vector>

namespace nereid {

// Key edits of the timeline and the curve editor: pure functions like those of model/edits.h,
// each a change of whole balls (so the undo command is the usual ApplyGraphChange) or a refusal.

/// One animatable channel of a document: a ball and one of its DOFs (Rotation for a root's
/// quaternion channel).
struct ChannelRef
{
    int ballId = -1;
    Dof dof = Dof::Radius;

    bool operator==(const ChannelRef &) const = default;
    auto operator<=>(const ChannelRef &) const = default;
};

/// The channels a ball of \a kind has, in the order the curve editor lists them.
std::vector<Dof> channelDofs(BallKind kind);

/// The scalar channel \a ref names in \a graph, or nullptr (no such ball, or Rotation).
const Channel *findChannel(const BallGraph &graph, const ChannelRef &ref);

/// The frames (sorted, distinct) at which any channel of the balls \a ids has a key.
std::vector<double> keyFramesOf(const BallGraph &graph, const std::vector<int> &ids);

/// Replaces scalar channels by new ones (each must be a channel of its ball's kind, keys sorted
/// and distinct, radius keys positive). One change for all of them.
EditResult replaceChannels(const Scene &scene,
                           const std::vector<std::pair<ChannelRef, Channel>> &channels);

/// Moves every key at one of \a frames, on every channel of the balls \a ids, by \a delta frames.
/// Refused when a moved key would land on a key that stays.
EditResult retimeKeys(const Scene &scene,
                      const std::vector<int> &ids,
                      const std::set<double> &frames,
                      double delta);

/// Removes every key at one of \a frames on every channel of the balls \a ids.
EditResult deleteKeysAt(const Scene &scene,
                        const std::vector<int> &ids,
                        const std::set<double> &frames);

/// Sets the extrapolation of channels (cycle ↔ constant is what Shift+E toggles).
EditResult setExtrapolation(const Scene &scene,
                            const std::vector<ChannelRef> &channels,
                            Extrapolation extrapolation);

} // namespace nereid
