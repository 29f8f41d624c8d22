#include "skin/meshrepair.h"

#include "skin/facegrid.h"
#include "skin/pointindex.h"
#include "skin/repulsion.h"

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
// A patch's hole reaches this many of its vertices' spacings from a point beyond the bound
// (1.5 and 3 met every bound as often on small creatures, within 2 of 400; on creatures of 60
// balls 1.5 met it on 8 of 15, against 11)...
constexpr double kPatchReach = 2;
// ...and it takes the fresh samples at least this many of their spacings from the faces kept.
constexpr double kPatchClear = 0.5;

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
    const bool pointInLongFaces = true;
    RefineStats stats
        = refineMesh(solid, samples, points, faces, resolution, cancel, nullptr, pointInLongFaces);
    const RefineStats again
        = refineMesh(solid, samples, points, faces, resolution, cancel, nullptr, pointInLongFaces);
    stats.splits += again.splits;
    stats.inserted += again.inserted;
    stats.leftOff = again.leftOff;
    stats.moves += again.moves;
    stats.flips += again.flips;
    stats.relaxed += again.relaxed;
    stats.rejected += again.rejected;
    return stats;
}

PatchCut cutPatches(SkinSolid &solid,
                    const std::vector<SkinSample> &samples,
                    const std::vector<Eigen::Vector3d> &points,
                    const std::vector<SkinFace> &faces,
                    const std::vector<Eigen::Vector3d> &off,
                    double resolution,
                    const std::atomic<bool> *cancel,
                    double reachFactor,
                    double detailStep)
{
    PatchCut out;
    if (off.empty() || faces.empty()) {
        out.kept = faces;
        return out;
    }
    const PointIndex index(off);
    const auto withinReach = [&](const Eigen::Vector3d &p, double spacing) {
        std::uint32_t nearest[1];
        double d2[1];
        const double reach = kPatchReach * reachFactor * spacing;
        return index.nearest(p, 1, nearest, d2) == 1 && d2[0] < reach * reach;
    };
    std::vector<char> cut(points.size(), 0);
    for (std::size_t v = 0; v < points.size(); ++v)
        cut[v] = withinReach(points[v], samples[v].spacing);
    std::vector<char> keptVertex(points.size(), 0);
    for (const SkinFace &f : faces)
        if (!cut[size_t(f[0])] && !cut[size_t(f[1])] && !cut[size_t(f[2])]) {
            out.kept.push_back(f);
            for (int v : f)
                keptVertex[size_t(v)] = 1;
        }
    std::vector<float> details = solid.details();
    sampleFinerNear(solid, off, detailStep);
    std::vector<SkinSample> fresh = sampleSurface(solid, resolution, cancel);
    solid.setDetails(std::move(details));
    if (cancel && cancel->load(std::memory_order_relaxed))
        return {};
    relaxSamples(solid, fresh, kRepulsionRounds);
    // A fresh sample lies in a hole where the mesh's vertex nearest it is one no kept face uses.
    FaceGrid keptGrid(points, out.kept, FaceGrid::typicalCell(points, out.kept));
    const PointIndex allIndex(points);
    for (const SkinSample &s : fresh) {
        // (Drawn up to kDetailStep finer there: the reach in the spacings of the faces cut.)
        if (!withinReach(s.position, s.spacing * kDetailStep))
            continue;
        std::uint32_t nearest[1];
        double d2[1];
        if (allIndex.nearest(s.position, 1, nearest, d2) == 1 && keptVertex[nearest[0]])
            continue;
        double distance = 0;
        if (keptGrid.nearestFace(s.position, s.normal, &distance) >= 0
            && distance < kPatchClear * s.spacing)
            continue;
        out.fresh.push_back(s);
    }
    return out;
}

} // namespace nereid
