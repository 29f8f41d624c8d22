#pragma once

#include "animation/swimcycle.h"
#include "model/edits.h"

#include <vector>

namespace nereid {

/// The Ball1s a swim cycle keys from \a id to its tip: \a id itself when it is a Ball1, then
/// along first children while they are Ball1s. Empty when there is nothing to bend.
std::vector<int> swimChainBalls(const BallGraph &graph, int id);

/// The arc positions and segment lengths (body lengths) of those balls' joints, measured from
/// the first ball's parent centre to the tip ball's far side; \a bodyLength gets the length.
SwimChain swimChainGeometry(const BallGraph &graph,
                            const std::vector<int> &balls,
                            double *bodyLength = nullptr);

/// Writes a swim cycle (animation/swimcycle.h) on \a dof (Theta1 or Theta2) of the chain from
/// \a id to its tip, on top of each angle's value at the start frame. Refused, naming the first
/// frame and pair, when the cycle's pose collides at some whole frame of the period where the
/// creature did not collide before.
EditResult generateSwimCycle(const Scene &scene,
                             int id,
                             const SwimParameters &params,
                             Dof dof = Dof::Theta2);

} // namespace nereid
