#pragma once

#include "skin/ballpivoting.h"

#include <Eigen/Core>

#include <utility>
#include <vector>

namespace nereid {

// Fast, exact versions of the checks in meshchecks.h, for the pipeline: they give the same
// verdicts (and the same crossing pairs) as the reference implementations there, which the
// tests keep as the independent oracle. Both use every thread skinThreads() allows.

// Every pair (i, j), i < j, of faces that trianglesIntersect() reports crossing, in no
// particular order; at most maxPairs of them. A flat uniform grid of the faces' boxes, box
// overlap, then a conservative separating-plane test (it only skips pairs whose vertices lie on
// one side of the other face's plane by far more than rounding) before the exact predicate.
std::vector<std::pair<int, int>> findSelfIntersections(const std::vector<Eigen::Vector3d> &points,
                                                       const std::vector<SkinFace> &faces,
                                                       std::size_t maxPairs = 1000000);

// Same result as checkTopology(points.size(), faces).isClosedManifold(): no degenerate face,
// every directed edge used once and its twin present, every used vertex a single fan of at
// least three faces (two faces on the same three vertices make a flat, doubled piece).
bool isClosedManifold(std::size_t vertexCount, const std::vector<SkinFace> &faces);

// Same verdict as isWatertight() in meshchecks.h: at least four faces, a closed 2-manifold,
// positive enclosed volume and, if asked, no self-intersecting pair of faces.
bool verifyWatertight(const std::vector<Eigen::Vector3d> &points,
                      const std::vector<SkinFace> &faces,
                      bool checkIntersections = true);

} // namespace nereid
