#include "skin/repulsion.h"

#include "skin/pointindex.h"

#include <algorithm>
#include <cmath>

namespace nereid {

namespace {

// Re-expresses a point moved off a ball or cone as that primitive's parameters and puts it back
// on the primitive's surface.
void reparametrize(const SkinSolid &solid, SkinSample &s, const Eigen::Vector3d &target)
{
    if (s.kind == SampleKind::Ball) {
        const Eigen::Vector3d v = target - solid.ball(s.prim).center;
        if (v.norm() > 0)
            s.dir = v.normalized();
    } else if (s.kind == SampleKind::Cone) {
        const auto [ia, ib] = solid.coneBalls(s.prim);
        const Eigen::Vector3d a = solid.ball(ia).center;
        const Eigen::Vector3d u = solid.coneAxis(s.prim);
        const Eigen::Vector3d v = target - a;
        Eigen::Vector3d radial = v - v.dot(u) * u;
        if (radial.norm() <= 0)
            return;
        s.dir = radial.normalized();
        // Nearest point on the generatrix through the new azimuth.
        const Eigen::Vector3d p0 = solid.conePoint(s.prim, 0, s.dir);
        const Eigen::Vector3d p1 = solid.conePoint(s.prim, 1, s.dir);
        const Eigen::Vector3d g = p1 - p0;
        s.t = std::clamp((target - p0).dot(g) / g.squaredNorm(), 0.0, 1.0);
        (void) ib;
    }
    placeSample(solid, s);
}

} // namespace

void relaxSamples(const SkinSolid &solid, std::vector<SkinSample> &samples, int iterations)
{
    std::vector<Eigen::Vector3d> points(samples.size());
    std::vector<std::pair<std::uint32_t, double>> found;
    for (int it = 0; it < iterations; ++it) {
        for (size_t i = 0; i < samples.size(); ++i)
            points[i] = samples[i].position;
        PointIndex index(points);
        for (size_t i = 0; i < samples.size(); ++i) {
            SkinSample &s = samples[i];
            if (!s.nearSeam || s.kind == SampleKind::Crease)
                continue;
            index.radius(points[i], s.spacing, found);
            Eigen::Vector3d push = Eigen::Vector3d::Zero();
            for (const auto &[j, d2] : found) {
                if (j == i || d2 <= 0)
                    continue;
                const double d = std::sqrt(d2);
                const double reach = std::min(s.spacing, samples[j].spacing);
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
            reparametrize(solid, moved, s.position + push / len * step);
            bool covered = false;
            solid.forEachNear(moved.position, [&](int other) {
                if (other != moved.prim
                    && solid.primitiveDistance(other, moved.position) < -1e-12 * s.spacing)
                    covered = true;
            });
            if (!covered)
                s = moved;
        }
    }
}

} // namespace nereid
