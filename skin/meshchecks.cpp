#include "skin/meshchecks.h"

#include "skin/unionfind.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>
#include <unordered_map>

namespace nereid {

namespace {

using Vec = Eigen::Vector3d;

std::uint64_t edgeKey(int a, int b)
{
    return (std::uint64_t(std::uint32_t(a)) << 32) | std::uint32_t(b);
}

// Does segment [s0, s1] cross triangle (a, b, c) (strictly inside both)?
bool segmentHitsTriangle(const Vec &s0, const Vec &s1, const Vec &a, const Vec &b, const Vec &c)
{
    const Vec dir = s1 - s0;
    const Vec e1 = b - a;
    const Vec e2 = c - a;
    const Vec h = dir.cross(e2);
    const double det = e1.dot(h);
    const double scale = e1.norm() * e2.norm() * dir.norm();
    if (std::abs(det) <= 1e-14 * scale)
        return false; // parallel (coplanar cases are not counted)
    const double inv = 1 / det;
    const Vec s = s0 - a;
    const double u = inv * s.dot(h);
    constexpr double eps = 1e-10;
    if (u < eps || u > 1 - eps)
        return false;
    const Vec q = s.cross(e1);
    const double v = inv * dir.dot(q);
    if (v < eps || u + v > 1 - eps)
        return false;
    const double t = inv * e2.dot(q);
    return t > eps && t < 1 - eps;
}

// Two faces across an edge whose normals' dot is below this (folded back to within 2.6 degrees
// of each other) count as crossing: hole closing's fans and last triangles made such fins in 52
// of the 1 792 meshes of creatures 300-1299, which the crossing tests passed.
constexpr double kOverlappingFold = -0.999;
// Twice a face's area over its edge squared: a height of 1% of the edge.
constexpr double kNeedle = 0.01;

} // namespace

bool trianglesIntersect(const std::vector<Vec> &p, const SkinFace &f, const SkinFace &g)
{
    int shared = 0;
    int sf = -1, sg = -1;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            if (f[size_t(i)] == g[size_t(j)]) {
                ++shared;
                sf = i;
                sg = j;
            }
    const auto P = [&](int v) -> const Vec & { return p[size_t(v)]; };
    if (shared == 2) {
        // Across their shared edge, two faces folded flat onto each other overlap (or all but
        // touch, which a strict test would call the same). A needle's plane (its height under
        // 1% of the edge) is not defined well enough to tell.
        int unshared = 0;
        while (std::find(g.begin(), g.end(), f[size_t(unshared)]) != g.end())
            ++unshared;
        const double edge2
            = (P(f[size_t((unshared + 1) % 3)]) - P(f[size_t((unshared + 2) % 3)])).squaredNorm();
        const Vec fn = (P(f[1]) - P(f[0])).cross(P(f[2]) - P(f[0]));
        const Vec gn = (P(g[1]) - P(g[0])).cross(P(g[2]) - P(g[0]));
        const double fa = fn.norm(), ga = gn.norm();
        return fa > kNeedle * edge2 && ga > kNeedle * edge2
               && fn.dot(gn) < kOverlappingFold * fa * ga;
    }
    if (shared > 2)
        return false;
    if (shared == 1) {
        // Only the edges opposite the shared vertex can cross the other face.
        const int f1 = f[size_t((sf + 1) % 3)], f2 = f[size_t((sf + 2) % 3)];
        const int g1 = g[size_t((sg + 1) % 3)], g2 = g[size_t((sg + 2) % 3)];
        return segmentHitsTriangle(P(f1), P(f2), P(g[0]), P(g[1]), P(g[2]))
               || segmentHitsTriangle(P(g1), P(g2), P(f[0]), P(f[1]), P(f[2]));
    }
    for (int i = 0; i < 3; ++i) {
        if (segmentHitsTriangle(
                P(f[size_t(i)]), P(f[size_t((i + 1) % 3)]), P(g[0]), P(g[1]), P(g[2])))
            return true;
        if (segmentHitsTriangle(
                P(g[size_t(i)]), P(g[size_t((i + 1) % 3)]), P(f[0]), P(f[1]), P(f[2])))
            return true;
    }
    return false;
}

TopologyReport checkTopology(size_t vertexCount, const std::vector<SkinFace> &faces)
{
    TopologyReport r;
    std::unordered_map<std::uint64_t, int> directed;
    directed.reserve(faces.size() * 3);
    for (const auto &f : faces) {
        if (f[0] == f[1] || f[1] == f[2] || f[2] == f[0]) {
            ++r.degenerateFaces;
            continue;
        }
        for (int i = 0; i < 3; ++i)
            ++directed[edgeKey(f[size_t(i)], f[size_t((i + 1) % 3)])];
    }
    for (const auto &[key, count] : directed) {
        if (count > 1)
            ++r.nonManifoldEdges;
        const int a = int(key >> 32), b = int(key & 0xffffffffu);
        if (!directed.count(edgeKey(b, a)))
            ++r.boundaryEdges;
    }
    // Vertex fans: the link of each vertex (the opposite edges of its faces) must be one cycle.
    std::vector<std::vector<std::pair<int, int>>> link(vertexCount);
    for (const auto &f : faces)
        for (int i = 0; i < 3; ++i)
            link[size_t(f[size_t(i)])].emplace_back(f[size_t((i + 1) % 3)], f[size_t((i + 2) % 3)]);
    UnionFind pieces(vertexCount);
    for (size_t v = 0; v < vertexCount; ++v) {
        auto &l = link[v];
        if (l.empty()) {
            ++r.isolatedVertices;
            continue;
        }
        if (l.size() < 3)
            ++r.twoFaceVertices;
        std::sort(l.begin(), l.end());
        bool ok = true;
        for (size_t i = 1; i < l.size(); ++i)
            if (l[i].first == l[i - 1].first)
                ok = false;
        // An open fan (a boundary vertex) is a path: start where no link edge ends.
        size_t first = 0;
        int starts = 0;
        for (size_t i = 0; i < l.size() && ok; ++i) {
            const bool ends = std::any_of(
                l.begin(), l.end(), [&](const auto &e) { return e.second == l[i].first; });
            if (!ends) {
                first = i;
                ++starts;
            }
        }
        if (starts > 1)
            ok = false;
        if (ok && starts == 1) {
            int cur = l[first].first;
            size_t steps = 1;
            while (steps <= l.size()) {
                auto it = std::lower_bound(l.begin(), l.end(), std::make_pair(cur, -1));
                if (it == l.end() || it->first != cur)
                    break;
                cur = it->second;
                ++steps;
            }
            // A path of n edges visits n + 1 vertices; a mismatch means more than one fan.
            ok = steps == l.size() + 1;
        } else if (ok) {
            int cur = l[0].first;
            size_t steps = 0;
            do {
                auto it = std::lower_bound(l.begin(), l.end(), std::make_pair(cur, -1));
                if (it == l.end() || it->first != cur) {
                    ok = false;
                    break;
                }
                cur = it->second;
                ++steps;
            } while (cur != l[0].first && steps <= l.size());
            ok = ok && steps == l.size();
        }
        if (!ok)
            ++r.nonManifoldVertices;
        for (const auto &[x, y] : l)
            pieces.unite(int(v), x);
    }
    for (size_t v = 0; v < vertexCount; ++v)
        if (!link[v].empty() && pieces.find(int(v)) == int(v))
            ++r.components;
    return r;
}

double enclosedVolume(const std::vector<Eigen::Vector3d> &points,
                      const std::vector<SkinFace> &faces)
{
    if (faces.empty())
        return 0;
    // The tetrahedra start at the origin while the mesh lies within its own size of it (as good
    // a start as any there, and every volume, with the alpha searches resting on them, stays as
    // it was), else at a vertex: far away the origin's products grow as the coordinates squared
    // and cancel, and a skin 10^7 away lost every digit of its volume.
    Eigen::Vector3d lo = points[size_t(faces.front()[0])], hi = lo;
    for (const Eigen::Vector3d &p : points) {
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
    }
    const Eigen::Vector3d o = liesFarFromOrigin(lo, hi)
                                  ? Eigen::Vector3d(points[size_t(faces.front()[0])])
                                  : Eigen::Vector3d::Zero();
    double v = 0;
    for (const auto &f : faces)
        v += (points[size_t(f[0])] - o)
                 .dot((points[size_t(f[1])] - o).cross(points[size_t(f[2])] - o));
    return v / 6;
}

int countSelfIntersections(const std::vector<Eigen::Vector3d> &points,
                           const std::vector<SkinFace> &faces,
                           int maxCount,
                           std::vector<std::pair<int, int>> *pairs)
{
    if (faces.empty())
        return 0;
    std::vector<Vec> lo(faces.size()), hi(faces.size());
    std::vector<double> extents;
    extents.reserve(faces.size());
    for (size_t i = 0; i < faces.size(); ++i) {
        const auto &f = faces[i];
        lo[i] = points[size_t(f[0])].cwiseMin(points[size_t(f[1])]).cwiseMin(points[size_t(f[2])]);
        hi[i] = points[size_t(f[0])].cwiseMax(points[size_t(f[1])]).cwiseMax(points[size_t(f[2])]);
        extents.push_back((hi[i] - lo[i]).maxCoeff());
    }
    std::nth_element(extents.begin(), extents.begin() + long(extents.size() / 2), extents.end());
    const double cell = std::max(2 * extents[extents.size() / 2], 1e-12);
    const auto cellOf = [&](double x) { return std::int64_t(std::floor(x / cell)); };
    const auto pack = [](std::int64_t x, std::int64_t y, std::int64_t z) {
        constexpr std::int64_t mask = (std::int64_t(1) << 21) - 1;
        return ((x & mask) << 42) | ((y & mask) << 21) | (z & mask);
    };
    std::unordered_map<std::int64_t, std::vector<int>> grid;
    grid.reserve(faces.size() * 2);
    for (size_t i = 0; i < faces.size(); ++i)
        for (auto x = cellOf(lo[i].x()); x <= cellOf(hi[i].x()); ++x)
            for (auto y = cellOf(lo[i].y()); y <= cellOf(hi[i].y()); ++y)
                for (auto z = cellOf(lo[i].z()); z <= cellOf(hi[i].z()); ++z)
                    grid[pack(x, y, z)].push_back(int(i));
    int count = 0;
    for (const auto &[key, list] : grid) {
        for (size_t a = 0; a < list.size(); ++a)
            for (size_t b = a + 1; b < list.size(); ++b) {
                const size_t i = size_t(list[a]), j = size_t(list[b]);
                const Vec l = lo[i].cwiseMax(lo[j]);
                const Vec h = hi[i].cwiseMin(hi[j]);
                if ((l.array() > h.array()).any())
                    continue;
                // Test each pair once: in the cell holding the low corner of the overlap.
                if (pack(cellOf(l.x()), cellOf(l.y()), cellOf(l.z())) != key)
                    continue;
                if (!trianglesIntersect(points, faces[i], faces[j]))
                    continue;
                if (pairs)
                    pairs->emplace_back(int(i), int(j));
                if (++count >= maxCount)
                    return count;
            }
    }
    return count;
}

int AngleStats::below(double degrees, const std::vector<double> &angles) const
{
    return int(std::count_if(angles.begin(), angles.end(), [&](double a) { return a < degrees; }));
}

AngleStats angleStats(const std::vector<Eigen::Vector3d> &points,
                      const std::vector<SkinFace> &faces,
                      std::vector<double> *minAngles)
{
    AngleStats s;
    if (minAngles)
        minAngles->clear();
    double sum = 0;
    for (const auto &f : faces) {
        double m = 180;
        for (int i = 0; i < 3; ++i) {
            const Vec &p = points[size_t(f[size_t(i)])];
            const Vec e1 = points[size_t(f[size_t((i + 1) % 3)])] - p;
            const Vec e2 = points[size_t(f[size_t((i + 2) % 3)])] - p;
            const double a = std::atan2(e1.cross(e2).norm(), e1.dot(e2)) * 180 / std::numbers::pi;
            m = std::min(m, a);
        }
        s.minAngle = std::min(s.minAngle, m);
        sum += m;
        const int bin = m < 5    ? 0
                        : m < 10 ? 1
                        : m < 15 ? 2
                        : m < 20 ? 3
                        : m < 30 ? 4
                        : m < 45 ? 5
                                 : 6;
        ++s.histogram[size_t(bin)];
        if (minAngles)
            minAngles->push_back(m);
    }
    s.meanMinAngle = faces.empty() ? 0 : sum / double(faces.size());
    return s;
}

bool isWatertight(const std::vector<Eigen::Vector3d> &points,
                  const std::vector<SkinFace> &faces,
                  bool checkIntersections)
{
    if (faces.size() < 4)
        return false;
    if (!checkTopology(points.size(), faces).isClosedManifold())
        return false;
    if (enclosedVolume(points, faces) <= 0)
        return false;
    return !checkIntersections || countSelfIntersections(points, faces, 1) == 0;
}

void meshArrays(const SkinTriMesh &mesh,
                std::vector<Eigen::Vector3d> *points,
                std::vector<SkinFace> *faces)
{
    points->clear();
    faces->clear();
    points->reserve(mesh.n_vertices());
    for (auto v : mesh.vertices()) {
        const auto &p = mesh.point(v);
        points->emplace_back(p[0], p[1], p[2]);
    }
    faces->reserve(mesh.n_faces());
    for (auto f : mesh.faces()) {
        SkinFace face{};
        int i = 0;
        for (auto v : mesh.fv_range(f)) {
            if (i < 3)
                face[size_t(i)] = v.idx();
            ++i;
        }
        if (i == 3)
            faces->push_back(face);
    }
}

bool isWatertight(const SkinTriMesh &mesh, bool checkIntersections)
{
    std::vector<Eigen::Vector3d> points;
    std::vector<SkinFace> faces;
    meshArrays(mesh, &points, &faces);
    return faces.size() == mesh.n_faces() && isWatertight(points, faces, checkIntersections);
}

double enclosedVolume(const SkinTriMesh &mesh)
{
    std::vector<Eigen::Vector3d> points;
    std::vector<SkinFace> faces;
    meshArrays(mesh, &points, &faces);
    return enclosedVolume(points, faces);
}

} // namespace nereid
