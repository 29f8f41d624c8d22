#include "skin/ballpivoting.h"

#include "skin/edgetable.h"
#include "skin/parallel.h"
#include "skin/pointindex.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <numeric>

namespace nereid {

namespace {

using Vec = Eigen::Vector3d;

constexpr double kMaxRoll = 0.8 * std::numbers::pi;

// A measure of the rotation from v0 to v1 about the edge, given sin * |v0||v1| and
// cos * |v0||v1|: in [0, 4), increasing with the angle in [0, 2 pi) as atan2 does, without its
// cost (the pivot loop's hottest call). Rotations a hair below zero (rounding) count as zero.
double rollOf(double sine, double cosine)
{
    const double sum = std::abs(sine) + std::abs(cosine);
    if (sum <= 0)
        return 0;
    if (sine < 0 && cosine > 0 && -sine <= 1e-9 * cosine)
        return 0;
    const double r = cosine / sum; // in [-1, 1]
    return sine >= 0 ? 1 - r : 3 + r;
}
const double kMaxRollPseudo = rollOf(std::sin(kMaxRoll), std::cos(kMaxRoll));
// Ball radii of the successive passes, relative to the first: a smaller ball fits where two
// sheets of the surface come close or a crease is sharp.
constexpr double kPassFactors[] = {1.0, 0.7, 0.55, 0.45};
// Largest distance of a face centre from the solid, in local radii (the tests allow 0.05).
constexpr double kFaceTolerance = 0.025;

std::uint64_t edgeKey(int a, int b)
{
    return EdgeTable::key(a, b);
}

// Samples per thread when the neighbour lists are built in parallel.
constexpr std::size_t kNeighbourChunk = 4096;

// Centre of the ball of radius rho through p0, p1, p2 on the side of the triangle's normal
// (counter-clockwise order). False if the triangle is degenerate or too large for the ball.
bool ballCenter(const Vec &p0, const Vec &p1, const Vec &p2, double rho, Vec *center)
{
    const Vec a = p1 - p0;
    const Vec b = p2 - p0;
    const Vec n = a.cross(b);
    const double n2 = n.squaredNorm();
    if (n2 <= 1e-30 * a.squaredNorm() * b.squaredNorm())
        return false;
    const Vec cc = p0 + (a.squaredNorm() * b.cross(n) + b.squaredNorm() * n.cross(a)) / (2 * n2);
    const double h2 = rho * rho - (cc - p0).squaredNorm();
    if (h2 < 0)
        return false;
    *center = cc + std::sqrt(h2) * n / std::sqrt(n2);
    return true;
}

// A front edge a->b of face (a, b, opposite), with the centre of that face's ball.
struct FrontEdge
{
    int a, b, opposite;
    Vec center;
    bool boundary = false;
    bool alive = true; // still on the front (not glued or pivoted)
};

class Pivoter
{
public:
    Pivoter(const std::vector<SkinSample> &samples, const SkinSolid &solid, double factor)
        : m_s(samples)
        , m_solid(solid)
        , m_factor(factor)
        , m_baseFactor(factor)
        , m_used(samples.size(), 0)
        , m_frontCount(samples.size(), 0)
        , m_faceOfEdge(samples.size() * 7)
        , m_front(samples.size())
    {
        m_points.reserve(samples.size());
        for (const auto &s : samples)
            m_points.push_back(s.position);
        buildNeighbours();
        m_pool.reserve(samples.size() * 4);
        m_queue.reserve(samples.size() * 4);
    }

