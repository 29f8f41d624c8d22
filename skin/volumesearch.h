#pragma once

#include "skin/ballpivoting.h"
#include "skin/sampling.h"

#include <atomic>
#include <vector>

namespace nereid {

// Moves every sample onto the solid at `alpha` (each with the primitive, or the crease, it lies
// on), writes their positions to `points` and returns the enclosed volume of `faces` over them
// (world units cubed). The connectivity is kept.
double meshVolumeAt(SkinSolid &solid,
                    std::vector<SkinSample> &samples,
                    const std::vector<SkinFace> &faces,
                    double alpha,
                    std::vector<Eigen::Vector3d> &points);

// Result of searchAlpha.
struct AlphaSearch
{
    double alpha = 1;
    double volume = 0;
    int steps = 0;
    bool converged = false;
};

// Binary search for the alpha at which the mesh (samples moved with their primitives, faces
// fixed) encloses `target` within relative `tolerance`. Alpha is searched in
// (0, min(maxAlpha, 1)]: the spec's range. The samples' lift (sampling.h) keeps the mesh from
// being inscribed, so a lone ball reaches its volume by alpha 1; where a coarse mesh still falls
// short there, the lifted samples' lift is raised by one factor until it does. Leaves the samples
// (their lift too) and points at the alpha found.
AlphaSearch searchAlpha(SkinSolid &solid,
                        std::vector<SkinSample> &samples,
                        const std::vector<SkinFace> &faces,
                        double target,
                        std::vector<Eigen::Vector3d> &points,
                        double tolerance = 2e-4,
                        double maxAlpha = 1.1,
                        const std::atomic<bool> *cancel = nullptr);

} // namespace nereid
