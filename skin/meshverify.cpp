#include "skin/meshverify.h"

#include "skin/densegrid.h"
#include "skin/faceplane.h"
#include "skin/meshchecks.h"
#include "skin/parallel.h"
#include "skin/vertexfaces.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <bit>
#include <cmath>
#include <cstdint>

namespace nereid {

namespace {

using Vec = Eigen::Vector3d;

// Vertices handed to a worker at a time by the manifold check.
constexpr std::size_t kVerticesPerBlock = 4096;
// A fan of more faces than this is not looked at as a whole (fanIsEmbedded())...
constexpr std::size_t kMostFan = 24;
// ...nor one with a face turned further than about 84 degrees from the fan's summed normal.
constexpr double kFanCosine = 0.1;
// Cells handed to a worker at a time by the pair search.
constexpr std::size_t kCellsPerTask = 512;
// Most cells the dense grid may have, per face, beyond which its cells are made larger...
constexpr double kCellsPerFace = 8;
// ...this many times at a time.
constexpr double kCellGrowth = 1.5;
// A face's box, its cell range in the pair search's grid, and its x range as order keys.
struct Box
{
    double lo[3], hi[3];
    std::int32_t cellLo[3], cellHi[3];
    std::uint32_t keyLo, keyHi;
};

// An unsigned key that never orders x above y where x <= y (x's nearest float's bits, flipped
// so that they sort as numbers do): where keyLo of one box is above keyHi of another, the first
// lies wholly above it along x.
std::uint32_t orderKey(double x)
{
    const float rounded = float(x) + 0.0f; // -0 becomes +0
    const auto bits = std::bit_cast<std::uint32_t>(rounded);
    return (bits & 0x80000000u) ? ~bits : (bits | 0x80000000u);
}

// The boxes' indices in order of keyLo, ties by index: a radix sort (three passes of 11 bits).
std::vector<std::uint32_t> orderOfKeys(const std::vector<Box> &box)
{
    std::vector<std::uint32_t> order(box.size()), other(box.size());
    for (std::size_t i = 0; i < box.size(); ++i)
        order[i] = std::uint32_t(i);
    for (int shift = 0; shift < 32; shift += 11) {
        std::array<std::uint32_t, 2049> start{};
        for (const std::uint32_t i : order)
            ++start[((box[i].keyLo >> shift) & 2047u) + 1];
        for (std::size_t d = 0; d < 2048; ++d)
            start[d + 1] += start[d];
        for (const std::uint32_t i : order)
            other[start[(box[i].keyLo >> shift) & 2047u]++] = i;
        order.swap(other);
    }
    return order;
}

// Is the fan of faces around v embedded: do no two of its faces meet anywhere but at v and along
// the edge they share? True where the faces form one closed cycle round v, each turned well
// towards their summed normal d (kFanCosine), and their corners at v, seen along d, go round v
// once: then the fan, seen along d, is a star of triangles that do not overlap, and two faces of
// it that met elsewhere would overlap there. Nor can two faces across an edge lie folded flat
// onto each other (trianglesIntersect()'s test), both being turned towards d. False where it
// cannot tell, or there are more than kMostFan faces.
bool fanIsEmbedded(const std::vector<Vec> &p,
                   const std::vector<SkinFace> &faces,
                   const std::vector<FacePlane> &plane,
                   int v,
                   const std::uint32_t *fan,
                   std::size_t count)
{
    if (count < 3 || count > kMostFan)
        return false;
    std::array<int, kMostFan> after, before; // the corners after and before v in each face
    Vec d = Vec::Zero();
    for (std::size_t k = 0; k < count; ++k) {
        const SkinFace &t = faces[fan[k]];
        const int at = t[0] == v ? 0 : t[1] == v ? 1 : 2;
        after[k] = t[size_t((at + 1) % 3)];
        before[k] = t[size_t((at + 2) % 3)];
        if (after[k] == v || before[k] == v || after[k] == before[k])
            return false;
        d += plane[fan[k]].normal;
    }
    // One cycle: each face's corner before v is the next face's corner after it (the first
    // face found: a walk that comes back to the first face after all of them and not before
    // has met each face once, which it could not do if two faces had the same corner after v).
    // The corners after v, in that order, go round v.
    std::array<int, kMostFan> ring;
    std::size_t k = 0;
    for (std::size_t step = 1; step <= count; ++step) {
        ring[step - 1] = after[k];
        std::size_t next = 0;
        while (next < count && after[next] != before[k])
            ++next;
        if (next == count || (next == 0) != (step == count))
            return false;
        k = next;
    }
    const double d2 = d.squaredNorm();
    if (!(d2 > 0))
        return false;
    for (std::size_t j = 0; j < count; ++j) {
        const Vec &normal = plane[fan[j]].normal;
        const double along = normal.dot(d);
        if (!(along > 0 && along * along >= kFanCosine * kFanCosine * normal.squaredNorm() * d2))
            return false;
    }
    const double dNorm = std::sqrt(d2);
    // Seen along d, each corner turns anticlockwise by less than a half turn; the corners that
    // cross the first axis count the turns.
    const Vec e1 = d.unitOrthogonal();
    const Vec e2 = (d / dNorm).cross(e1);
    const Vec &centre = p[size_t(v)];
    std::array<double, kMostFan> x, y;
    for (std::size_t j = 0; j < count; ++j) {
        const Vec a = p[size_t(ring[j])] - centre;
        x[j] = a.dot(e1);
        y[j] = a.dot(e2);
    }
    int turns = 0;
    for (std::size_t j = 0; j < count; ++j) {
        const std::size_t i = j + 1 < count ? j + 1 : 0;
        if (!(x[j] * y[i] - y[j] * x[i] > 0))
            return false;
        if (y[j] <= 0 && y[i] > 0)
            ++turns;
    }
    return turns == 1;
}

// fanIsEmbedded() for every vertex (on all cores); none if a face has a corner out of range.
std::vector<char> embeddedFans(const std::vector<Vec> &p,
                               const std::vector<SkinFace> &faces,
                               const std::vector<FacePlane> &plane)
{
    const std::size_t vertexCount = p.size();
    std::vector<char> embedded(vertexCount, 0);
    const VertexFaces fans = vertexFaces(vertexCount, faces);
    parallelBlocks(
        vertexCount, kVerticesPerBlock, [&](std::size_t begin, std::size_t end, std::size_t) {
            for (std::size_t v = begin; v < end; ++v)
                embedded[v] = fanIsEmbedded(p,
                                            faces,
                                            plane,
                                            int(v),
                                            fans.faces.data() + fans.start[v],
                                            fans.start[v + 1] - fans.start[v]);
        });
    return embedded;
}

} // namespace

std::vector<std::pair<int, int>> findSelfIntersections(const std::vector<Vec> &points,
                                                       const std::vector<SkinFace> &faces,
                                                       std::size_t maxPairs)
{
    const std::size_t n = faces.size();
    if (n < 2 || maxPairs == 0)
        return {};
    // Per face: its box, its cell range in the grid below and its plane.
    std::vector<Box> box(n);
    std::vector<FacePlane> plane;
    plane.reserve(n);
    std::vector<double> extents(n);
    Vec boxLo = Vec::Constant(1e300), boxHi = Vec::Constant(-1e300);
    for (std::size_t i = 0; i < n; ++i) {
        const Vec &a = points[size_t(faces[i][0])];
        const Vec &b = points[size_t(faces[i][1])];
        const Vec &c = points[size_t(faces[i][2])];
        const Vec lo = a.cwiseMin(b).cwiseMin(c);
        const Vec hi = a.cwiseMax(b).cwiseMax(c);
        for (int k = 0; k < 3; ++k) {
            box[i].lo[k] = lo[k];
            box[i].hi[k] = hi[k];
        }
        box[i].keyLo = orderKey(lo[0]);
        box[i].keyHi = orderKey(hi[0]);
        plane.emplace_back(points, faces[i]);
        extents[i] = (hi - lo).maxCoeff();
        boxLo = boxLo.cwiseMin(lo);
        boxHi = boxHi.cwiseMax(hi);
    }
    if (!boxLo.allFinite() || !boxHi.allFinite())
        return {};
    std::nth_element(extents.begin(), extents.begin() + long(n / 2), extents.end());
    // Any cell size finds every pair of overlapping boxes; about two face sizes keeps the lists
    // short. The grid is dense, so it is coarsened until it has a few cells per face.
    const DenseGrid grid = DenseGrid::over(boxLo,
                                           boxHi,
                                           std::max(2 * extents[n / 2], 1e-12),
                                           kCellsPerFace * double(n) + 64,
                                           kCellGrowth);
    const std::int64_t *dim = grid.dim;
    const auto coord = [&](double x, int k) { return std::int32_t(grid.coordinate(x, k)); };
    const std::size_t cellCount = grid.cellCount();
    std::vector<std::uint32_t> start(cellCount + 1, 0);
    for (Box &b : box) {
        for (int k = 0; k < 3; ++k) {
            b.cellLo[k] = coord(b.lo[k], k);
            b.cellHi[k] = coord(b.hi[k], k);
        }
        for (auto z = b.cellLo[2]; z <= b.cellHi[2]; ++z)
            for (auto y = b.cellLo[1]; y <= b.cellHi[1]; ++y)
                for (auto x = b.cellLo[0]; x <= b.cellHi[0]; ++x)
                    ++start[grid.index(x, y, z) + 1];
    }
    for (std::size_t c = 0; c < cellCount; ++c)
        start[c + 1] += start[c];
    // Each cell's list in order of the boxes' low x, so it can be swept along x: the faces go
    // into the cells in that order, sorted once by a radix sort of the keys (sorting each
    // cell's short list on its own took a fifth of the search).
    const std::vector<std::uint32_t> byLowX = orderOfKeys(box);
    std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
    std::vector<std::uint32_t> members(start.back());
    for (const std::uint32_t i : byLowX) {
        const Box &b = box[i];
        for (auto z = b.cellLo[2]; z <= b.cellHi[2]; ++z)
            for (auto y = b.cellLo[1]; y <= b.cellHi[1]; ++y)
                for (auto x = b.cellLo[0]; x <= b.cellHi[0]; ++x)
                    members[fill[grid.index(x, y, z)]++] = i;
    }
    // Faces that share a vertex whose fan is embedded do not cross (most pairs of faces whose
    // boxes overlap share one: 232 000 of 233 000 on the octopus).
    const std::vector<char> embedded = embeddedFans(points, faces, plane);
    std::atomic<std::size_t> found{0};
    std::vector<std::vector<std::pair<int, int>>> perWorker(
        static_cast<std::size_t>(skinThreads()));
    const std::size_t tasks = (cellCount + kCellsPerTask - 1) / kCellsPerTask;
    parallelTasks(tasks, [&](std::size_t task, int worker) {
        auto &out = perWorker[std::size_t(worker)];
        const std::size_t end = std::min(cellCount, (task + 1) * kCellsPerTask);
        if (found.load(std::memory_order_relaxed) >= maxPairs)
            return;
        for (std::size_t c = task * kCellsPerTask; c < end; ++c) {
            if (start[c + 1] - start[c] < 2)
                continue; // most cells of the box are empty
            const std::int32_t cx = std::int32_t(c % std::size_t(dim[0]));
            const std::int32_t cy = std::int32_t(c / std::size_t(dim[0]) % std::size_t(dim[1]));
            const std::int32_t cz = std::int32_t(c / std::size_t(dim[0] * dim[1]));
            for (std::uint32_t a = start[c]; a < start[c + 1]; ++a) {
                const std::uint32_t i = members[a];
                const Box &bi = box[i];
                for (std::uint32_t b = a + 1; b < start[c + 1]; ++b) {
                    const std::uint32_t j = members[b];
                    const Box &bj = box[j];
                    if (bj.keyLo > bi.keyHi)
                        break; // and so do all later ones
                    if (bi.lo[0] > bj.hi[0] || bi.lo[1] > bj.hi[1] || bj.lo[1] > bi.hi[1]
                        || bi.lo[2] > bj.hi[2] || bj.lo[2] > bi.hi[2])
                        continue;
                    // Each pair once: in the cell of its boxes' overlap's low corner.
                    if (std::max(bi.cellLo[0], bj.cellLo[0]) != cx
                        || std::max(bi.cellLo[1], bj.cellLo[1]) != cy
                        || std::max(bi.cellLo[2], bj.cellLo[2]) != cz)
                        continue;
                    const SkinFace &f = faces[i];
                    const SkinFace &g = faces[j];
                    int common = -1;
                    const int shared = sharedVertices(f, g, &common);
                    if ((shared > 0 && embedded[size_t(common)])
                        || apartByPlanes(points, f, plane[i], g, plane[j], shared))
                        continue;
                    if (!trianglesIntersect(points, f, g))
                        continue;
                    if (found.fetch_add(1, std::memory_order_relaxed) >= maxPairs)
                        return;
                    out.emplace_back(int(std::min(i, j)), int(std::max(i, j)));
                }
            }
        }
    });
    std::vector<std::pair<int, int>> pairs;
    for (auto &w : perWorker)
        pairs.insert(pairs.end(), w.begin(), w.end());
    return pairs;
}

bool isClosedManifold(std::size_t vertexCount, const std::vector<SkinFace> &faces)
{
    // Corners by vertex: for face (v, x, y), v's corner holds x (edge v->x) and y.
    std::vector<std::uint32_t> start(vertexCount + 1, 0);
    for (const auto &f : faces) {
        if (f[0] == f[1] || f[1] == f[2] || f[2] == f[0])
            return false;
        for (int v : f) {
            if (v < 0 || std::size_t(v) >= vertexCount)
                return false;
            ++start[size_t(v) + 1];
        }
    }
    for (std::size_t v = 0; v < vertexCount; ++v)
        start[v + 1] += start[v];
    std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
    std::vector<int> next(start.back()), prev(start.back());
    for (const auto &f : faces)
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t slot = fill[size_t(f[size_t(k)])]++;
            next[slot] = f[size_t((k + 1) % 3)];
            prev[slot] = f[size_t((k + 2) % 3)];
        }
    const auto findNext = [&](std::size_t v, int target) -> std::int64_t {
        for (std::uint32_t s = start[v]; s < start[v + 1]; ++s)
            if (next[s] == target)
                return s;
        return -1;
    };
    // Each vertex's corners on their own: on all cores.
    const auto soundVertex = [&](std::size_t v) {
        const std::uint32_t b = start[v], e = start[v + 1];
        if (b == e)
            return true;
        if (e - b < 3)
            return false; // two faces on the same three vertices: a doubled, flat piece
        for (std::uint32_t s = b; s < e; ++s) {
            // Each directed edge v->x once, and its twin x->v present.
            for (std::uint32_t t = s + 1; t < e; ++t)
                if (next[t] == next[s])
                    return false;
            if (findNext(size_t(next[s]), int(v)) < 0)
                return false;
        }
        // The link (x -> y for each corner) must be one cycle through all corners.
        std::uint32_t steps = 1;
        int cur = prev[b];
        while (cur != next[b]) {
            const std::int64_t s = findNext(v, cur);
            if (s < 0 || ++steps > e - b)
                return false;
            cur = prev[size_t(s)];
        }
        return steps == e - b;
    };
    std::atomic<bool> sound{true};
    parallelBlocks(
        vertexCount, kVerticesPerBlock, [&](std::size_t begin, std::size_t end, std::size_t) {
            for (std::size_t v = begin; v < end && sound.load(std::memory_order_relaxed); ++v)
                if (!soundVertex(v))
                    sound.store(false, std::memory_order_relaxed);
        });
    return sound.load();
}

bool verifyWatertight(const std::vector<Vec> &points,
                      const std::vector<SkinFace> &faces,
                      bool checkIntersections)
{
    if (faces.size() < 4 || !isClosedManifold(points.size(), faces))
        return false;
    if (enclosedVolume(points, faces) <= 0)
        return false;
    return !checkIntersections || findSelfIntersections(points, faces, 1).empty();
}

} // namespace nereid