    std::vector<SkinFace> run(PivotStats *stats, const std::atomic<bool> *cancel)
    {
        std::vector<int> order(m_s.size());
        std::iota(order.begin(), order.end(), 0);
        std::sort(order.begin(), order.end(), [&](int i, int j) {
            return m_points[size_t(i)].z() > m_points[size_t(j)].z();
        });
        size_t next = 0;
        int counter = 0;
        for (size_t pass = 0; pass < std::size(kPassFactors); ++pass) {
            if (pass > 0) {
                // Bernardini's further passes: roll a ball of another size from every edge
                // where the last one stopped.
                m_factor = m_baseFactor * kPassFactors[pass];
                for (FrontEdge &fe : m_pool)
                    if (fe.alive && fe.boundary) {
                        fe.boundary = false;
                        m_queue.push_back(edgeKey(fe.a, fe.b));
                    }
                next = 0;
            }
            while (true) {
                while (m_head < m_queue.size()) {
                    if ((++counter & 1023) == 0 && cancel
                        && cancel->load(std::memory_order_relaxed))
                        return {};
                    const std::uint64_t key = m_queue[m_head++];
                    const int *index = m_front.find(key);
                    if (!index || m_pool[size_t(*index)].boundary)
                        continue;
                    ++m_stats.pivots;
                    pivot(size_t(*index));
                }
                // Next seed: the highest sample not yet reached.
                bool seeded = false;
                while (next < order.size() && !seeded) {
                    const int v = order[next++];
                    if (!m_used[size_t(v)])
                        seeded = trySeed(v);
                }
                if (!seeded)
                    break;
            }
        }
        m_stats.boundaryEdges = int(m_front.size());
        if (stats)
            *stats = m_stats;
        return std::move(m_faces);
    }

private:
    double rho(int a, int b) const
    {
        return m_factor * std::max(m_s[size_t(a)].spacing, m_s[size_t(b)].spacing);
    }

    // Each sample's neighbours within two first-pass ball radii, nearest first. The queries
    // are independent, so chunks of samples run on their own threads and are joined in order.
    void buildNeighbours()
    {
        const PointIndex index(m_points);
        const size_t n = m_s.size();
        std::vector<std::vector<int>> lists(static_cast<size_t>(skinThreads()));
        std::vector<size_t> counts(n, 0);
        std::vector<size_t> chunkBegin(lists.size() + 1, n);
        parallelChunks(n, kNeighbourChunk, [&](size_t begin, size_t end, int chunk) {
            std::vector<std::pair<std::uint32_t, double>> found;
            std::vector<int> &out = lists[size_t(chunk)];
            chunkBegin[size_t(chunk)] = begin;
            for (size_t i = begin; i < end; ++i) {
                index.radius(m_points[i], 2 * m_factor * m_s[i].spacing, found);
                std::sort(found.begin(), found.end(), [](const auto &x, const auto &y) {
                    return x.second < y.second;
                });
                const size_t before = out.size();
                for (const auto &[j, d2] : found)
                    if (j != i)
                        out.push_back(int(j));
                counts[i] = out.size() - before;
            }
        });
        m_nbrStart.assign(n + 1, 0);
        for (size_t i = 0; i < n; ++i)
            m_nbrStart[i + 1] = m_nbrStart[i] + counts[i];
        m_nbrs.clear();
        m_nbrs.reserve(m_nbrStart[n]);
        for (const auto &list : lists) // chunks cover [0, n) in order
            m_nbrs.insert(m_nbrs.end(), list.begin(), list.end());
    }

    bool normalsAgree(const Vec &n, int a, int b, int c) const
    {
        return n.dot(m_s[size_t(a)].normal) > 0 && n.dot(m_s[size_t(b)].normal) > 0
               && n.dot(m_s[size_t(c)].normal) > 0;
    }

    bool hasEdge(int a, int b) const { return m_faceOfEdge.contains(edgeKey(a, b)); }

    // Takes edge a->b off the front.
    void removeFrontEdge(std::uint64_t key)
    {
        int *index = m_front.find(key);
        if (!index)
            return;
        FrontEdge &fe = m_pool[size_t(*index)];
        fe.alive = false;
        --m_frontCount[size_t(fe.a)];
        --m_frontCount[size_t(fe.b)];
        m_front.erase(key);
    }

