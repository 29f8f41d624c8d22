#include "skin/repulsion.h"

#include "skin/parallel.h"
#include "skin/pointindex.h"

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
    for (int it = 0; it < iterations; ++it) {
        for (size_t i = 0; i < samples.size(); ++i)
            points[i] = samples[i].position;
        const PointIndex index(points);
        // Each round reads only the positions it started from (`points`) and writes each
        // sample once, so the samples are shared out among threads with the same result.
        parallelChunks(samples.size(), kRelaxChunk, [&](size_t begin, size_t end, int) {
            std::vector<std::pair<std::uint32_t, double>> found;
            for (size_t i = begin; i < end; ++i) {
                SkinSample &s = samples[i];
                if (!s.nearSeam || s.kind == SampleKind::Crease)
                    continue;
                index.radius(points[i], s.spacing, found);
                Eigen::Vector3d push = Eigen::Vector3d::Zero();
                for (const auto &[j, d2] : found) {
                    if (j == i || d2 <= 0)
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
                bool covered = false;
                solid.forEachNear(moved.position, [&](int other) {
                    if (other != moved.prim
                        && solid.primitiveDistance(other, moved.position) < -1e-12 * s.spacing)
                        covered = true;
                });
                if (!covered)
                    s = moved;
            }
        });
    }
}

} // namespace nereid
