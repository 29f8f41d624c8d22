#include "skin/buildskin.h"

#include "skin/ballpivoting.h"
#include "skin/holeclosing.h"
#include "skin/meshchecks.h"
#include "skin/repulsion.h"
#include "skin/sampling.h"
#include "skin/solid.h"
#include "skin/volumesearch.h"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace nereid {

namespace {

using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point t)
{
    return std::chrono::duration<double, std::milli>(Clock::now() - t).count();
}

bool isCancelled(const std::atomic<bool> *cancel)
{
    return cancel && cancel->load(std::memory_order_relaxed);
}

// Ball radius of the pivoting, relative to the local sample spacing.
constexpr double kPivotFactor = 1.3;
// Remesh when the alpha search moved alpha by more than this (relative).
constexpr double kRemeshAlphaChange = 0.02;

// Samples, faces over the used samples only, and pass statistics.
struct Surface
{
    std::vector<SkinSample> samples;
    std::vector<SkinFace> faces;
    int holes = 0;
    bool ok = true;
};

Surface meshSurface(SkinSolid &solid, double resolution, SkinTimings &t,
                    const std::atomic<bool> *cancel)
{
    Surface s;
    auto t0 = Clock::now();
    s.samples = sampleSurface(solid, resolution, cancel);
    t.sampling += msSince(t0);
    if (isCancelled(cancel))
        return s;
    t0 = Clock::now();
    relaxSamples(solid, s.samples, 2);
    t.repulsion += msSince(t0);
    t0 = Clock::now();
    PivotStats pivotStats;
    s.faces = pivotBall(s.samples, solid, kPivotFactor, &pivotStats, cancel);
    t.pivoting += msSince(t0);
    if (isCancelled(cancel))
        return s;
    t0 = Clock::now();
    std::vector<Eigen::Vector3d> points(s.samples.size());
    for (size_t i = 0; i < s.samples.size(); ++i)
        points[i] = s.samples[i].position;
    const HoleStats holes = closeHoles(points, s.faces);
    s.holes = holes.loops;
    s.ok = holes.unclosed == 0;
    // Keep only the samples the faces use.
    std::vector<int> remap(s.samples.size(), -1);
    std::vector<SkinSample> used;
    for (auto &f : s.faces)
        for (int &v : f) {
            if (remap[size_t(v)] < 0) {
                remap[size_t(v)] = int(used.size());
                used.push_back(s.samples[size_t(v)]);
            }
            v = remap[size_t(v)];
        }
    s.samples = std::move(used);
    t.closing += msSince(t0);
    return s;
}

} // namespace

SkinMesh buildSkin(const SkinInput &input, const SkinOptions &options,
                   const std::atomic<bool> *cancel)
{
    const auto start = Clock::now();
    SkinMesh out;
    SkinSolid solid(input, 1.0);
    out.targetVolume = solid.targetVolume();
    if (solid.ballCount() == 0)
        return out;

    double alpha = options.preserveVolume
                       ? (options.alphaHint > 0 ? options.alphaHint : (input.links.empty() ? 1.0 : 0.9))
                       : std::clamp(options.alpha, 1e-3, 1.0);
    Surface surface;
    std::vector<Eigen::Vector3d> points;
    for (int pass = 0; pass < 2; ++pass) {
        solid.setAlpha(alpha);
        surface = meshSurface(solid, options.resolution, out.timings, cancel);
        if (isCancelled(cancel)) {
            out.cancelled = true;
            return out;
        }
        auto t0 = Clock::now();
        points.resize(surface.samples.size());
        for (size_t i = 0; i < surface.samples.size(); ++i)
            points[i] = surface.samples[i].position;
        double found = alpha;
        if (options.preserveVolume && !surface.faces.empty()) {
            const AlphaSearch search = searchAlpha(solid, surface.samples, surface.faces,
                                                   out.targetVolume, points, 2e-4, 1.1, cancel);
            found = search.alpha;
        }
        out.timings.volume += msSince(t0);
        if (isCancelled(cancel)) {
            out.cancelled = true;
            return out;
        }
        t0 = Clock::now();
        out.watertight = surface.ok
                         && isWatertight(points, surface.faces, options.checkSelfIntersections);
        out.timings.checks += msSince(t0);
        const bool moved = std::abs(found - alpha) > kRemeshAlphaChange * alpha;
        alpha = found;
        if (pass == 1 || (!moved && out.watertight))
            break;
        ++out.remeshes;
    }
    out.alpha = alpha;
    out.holesClosed = surface.holes;
    out.sampleCount = int(surface.samples.size());
    out.volume = enclosedVolume(points, surface.faces);

    const auto t0 = Clock::now();
    SkinTriMesh &mesh = out.mesh;
    mesh.reserve(points.size(), surface.faces.size() * 3 / 2, surface.faces.size());
    std::vector<SkinTriMesh::VertexHandle> handles;
    handles.reserve(points.size());
    for (size_t i = 0; i < points.size(); ++i) {
        handles.push_back(mesh.add_vertex(SkinTriMesh::Point(points[i].x(), points[i].y(),
                                                             points[i].z())));
        const Eigen::Vector3d &n = surface.samples[i].normal;
        mesh.set_normal(handles.back(), SkinTriMesh::Normal(n.x(), n.y(), n.z()));
    }
    size_t added = 0;
    for (const auto &f : surface.faces)
        if (mesh.add_face(handles[size_t(f[0])], handles[size_t(f[1])], handles[size_t(f[2])])
                .is_valid())
            ++added;
    if (added != surface.faces.size())
        out.watertight = false; // OpenMesh refused a non-manifold face
    mesh.update_face_normals();
    out.timings.output = msSince(t0);
    out.ms = msSince(start);
    return out;
}

} // namespace nereid
