#pragma once

#include "skin/skinmesh.h"

#include <QString>

namespace nereid {

// Writes the mesh to `path` through OpenMesh's IO; the format follows the suffix: .obj, .ply,
// .stl (binary) or .off. On failure returns false and, if error is given, a message naming the
// file and what to do.
bool exportMesh(const SkinTriMesh &mesh, const QString &path, QString *error = nullptr);

} // namespace nereid