    void addFrontEdge(int a, int b, int opposite, const Vec &center)
    {
        if (m_front.contains(edgeKey(b, a))) { // glue: the two faces share this edge now
            removeFrontEdge(edgeKey(b, a));
            return;
        }
        m_front.insert(edgeKey(a, b), int(m_pool.size()));
        m_pool.push_back(FrontEdge{a, b, opposite, center, false, true});
        ++m_frontCount[size_t(a)];
        ++m_frontCount[size_t(b)];
        m_queue.push_back(edgeKey(a, b));
    }

    void addFace(int a, int b, int c)
    {
        const int f = int(m_faces.size());
        m_faces.push_back({a, b, c});
        m_faceOfEdge.insert(edgeKey(a, b), f);
        m_faceOfEdge.insert(edgeKey(b, c), f);
        m_faceOfEdge.insert(edgeKey(c, a), f);
        m_used[size_t(a)] = m_used[size_t(b)] = m_used[size_t(c)] = 1;
    }

    bool trySeed(int a)
    {
        const size_t begin = m_nbrStart[size_t(a)];
        const size_t end = std::min(m_nbrStart[size_t(a) + 1], begin + 12);
        const Vec &pa = m_points[size_t(a)];
        for (size_t i = begin; i < end; ++i) {
            const int b = m_nbrs[i];
            if (m_used[size_t(b)])
                continue;
            for (size_t j = i + 1; j < end; ++j) {
                int c = m_nbrs[j];
                if (m_used[size_t(c)])
                    continue;
                int bb = b;
                Vec n = (m_points[size_t(bb)] - pa).cross(m_points[size_t(c)] - pa);
                if (n.dot(m_s[size_t(a)].normal) < 0) {
                    std::swap(bb, c);
                    n = -n;
                }
                if (!normalsAgree(n, a, bb, c))
                    continue;
                const double r = std::max(rho(a, bb), rho(a, c));
                Vec center;
                if (!ballCenter(pa, m_points[size_t(bb)], m_points[size_t(c)], r, &center))
                    continue;
                // The seed ball must be empty and outside the solid, its face on the surface.
                if (m_solid.distance(center) <= 0
                    || !isOnSolid(pa, m_points[size_t(bb)], m_points[size_t(c)]))
                    continue;
                bool empty = true;
                for (size_t k = m_nbrStart[size_t(a)]; k < m_nbrStart[size_t(a) + 1] && empty;
                     ++k) {
                    const int q = m_nbrs[k];
                    if (q != bb && q != c
                        && (m_points[size_t(q)] - center).squaredNorm() < r * r * (1 - 1e-9))
                        empty = false;
                }
                if (!empty)
                    continue;
                ++m_stats.seeds;
                addFace(a, bb, c);
                addFrontEdge(a, bb, c, center);
                addFrontEdge(bb, c, a, center);
                addFrontEdge(c, a, bb, center);
                return true;
            }
        }
        return false;
    }

    void markBoundary(FrontEdge &e) { e.boundary = true; }

    // Does the face's centre lie within kFaceTolerance local radii of the solid's surface?
    // The same as |solid.distance(c)| <= tolerance * solid.localRadius(c), in one pass over the
    // primitives near c instead of two.
    bool isOnSolid(const Vec &p0, const Vec &p1, const Vec &p2) const
    {
        const Vec c = (p0 + p1 + p2) / 3;
        double distance = std::numeric_limits<double>::max();
        double nearest = std::numeric_limits<double>::max();
        double radius = 0;
        m_solid.forEachNear(c, [&](int prim) {
            const double d = m_solid.primitiveDistance(prim, c);
            distance = std::min(distance, d);
            if (std::abs(d) < nearest) {
                nearest = std::abs(d);
                radius = m_solid.primitiveRadius(prim);
            }
        });
        return std::abs(distance) <= kFaceTolerance * radius;
    }

