#include "skin/coveredvertices.h"

#include "skin/facegrid.h"
#include "skin/meshchecks.h"
#include "skin/meshrefine.h"
#include "skin/parallel.h"

#include <algorithm>
#include <cmath>
#include <optional>

namespace nereid {

namespace {

using Vec = Eigen::Vector3d;

// A vertex deeper inside the solid than this, in local radii, is moved out (the property tests
// allow 5%).
constexpr double kCoveredDepth = 0.01;
// How far along its way out a vertex goes: all the way if its faces allow, else the first of
// these that they allow.
constexpr double kMoveFractions[] = {1.0, 0.8, 0.6, 0.4};
// Vertices per thread when they are looked over.
constexpr std::size_t kScanChunk = 4096;

// A point of the solid's surface within `reach` of p, the vertex of sample `own`, or nothing.
// Where sampleNear() finds none (p is covered by a primitive past the crease it would snap to):
// the crease of own's primitive and the one covering p, or where that is covered by a third, the
// corner of the three (for a crease sample, of its two and the one covering p); failing those,
// the surface hopOutOfSolid() reaches.
std::optional<SkinSample> surfaceSampleNear(
    const SkinSolid &solid, const SkinSample &own, const Vec &p, double reach, double resolution)
{
    SkinSample found;
    if (sampleNear(solid, p, reach, resolution, &found))
        return found;
    if (own.prim < 0)
        return std::nullopt;
    const bool onCrease = own.kind == SampleKind::Crease;
    const int a = own.prim;
    int b = onCrease ? own.prim2 : solid.coveringPrimitive(p, a);
    if (b < 0)
        return std::nullopt;
    Vec q = p;
    int c = -1;
    if (onCrease) {
        c = solid.coveringPrimitive(p, a, b);
    } else if (projectToCrease(solid, a, b, q, reach)) {
        c = solid.coveringPrimitive(q, a, b);
        if (c < 0 && (q - p).norm() <= reach)
            return creaseSample(solid, a, b, q, own.spacing);
    }
    // (From the crease point, which may lie nearly as far from p on the other side.)
    if (c >= 0 && projectToCorner(solid, a, b, c, q, 2 * reach)
        && solid.coveringPrimitive(q, a, b, c) < 0 && (q - p).norm() <= reach)
        return cornerSample(solid, a, b, c, q, own.spacing);
    return hopOutOfSolid(solid, own, p, reach, resolution);
}

} // namespace

int uncoverVertices(const SkinSolid &solid,
                    std::vector<SkinSample> &samples,
                    std::vector<Vec> &points,
                    const std::vector<SkinFace> &faces,
                    double resolution)
{
    std::vector<char> used(points.size(), 0);
    for (const SkinFace &f : faces)
        for (int v : f)
            used[size_t(v)] = 1;
    // The covered vertices, looked for on all cores (each chunk's in order).
    std::vector<std::vector<int>> perChunk(static_cast<size_t>(skinThreads()));
    parallelChunks(points.size(), kScanChunk, [&](size_t begin, size_t end, int chunk) {
        for (size_t v = begin; v < end; ++v) {
            if (!used[v])
                continue;
            double radius = 0;
            const double d = solid.distance(points[v], &radius);
            if (d < -kCoveredDepth * radius)
                perChunk[size_t(chunk)].push_back(int(v));
        }
    });
    std::vector<int> covered;
    for (const auto &list : perChunk)
        covered.insert(covered.end(), list.begin(), list.end());
    if (covered.empty())
        return 0;

    std::vector<int> slot(points.size(), -1); // covered vertex -> its star below
    for (size_t k = 0; k < covered.size(); ++k)
        slot[size_t(covered[k])] = int(k);
    std::vector<std::vector<int>> star(covered.size());
    for (size_t f = 0; f < faces.size(); ++f)
        for (int v : faces[f])
            if (slot[size_t(v)] >= 0)
                star[size_t(slot[size_t(v)])].push_back(int(f));
    FaceGrid grid(points, faces, FaceGrid::typicalCell(points, faces));
    std::vector<Vec> before;
    int moved = 0;
    for (size_t k = 0; k < covered.size(); ++k) {
        const int v = covered[k];
        const Vec old = points[size_t(v)];
        const double oldDistance = solid.distance(old);
        double reach = 0;
        for (int f : star[k])
            for (int u : faces[size_t(f)])
                reach = std::max(reach, (points[size_t(u)] - old).norm());
        const std::optional<SkinSample> s
            = surfaceSampleNear(solid, samples[size_t(v)], old, reach, resolution);
        if (!s)
            continue;
        before.clear();
        for (int f : star[k])
            before.push_back(faceNormal(points, faces[size_t(f)]));
        // All the way out if its faces allow, or failing that as far as they do.
        double taken = 0;
        for (const double fraction : kMoveFractions) {
            points[size_t(v)] = old + fraction * (s->position - old);
            bool ok = fraction == 1 || solid.distance(points[size_t(v)]) > oldDistance;
            for (size_t i = 0; i < star[k].size() && ok; ++i)
                ok = faceNormal(points, faces[size_t(star[k][i])]).dot(before[i]) > 0;
            for (int f : star[k])
                grid.insert(f);
            for (size_t i = 0; i < star[k].size() && ok; ++i)
                ok = !grid.crosses(star[k][i]);
            if (ok) {
                taken = fraction;
                break;
            }
        }
        if (taken == 0) {
            points[size_t(v)] = old;
            for (int f : star[k])
                grid.insert(f);
            continue;
        }
        if (taken == 1)
            samples[size_t(v)] = *s;
        else // short of the surface: the sample keeps its primitive and normal
            samples[size_t(v)].position = points[size_t(v)];
        ++moved;
    }
    return moved;
}

} // namespace nereid
