#pragma once

#include "skin/ballpivoting.h"

#include <Eigen/Core>

#include <functional>
#include <vector>

namespace nereid {

// Removes triangles with an angle under `minAngle` (radians) from a closed, manifold mesh by
// collapsing one of their edges: its first end goes into the second, the two faces on the edge
// go, and the first end's other faces take the second end. Tried for each edge of a sliver,
// shortest first, and kept only where the mesh stays closed and manifold (the edge's ends share
// no neighbours but the two across it), no face turns over or comes out thinner than the ones it
// replaces, and none of the new faces crosses another. A sliver no collapse may remove (a cap,
// its wide corner hemmed in) has an edge flipped instead, longest first, where that widens the
// thinner of the two faces, turns neither over and crosses nothing. A corner of a sliver with
// three faces only, folded into a pocket, is taken out (its faces become the triangle of its
// neighbours, and where that is a needle, its shortest edge is collapsed with it). For the
// slivers pivoting and hole closing leave in pockets at pinched vertices, once
// splitPinchedVertices() has given each sheet its own vertex. The collapsed vertices stay in
// `points`, referenced by no face. With `keepWithin`, a vertex collapsed or taken out must lie
// within keepWithin(vertex) of the faces that take its place (so the mesh keeps to the point of
// the solid it stood for). Returns the number of slivers removed.
int collapseSlivers(const std::vector<Eigen::Vector3d> &points,
                    std::vector<SkinFace> &faces,
                    double minAngle,
                    const std::function<double(int)> &keepWithin = {});

} // namespace nereid
