#pragma once

#include "skin/ballpivoting.h"
#include "skin/skinmesh.h"

#include <Eigen/Core>

#include <vector>

namespace nereid {

// Fills the empty `mesh` with the vertices (and their normals) and faces given, and computes the
// face normals. A mesh known to be a closed 2-manifold (isClosedManifold(), as the skin's
// verified meshes are) gets its halfedges straight from the face list: each corner is paired
// with the opposite one in a bucket of its edge's lower vertex, and each edge is made once,
// several times faster than OpenMesh's add_face(), which looks for each new face's place around
// its vertices. Any other mesh goes through add_face(). Returns how many faces the mesh took
// (add_face() refuses faces that would make it non-manifold).
size_t fillTriMesh(SkinTriMesh &mesh,
                   const std::vector<Eigen::Vector3d> &points,
                   const std::vector<Eigen::Vector3d> &normals,
                   const std::vector<SkinFace> &faces,
                   bool closedManifold);

} // namespace nereid