    // Rolls the ball of face (a, b, opposite) over front edge a->b (m_pool[index]) to the
    // first sample it touches.
    void pivot(size_t index)
    {
        FrontEdge &e = m_pool[index];
        const int a = e.a;
        const int b = e.b;
        const Vec &pa = m_points[size_t(a)];
        const Vec &pb = m_points[size_t(b)];
        const Vec m = 0.5 * (pa + pb);
        const Vec axis = (pb - pa).normalized();
        const double r = rho(a, b);
        // The ball of face (a, b, opposite) for this edge's radius, where it fits.
        Vec start = e.center;
        ballCenter(pa, pb, m_points[size_t(e.opposite)], r, &start);
        Vec v0 = start - m;
        v0 -= v0.dot(axis) * axis;
        const int src = m_s[size_t(a)].spacing >= m_s[size_t(b)].spacing ? a : b;
        // The first sample the rolling ball meets (least rotation; the first found of a tie).
        int best = -1;
        double bestAngle = std::numeric_limits<double>::infinity();
        Vec bestCenter = Vec::Zero();
        for (size_t i = m_nbrStart[size_t(src)]; i < m_nbrStart[size_t(src) + 1]; ++i) {
            const int k = m_nbrs[i];
            if (k == a || k == b || k == e.opposite)
                continue;
            const Vec &pk = m_points[size_t(k)];
            if ((pk - m).squaredNorm() > 4 * r * r)
                continue;
            // The new face is (b, a, k).
            const Vec n = (pa - pb).cross(pk - pb);
            if (!normalsAgree(n, a, b, k))
                continue;
            Vec c;
            if (!ballCenter(pb, pa, pk, r, &c))
                continue;
            Vec v1 = c - m;
            v1 -= v1.dot(axis) * axis;
            const double angle = rollOf(axis.dot(v0.cross(v1)), v0.dot(v1));
            // A ball rolling this far round the edge has left the surface: such a face would
            // fold back over its neighbour.
            if (angle > kMaxRollPseudo || !(angle < bestAngle))
                continue;
            bestAngle = angle;
            best = k;
            bestCenter = c;
        }
        // Its face must lie on the solid: one that stands off it (a bridge over a narrow gap or
        // a sharp crease, where the ball is too big) is left to hole closing and refinement.
        if (best >= 0 && !isOnSolid(pa, pb, m_points[size_t(best)]))
            best = -1;
        if (best < 0) {
            markBoundary(e);
            return;
        }
        const int k = best;
        if (m_used[size_t(k)] && m_frontCount[size_t(k)] == 0) { // k is inside the mesh
            markBoundary(e);
            return;
        }
        if (hasEdge(a, k) || hasEdge(k, b) || hasEdge(b, a)) {
            markBoundary(e);
            return;
        }
        removeFrontEdge(edgeKey(a, b)); // e is not used below: the pool may grow
        addFace(b, a, k);
        addFrontEdge(a, k, b, bestCenter);
        addFrontEdge(k, b, a, bestCenter);
    }

    const std::vector<SkinSample> &m_s;
    const SkinSolid &m_solid;
    double m_factor;
    double m_baseFactor;
    std::vector<Vec> m_points;
    std::vector<size_t> m_nbrStart;
    std::vector<int> m_nbrs;
    std::vector<char> m_used;
    std::vector<int> m_frontCount;
    std::vector<SkinFace> m_faces;
    EdgeTable m_faceOfEdge;             // directed edge -> face
    EdgeTable m_front;                  // directed front edge -> its index in m_pool
    std::vector<FrontEdge> m_pool;      // every front edge ever made, in order of creation
    std::vector<std::uint64_t> m_queue; // front edges to pivot, first in first out
    size_t m_head = 0;                  // next entry of m_queue
    PivotStats m_stats;
};

} // namespace

std::vector<SkinFace> pivotBall(const std::vector<SkinSample> &samples,
                                const SkinSolid &solid,
                                double radiusFactor,
                                PivotStats *stats,
                                const std::atomic<bool> *cancel)
{
    if (samples.size() < 3)
        return {};
    Pivoter pivoter(samples, solid, radiusFactor);
    return pivoter.run(stats, cancel);
}

} // namespace nereid
