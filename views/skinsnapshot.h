#pragma once

#include "model/ballgraph.h"
#include "model/pose.h"
#include "skin/poseinput.h"
#include "skin/skinmesh.h"
#include "views/viewportrenderer.h"

#include <memory>

namespace nereid {

/// The mesh as the viewport draws it: float positions with area-weighted vertex normals.
std::shared_ptr<SkinGeometry> skinGeometry(const SkinTriMesh &mesh);

} // namespace nereid
