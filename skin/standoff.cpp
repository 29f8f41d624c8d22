#include "skin/standoff.h"

#include "skin/parallel.h"
#include "skin/trianglepoint.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>

namespace nereid {

namespace {
// Points per thread.
constexpr std::size_t kChunk = 8192;
// Unused samples measured against the faces, at most (the octopus has 4, the
// built-in creatures up to 19; the random creatures of the property tests up to 138).
constexpr std::size_t kMostMissed = 64;

} // namespace

double worstStandOff(const SkinSolid &solid,
                     const std::vector<Eigen::Vector3d> &points,
                     const std::vector<SkinFace> &faces,
                     int threads)
{
    // The vertices the faces use (a collapsed one stays in `points`), then the faces' centres.
    std::vector<char> used(points.size(), 0);
    for (const SkinFace &f : faces)
        for (int v : f)
            used[size_t(v)] = 1;
    std::vector<Eigen::Vector3d> asked;
    asked.reserve(points.size() + faces.size());
    for (std::size_t v = 0; v < points.size(); ++v)
        if (used[v])
            asked.push_back(points[v]);
    for (const SkinFace &f : faces)
        asked.push_back((points[size_t(f[0])] + points[size_t(f[1])] + points[size_t(f[2])]) / 3);
    std::vector<double> worst(static_cast<std::size_t>(skinThreads()), 0.0);
    // With `threads` set, chunks of at least that share of the points: no more chunks than that.
    const std::size_t least
        = threads > 0 ? std::max(kChunk, asked.size() / std::size_t(threads)) : kChunk;
    parallelChunks(asked.size(), least, [&](std::size_t begin, std::size_t end, int chunk) {
        double w = 0;
        for (std::size_t i = begin; i < end; ++i) {
            double radius = 0;
            const double d = std::abs(solid.distance(asked[i], &radius));
            w = std::max(w, radius > 0 ? d / radius : std::numeric_limits<double>::infinity());
        }
        worst[size_t(chunk)] = w;
    });
    return *std::max_element(worst.begin(), worst.end());
}

double worstMissedSample(const SkinSolid &solid,
                         std::vector<SkinSample> missed,
                         const std::vector<Eigen::Vector3d> &points,
                         const std::vector<SkinFace> &faces)
{
    // The samples still on the solid's surface at this alpha.
    std::erase_if(missed, [&](SkinSample &s) {
        if (!placeSample(solid, s))
            return true;
        if (s.kind == SampleKind::Ball || s.kind == SampleKind::Cone)
            return isCovered(solid, s);
        return solid.distance(s.position) < -1e-9 * s.spacing; // a crease point a third covers
    });
    if (missed.empty() || faces.empty())
        return 0;
    // The time below goes as samples times faces: at most kMostMissed of them, evenly taken.
    if (missed.size() > kMostMissed) {
        std::vector<SkinSample> some;
        for (std::size_t k = 0; k < kMostMissed; ++k)
            some.push_back(missed[k * missed.size() / kMostMissed]);
        missed = std::move(some);
    }
    // They are few (a handful on the octopus): one pass over the faces, each against every
    // sample for which its box may hold a nearer point than the nearest so far.
    std::vector<double> best2(missed.size(), std::numeric_limits<double>::infinity());
    for (const SkinFace &t : faces) {
        const Eigen::Vector3d &a = points[size_t(t[0])], &b = points[size_t(t[1])],
                              &c = points[size_t(t[2])];
        const Eigen::AlignedBox3d box(a.cwiseMin(b).cwiseMin(c), a.cwiseMax(b).cwiseMax(c));
        for (std::size_t i = 0; i < missed.size(); ++i) {
            const Eigen::Vector3d &p = missed[i].position;
            if (box.squaredExteriorDistance(p) < best2[i])
                best2[i] = std::min(best2[i], (nearestOnTriangle(p, a, b, c) - p).squaredNorm());
        }
    }
    double worst = 0;
    for (std::size_t i = 0; i < missed.size(); ++i) {
        const double radius = solid.localRadius(missed[i].position);
        worst = std::max(worst,
                         radius > 0 ? std::sqrt(best2[i]) / radius
                                    : std::numeric_limits<double>::infinity());
    }
    return worst;
}

} // namespace nereid
