#include "skin/meshrepair.h"

#include "skin/pointindex.h"

#include <cstdint>
#include <utility>

namespace nereid {

namespace {

// The vertices within this many of their spacings of a point beyond the bound...
constexpr double kRepairReach = 1.5;
// ...take this share of their spacing (and so do the points put in). Meshes meeting every bound
// after a mend, of the independent-radii creatures: with the spacings as they were, the points
// went in at few places (refinement refused the slivers a coarse face would make), at half they
// went in at most.
constexpr double kRepairSpacing = 0.5;
// A point goes onto the solid within this many local radii of where it was found.
constexpr double kMostMove = 0.5;

} // namespace

RefineStats refineWhereOff(const SkinSolid &solid,
                           std::vector<SkinSample> &samples,
                           std::vector<Eigen::Vector3d> &points,
                           std::vector<SkinFace> &faces,
                           const std::vector<Eigen::Vector3d> &off,
                           double resolution,
                           const std::atomic<bool> *cancel)
{
    if (off.empty() || faces.empty())
        return {};
    // Each vertex's nearest point beyond the bound: with many of each, through a kd-tree.
    const PointIndex index(off);
    for (std::size_t v = 0; v < samples.size(); ++v) {
        std::uint32_t nearest[1];
        double d2[1];
        const double reach = kRepairReach * samples[v].spacing;
        if (index.nearest(points[v], 1, nearest, d2) == 1 && d2[0] < reach * reach)
            samples[v].spacing *= kRepairSpacing;
    }
    for (const Eigen::Vector3d &q : off) {
        SkinSample s;
        if (!sampleNear(solid, q, kMostMove * solid.localRadius(q), resolution, &s))
            continue;
        s.spacing *= kRepairSpacing;
        samples.push_back(s);
        points.push_back(s.position);
    }
    RefineStats stats = refineMesh(solid, samples, points, faces, resolution, cancel);
    const RefineStats again = refineMesh(solid, samples, points, faces, resolution, cancel);
    stats.splits += again.splits;
    stats.inserted += again.inserted;
    stats.leftOff = again.leftOff;
    stats.moves += again.moves;
    stats.flips += again.flips;
    stats.relaxed += again.relaxed;
    stats.rejected += again.rejected;
    return stats;
}

} // namespace nereid
