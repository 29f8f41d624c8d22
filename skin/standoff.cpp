#include "skin/standoff.h"

#include "skin/parallel.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace nereid {

namespace {
// Points per thread.
constexpr std::size_t kChunk = 8192;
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

} // namespace nereid
