#include "skin/holeclosing.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <unordered_map>
#include <unordered_set>

namespace nereid {

namespace {

using Vec = Eigen::Vector3d;

std::uint64_t edgeKey(int a, int b)
{
    return (std::uint64_t(std::uint32_t(a)) << 32) | std::uint32_t(b);
}

// Drops connected pieces (through shared vertices) with fewer than minFaces faces.
int removeTinyPieces(std::vector<SkinFace> &faces, size_t vertexCount, int minFaces)
{
    std::vector<int> parent(vertexCount);
    std::iota(parent.begin(), parent.end(), 0);
    const auto find = [&](int x) {
        while (parent[size_t(x)] != x) {
            parent[size_t(x)] = parent[size_t(parent[size_t(x)])];
            x = parent[size_t(x)];
        }
        return x;
    };
    for (const auto &f : faces) {
        const int r0 = find(f[0]);
        parent[size_t(find(f[1]))] = r0;
        parent[size_t(find(f[2]))] = r0;
    }
    std::unordered_map<int, int> size;
    for (const auto &f : faces)
        ++size[find(f[0])];
    int removedPieces = 0;
    for (const auto &[root, n] : size)
        if (n < minFaces)
            ++removedPieces;
    if (removedPieces == 0)
        return 0;
    std::erase_if(faces, [&](const SkinFace &f) { return size[find(f[0])] < minFaces; });
    return removedPieces;
}

// Simple closed loops of missing directed edges (each hole edge v->u where u->v is a face edge
// without a twin), split at repeated vertices.
std::vector<std::vector<int>> holeLoops(const std::vector<SkinFace> &faces,
                                        const std::unordered_set<std::uint64_t> &edges)
{
    std::unordered_multimap<int, int> out; // hole edges by start vertex
    for (const auto &f : faces)
        for (int i = 0; i < 3; ++i) {
            const int u = f[size_t(i)];
            const int v = f[size_t((i + 1) % 3)];
            if (!edges.count(edgeKey(v, u)))
                out.emplace(v, u);
        }
    std::vector<std::vector<int>> loops;
    while (!out.empty()) {
        auto it = out.begin();
        const int start = it->first;
        std::vector<int> walk{start};
        int cur = it->second;
        out.erase(it);
        bool closed = true;
        while (cur != start) {
            walk.push_back(cur);
            auto nx = out.find(cur);
            if (nx == out.end()) {
                closed = false;
                break;
            }
            cur = nx->second;
            out.erase(nx);
        }
        if (!closed)
            continue;
        // Split the closed walk at repeated vertices into simple loops.
        std::vector<int> stack;
        std::unordered_map<int, size_t> pos;
        for (int v : walk) {
            auto p = pos.find(v);
            if (p != pos.end()) {
                std::vector<int> sub(stack.begin() + long(p->second), stack.end());
                for (size_t k = p->second + 1; k < stack.size(); ++k)
                    pos.erase(stack[k]);
                stack.resize(p->second + 1);
                if (sub.size() >= 3)
                    loops.push_back(std::move(sub));
            } else {
                pos.emplace(v, stack.size());
                stack.push_back(v);
            }
        }
        if (stack.size() >= 3)
            loops.push_back(std::move(stack));
    }
    return loops;
}

// Fills one simple loop by ear clipping; false if it got stuck.
bool fillLoop(const std::vector<Vec> &p, std::vector<int> loop, std::vector<SkinFace> &faces,
              std::unordered_set<std::uint64_t> &edges, int *added)
{
    // Newell normal of the loop: the side the filling faces must face.
    Vec normal = Vec::Zero();
    for (size_t i = 0; i < loop.size(); ++i)
        normal += p[size_t(loop[i])].cross(p[size_t(loop[(i + 1) % loop.size()])]);
    while (loop.size() > 3) {
        const size_t n = loop.size();
        double bestScore = 1e300;
        size_t best = n;
        for (size_t i = 0; i < n; ++i) {
            const int a = loop[i];
            const int b = loop[(i + 1) % n];
            const int c = loop[(i + 2) % n];
            if (edges.count(edgeKey(c, a)) || edges.count(edgeKey(a, c)))
                continue;
            const Vec &pa = p[size_t(a)];
            const Vec &pb = p[size_t(b)];
            const Vec &pc = p[size_t(c)];
            const Vec tn = (pb - pa).cross(pc - pa);
            const Vec e1 = pa - pb;
            const Vec e2 = pc - pb;
            const double angle = std::atan2(e1.cross(e2).norm(), e1.dot(e2));
            // Prefer ears facing the loop's side and with a small opening angle.
            const double facing = tn.dot(normal) > 0 ? 0 : 10;
            const double score = facing + angle;
            if (score < bestScore) {
                bestScore = score;
                best = i;
            }
        }
        if (best == n)
            return false;
        const int a = loop[best];
        const int b = loop[(best + 1) % n];
        const int c = loop[(best + 2) % n];
        faces.push_back({a, b, c});
        edges.insert(edgeKey(a, b));
        edges.insert(edgeKey(b, c));
        edges.insert(edgeKey(c, a));
        ++*added;
        loop.erase(loop.begin() + long((best + 1) % n));
    }
    const int a = loop[0], b = loop[1], c = loop[2];
    if (edges.count(edgeKey(a, b)) || edges.count(edgeKey(b, c)) || edges.count(edgeKey(c, a)))
        return false;
    faces.push_back({a, b, c});
    edges.insert(edgeKey(a, b));
    edges.insert(edgeKey(b, c));
    edges.insert(edgeKey(c, a));
    ++*added;
    return true;
}

} // namespace

HoleStats closeHoles(const std::vector<Eigen::Vector3d> &points, std::vector<SkinFace> &faces,
                     int minPieceFaces)
{
    HoleStats stats;
    stats.removedPieces = removeTinyPieces(faces, points.size(), minPieceFaces);
    std::unordered_set<std::uint64_t> edges;
    edges.reserve(faces.size() * 3);
    for (const auto &f : faces)
        for (int i = 0; i < 3; ++i)
            edges.insert(edgeKey(f[size_t(i)], f[size_t((i + 1) % 3)]));
    for (int round = 0; round < 3; ++round) {
        const auto loops = holeLoops(faces, edges);
        if (loops.empty())
            break;
        stats.unclosed = 0;
        for (const auto &loop : loops) {
            ++stats.loops;
            if (!fillLoop(points, loop, faces, edges, &stats.facesAdded))
                ++stats.unclosed;
        }
    }
    return stats;
}

} // namespace nereid
