#pragma once

#include "model/ballgraph.h"
#include "model/pose.h"
#include "skin/skininput.h"

namespace nereid {

/// The skin's snapshot of a pose: every ball (document order) at its centre and radius, and one
/// link per (ball, parent) pair, as indices into those balls. Shared by the editor's live skin
/// and `nereid-cli skin`.
SkinInput skinInputFromPose(const BallGraph &graph, const Pose &pose);

} // namespace nereid
