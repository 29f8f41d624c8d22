#include "skin/repulsion.h"

#include "skin/neighbourlists.h"
#include "skin/parallel.h"

#include <algorithm>
#include <cmath>

namespace nereid {

namespace {
// Samples per thread.
constexpr std::size_t kRelaxChunk = 2048;
} // namespace

void relaxSamples(const SkinSolid &solid, std::vector<SkinSample> &samples, int iterations)
{
    std::vector<Eigen::Vector3d> points(samples.size());
    std::vector<double> spacing(samples.size());
    for (size_t i = 0; i < samples.size(); ++i)
        spacing[i] = samples[i].spacing;
    std::vector<double> searchRadius(samples.size());
    for (int it = 0; it < iterations; ++it) {
        // Only the samples near a seam move (creases and corners stay where they are): their
        // neighbours within a spacing.
        for (size_t i = 0; i < samples.size(); ++i) {
            points[i] = samples[i].position;
            const SkinSample &s = samples[i];
            searchRadius[i]
                = s.nearSeam && (s.kind == SampleKind::Ball || s.kind == SampleKind::Cone)
                      ? s.spacing
                      : 0;
        }
        const NeighbourLists neighbours = neighboursWithin(points, searchRadius);
        // Each round reads only the positions it started from (`points`) and writes each
        // sample once, so the samples are shared out among threads with the same result.
        parallelChunks(samples.size(), kRelaxChunk, [&](size_t begin, size_t end, int) {
            for (size_t i = begin; i < end; ++i) {
                SkinSample &s = samples[i];
                if (searchRadius[i] <= 0)
                    continue;
                Eigen::Vector3d push = Eigen::Vector3d::Zero();
                for (size_t k = neighbours.start[i]; k < neighbours.start[i + 1]; ++k) {
                    const size_t j = size_t(neighbours.list[k]);
                    const double d2 = (points[i] - points[j]).squaredNorm();
                    if (d2 <= 0)
                        continue;
                    const double d = std::sqrt(d2);
                    const double reach = std::min(s.spacing, spacing[j]);
                    if (d >= reach)
                        continue;
                    push += (points[i] - points[j]) / d * (1 - d / reach);
                }
                push -= push.dot(s.normal) * s.normal;
                const double len = push.norm();
                if (len <= 0)
                    continue;
                const double step = std::min(0.25 * s.spacing, 0.5 * len * s.spacing);
                SkinSample moved = s;
                moveOnPrimitive(solid, moved, s.position + push / len * step);
                if (!isCovered(solid, moved))
                    s = moved;
            }
        });
    }
}

} // namespace nereid
