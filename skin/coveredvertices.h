#pragma once

#include "skin/ballpivoting.h"
#include "skin/sampling.h"
#include "skin/solid.h"

#include <Eigen/Core>

#include <vector>

namespace nereid {

// Moves the mesh's vertices that lie inside the solid (deeper than 1% of the local radius) out
// onto its surface. The volume search leaves such vertices where a crease point is covered by a
// third primitive once alpha shrinks, and a point put in by a corner can start out so. Each goes
// to the surface point sampleNear() finds within its longest edge, or where there is none, to
// the crease of its primitive and the one covering it, or the corner where that crease (or its
// own) meets a third, or out across the covering primitive; as a sample, so it keeps following
// alpha. Where that would turn one of the vertex's faces over or make it cross another face,
// the vertex goes 80%, 60% or 40% of the way instead (the first its faces allow, its sample
// keeping its primitive and normal), or stays. `samples` and `points` are parallel; returns the
// number of vertices moved.
int uncoverVertices(const SkinSolid &solid,
                    std::vector<SkinSample> &samples,
                    std::vector<Eigen::Vector3d> &points,
                    const std::vector<SkinFace> &faces,
                    double resolution);

} // namespace nereid
