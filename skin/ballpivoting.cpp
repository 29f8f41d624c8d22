#include "skin/ballpivoting.h"

#include "skin/parallel.h"
#include "skin/vertexedgemap.h"

#include <QtGlobal>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <numeric>
#include <optional>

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

// Nearest neighbours of a seed's first corner among which its other two are looked for.
constexpr std::size_t kSeedNeighbours = 12;

// Samples per region, at least, for the first pivoting pass to run on regions side by side
// (below it the joining costs more than it saves); NEREID_SKIN_PIVOT_REGION overrides it, so
// the tests can split small surfaces too.
std::size_t pivotRegionSamples()
{
    const int env = qEnvironmentVariableIntValue("NEREID_SKIN_PIVOT_REGION");
    return env > 0 ? std::size_t(env) : 6000;
}
// How many slabs n samples are cut into: a power of two up to kMaxSlabs, by the number of
// samples alone, so the mesh is the same whatever the number of threads.
constexpr int kMaxSlabs = 8;
int slabCount(std::size_t n)
{
    const std::size_t most = std::min<std::size_t>(kMaxSlabs, n / pivotRegionSamples());
    int slabs = 1;
    while (std::size_t(2 * slabs) <= most)
        slabs *= 2;
    return slabs;
}

// Centre of the ball of radius rho through p0, p0 + a, p0 + b on the side of n = a x b, the
// triangle's normal (counter-clockwise order). False if the triangle is degenerate or too large
// for the ball.
bool ballCenter(const Vec &p0, const Vec &a, const Vec &b, const Vec &n, double rho, Vec *center)
{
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
// The same through p0, p1, p2.
bool ballCenter(const Vec &p0, const Vec &p1, const Vec &p2, double rho, Vec *center)
{
    const Vec a = p1 - p0;
    const Vec b = p2 - p0;
    return ballCenter(p0, a, b, a.cross(b), rho, center);
}

// A front edge a->b of face (a, b, opposite), with the centre of that face's ball.
struct FrontEdge
{
    int a, b, opposite;
    Vec center;
    bool boundary = false;
    bool alive = true; // still on the front (not glued or pivoted)
};

// Cuts the samples into `count` slabs of about equal size across the longest side of their
// bounding box: the region of each sample.
std::vector<int> slabRegions(const std::vector<Vec> &points, int count)
{
    Vec lo = Vec::Constant(std::numeric_limits<double>::max());
    Vec hi = -lo;
    for (const Vec &p : points) {
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
    }
    int axis = 0;
    (hi - lo).maxCoeff(&axis);
    std::vector<int> order(points.size());
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](int i, int j) {
        return points[size_t(i)][axis] < points[size_t(j)][axis];
    });
    std::vector<int> region(points.size());
    for (size_t rank = 0; rank < order.size(); ++rank)
        region[size_t(order[rank])] = int(rank * size_t(count) / order.size());
    return region;
}

class Pivoter
{
public:
    // With `region` set, the pivoter builds only the faces of samples of region `mine`: its
    // front stops where the ball would next touch a sample of another region (absorb() and a
    // further run() join the regions' pieces there).
    Pivoter(const std::vector<SkinSample> &samples,
            const std::vector<Vec> &points,
            const NeighbourLists &neighbours,
            const SkinSolid &solid,
            double factor,
            const std::vector<int> *region = nullptr,
            int mine = 0,
            size_t expectedSamples = 0)
        : m_s(samples)
        , m_solid(solid)
        , m_factor(factor)
        , m_baseFactor(factor)
        , m_points(points)
        , m_nbrStart(neighbours.start)
        , m_nbrs(neighbours.list)
        , m_region(region)
        , m_mine(mine)
        , m_used(samples.size(), 0)
        , m_frontCount(samples.size(), 0)
        , m_meshEdges(samples.size())
        , m_front(samples.size())
    {
        const size_t expected = expectedSamples ? expectedSamples : samples.size();
        m_pool.reserve(expected * 4);
        m_queue.reserve(expected * 4);
    }

    // Pivots the region's first pass only (the largest ball), for a later absorb().
    void runRegion(const std::atomic<bool> *cancel) { runPasses(1, cancel); }

    // Takes over another region's faces and front; the front's edges are pivoted again (this
    // time across the regions' border) by the next run(), as are this pivoter's own.
    void absorb(Pivoter &other)
    {
        for (const SkinFace &f : other.m_faces)
            addFace(f[0], f[1], f[2]);
        for (const FrontEdge &fe : other.m_pool)
            if (fe.alive)
                addFrontEdge(fe.a, fe.b, fe.opposite, fe.center);
        m_stats.seeds += other.m_stats.seeds;
        m_stats.pivots += other.m_stats.pivots;
    }

    // Takes over the faces of an open mesh over the samples: their edges without a twin become
    // the front, to be pivoted on by the next run() (into the holes, over the unused samples).
    void takeOver(const std::vector<SkinFace> &faces)
    {
        for (const SkinFace &f : faces)
            addFace(f[0], f[1], f[2]);
        for (const SkinFace &f : faces)
            for (int i = 0; i < 3; ++i) {
                const int a = f[size_t(i)], b = f[size_t((i + 1) % 3)], c = f[size_t((i + 2) % 3)];
                if (m_meshEdges.contains(b, a))
                    continue;
                const Vec &pa = m_points[size_t(a)];
                const Vec &pb = m_points[size_t(b)];
                const Vec &pc = m_points[size_t(c)];
                // Where no ball of the edge's radius holds the face, one above its centre.
                const Vec n = (pb - pa).cross(pc - pa);
                Vec center = (pa + pb + pc) / 3 + 0.5 * rho(a, b) * n.normalized();
                ballCenter(pa, pb, pc, rho(a, b), &center);
                addFrontEdge(a, b, c, center);
            }
        m_takenOver = m_faces.size();
    }

    // The faces made since takeOver().
    std::vector<SkinFace> madeFaces(PivotStats *stats, const std::atomic<bool> *cancel)
    {
        std::vector<SkinFace> all = run(stats, cancel);
        if (all.size() < m_takenOver)
            return {};
        all.erase(all.begin(), all.begin() + long(m_takenOver));
        return all;
    }

    // Drops the region restriction and queues every edge of the front again.
    void reopen()
    {
        m_region = nullptr;
        for (const FrontEdge &fe : m_pool)
            if (fe.alive)
                m_queue.emplace_back(fe.a, fe.b);
        for (FrontEdge &fe : m_pool)
            fe.boundary = false;
    }

    std::vector<SkinFace> run(PivotStats *stats, const std::atomic<bool> *cancel)
    {
        if (!runPasses(std::size(kPassFactors), cancel))
            return {};
        m_stats.boundaryEdges = int(m_front.size());
        if (stats)
            *stats = m_stats;
        return std::move(m_faces);
    }

private:
    bool inRegion(int v) const { return !m_region || (*m_region)[size_t(v)] == m_mine; }

    // The first `passes` passes; false if cancelled.
    bool runPasses(size_t passes, const std::atomic<bool> *cancel)
    {
        std::vector<int> order;
        order.reserve(m_s.size());
        for (int v = 0; v < int(m_s.size()); ++v)
            if (inRegion(v))
                order.push_back(v);
        std::sort(order.begin(), order.end(), [&](int i, int j) {
            return m_points[size_t(i)].z() > m_points[size_t(j)].z();
        });
        size_t next = 0;
        int counter = 0;
        for (size_t pass = 0; pass < passes; ++pass) {
            if (pass > 0) {
                // Bernardini's further passes: roll a ball of another size from every edge
                // where the last one stopped.
                m_factor = m_baseFactor * kPassFactors[pass];
                for (FrontEdge &fe : m_pool)
                    if (fe.alive && fe.boundary) {
                        fe.boundary = false;
                        m_queue.emplace_back(fe.a, fe.b);
                    }
                next = 0;
            }
            while (true) {
                while (m_head < m_queue.size()) {
                    if ((++counter & 1023) == 0 && cancel
                        && cancel->load(std::memory_order_relaxed))
                        return false;
                    const auto [a, b] = m_queue[m_head++];
                    const int *index = m_front.find(a, b);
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
        return true;
    }

    double rho(int a, int b) const
    {
        return m_factor * std::max(m_s[size_t(a)].spacing, m_s[size_t(b)].spacing);
    }

    bool normalsAgree(const Vec &n, int a, int b, int c) const
    {
        return n.dot(m_s[size_t(a)].normal) > 0 && n.dot(m_s[size_t(b)].normal) > 0
               && n.dot(m_s[size_t(c)].normal) > 0;
    }

    bool hasEdge(int a, int b) const { return m_meshEdges.contains(a, b); }

    // Takes edge a->b off the front.
    void removeFrontEdge(int a, int b)
    {
        const int *index = m_front.find(a, b);
        if (!index)
            return;
        FrontEdge &fe = m_pool[size_t(*index)];
        fe.alive = false;
        --m_frontCount[size_t(fe.a)];
        --m_frontCount[size_t(fe.b)];
        m_front.erase(a, b);
    }

    void addFrontEdge(int a, int b, int opposite, const Vec &center)
    {
        if (m_front.contains(b, a)) { // glue: the two faces share this edge now
            removeFrontEdge(b, a);
            return;
        }
        m_front.insert(a, b, int(m_pool.size()));
        m_pool.push_back(FrontEdge{a, b, opposite, center, false, true});
        ++m_frontCount[size_t(a)];
        ++m_frontCount[size_t(b)];
        m_queue.emplace_back(a, b);
    }

    void addFace(int a, int b, int c)
    {
        m_faces.push_back({a, b, c});
        m_meshEdges.insert(a, b);
        m_meshEdges.insert(b, c);
        m_meshEdges.insert(c, a);
        m_used[size_t(a)] = m_used[size_t(b)] = m_used[size_t(c)] = 1;
    }

    bool trySeed(int a)
    {
        // The seed's other corners among a's nearest neighbours.
        const Vec &pa = m_points[size_t(a)];
        std::vector<int> &nearest = m_seedNeighbours;
        nearest.assign(m_nbrs.begin() + long(m_nbrStart[size_t(a)]),
                       m_nbrs.begin() + long(m_nbrStart[size_t(a) + 1]));
        const size_t end = std::min<size_t>(nearest.size(), kSeedNeighbours);
        std::partial_sort(
            nearest.begin(), nearest.begin() + long(end), nearest.end(), [&](int x, int y) {
                const double dx = (m_points[size_t(x)] - pa).squaredNorm();
                const double dy = (m_points[size_t(y)] - pa).squaredNorm();
                return dx < dy || (dx == dy && x < y);
            });
        for (size_t i = 0; i < end; ++i) {
            const int b = nearest[i];
            if (m_used[size_t(b)] || !inRegion(b))
                continue;
            for (size_t j = i + 1; j < end; ++j) {
                int c = nearest[j];
                if (m_used[size_t(c)] || !inRegion(c))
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
    bool isOnSolid(const Vec &p0, const Vec &p1, const Vec &p2) const
    {
        const Vec c = (p0 + p1 + p2) / 3;
        double radius = 0;
        const double distance = m_solid.distance(c, &radius);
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
        const double orbit2 = r * r - 0.25 * (pb - pa).squaredNorm();
        if (orbit2 < 0) { // no ball of this radius holds the edge
            markBoundary(e);
            return;
        }
        // The ball of face (a, b, opposite) for this edge's radius, where it fits.
        Vec start = e.center;
        ballCenter(pa, pb, m_points[size_t(e.opposite)], r, &start);
        Vec v0 = start - m;
        v0 -= v0.dot(axis) * axis;
        const int src = m_s[size_t(a)].spacing >= m_s[size_t(b)].spacing ? a : b;
        const Vec ba = pa - pb;
        // The first sample the rolling ball meets (least rotation; the first found of a tie).
        int best = -1;
        double bestAngle = std::numeric_limits<double>::infinity();
        Vec bestCenter = Vec::Zero();
        for (size_t i = m_nbrStart[size_t(src)]; i < m_nbrStart[size_t(src) + 1]; ++i) {
            const int k = m_nbrs[i];
            if (k == a || k == b || k == e.opposite)
                continue;
            const Vec &pk = m_points[size_t(k)];
            // A ball of radius r through a and b has its centre on a circle of radius
            // `orbit` round the edge; it can touch k only if k is within r of that circle (the
            // cheap half of what ballCenter() decides).
            // Without a root: (across - orbit)^2 + along^2 <= r^2 is
            // |v|^2 + orbit^2 - r^2 <= 2 orbit across, with across^2 = |v|^2 - along^2.
            const Vec v = pk - m;
            const double along = v.dot(axis);
            const double v2 = v.squaredNorm();
            const double lhs = v2 + orbit2 - r * r * (1 + 1e-9);
            // (r^2 (1 + 1e-9): a point on that shell within rounding counts as in reach.)
            if (lhs > 0 && lhs * lhs > 4 * orbit2 * std::max(0.0, v2 - along * along))
                continue;
            // The new face is (b, a, k).
            const Vec bk = pk - pb;
            const Vec n = ba.cross(bk);
            Vec c;
            if (!ballCenter(pb, ba, bk, n, r, &c))
                continue;
            Vec v1 = c - m;
            v1 -= v1.dot(axis) * axis;
            const double angle = rollOf(axis.dot(v0.cross(v1)), v0.dot(v1));
            // A ball rolling this far round the edge has left the surface: such a face would
            // fold back over its neighbour. (The normals last: they are the one more sample
            // to fetch, and few candidates get this far.)
            if (angle > kMaxRollPseudo || !(angle < bestAngle) || !normalsAgree(n, a, b, k))
                continue;
            bestAngle = angle;
            best = k;
            bestCenter = c;
        }
        // Its face must lie on the solid: one that stands off it (a bridge over a narrow gap or
        // a sharp crease, where the ball is too big) is left to hole closing and refinement.
        if (best >= 0 && !isOnSolid(pa, pb, m_points[size_t(best)]))
            best = -1;
        // The ball reaches another region first: that region's pivoter builds on from there.
        if (best < 0 || !inRegion(best)) {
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
        removeFrontEdge(a, b); // e is not used below: the pool may grow
        addFace(b, a, k);
        addFrontEdge(a, k, b, bestCenter);
        addFrontEdge(k, b, a, bestCenter);
    }

    const std::vector<SkinSample> &m_s;
    const SkinSolid &m_solid;
    double m_factor;
    double m_baseFactor;
    const std::vector<Vec> &m_points;
    const std::vector<size_t> &m_nbrStart;
    const std::vector<int> &m_nbrs;
    const std::vector<int> *m_region; // region of each sample, or nullptr: no restriction
    int m_mine;                       // the region this pivoter builds
    std::vector<char> m_used;
    std::vector<int> m_frontCount;
    std::vector<SkinFace> m_faces;
    VertexEdgeMap<7> m_meshEdges;             // directed edges of the faces made
    VertexEdgeMap<3> m_front;                 // directed front edge -> its index in m_pool
    std::vector<FrontEdge> m_pool;            // every front edge ever made, in order of creation
    std::vector<std::pair<int, int>> m_queue; // front edges to pivot, first in first out
    size_t m_head = 0;                        // next entry of m_queue
    PivotStats m_stats;
    std::vector<int> m_seedNeighbours; // trySeed()'s scratch list
    size_t m_takenOver = 0;            // faces takeOver() took
};

} // namespace

NeighbourLists pivotNeighbours(const std::vector<SkinSample> &samples,
                               const std::vector<Vec> &points,
                               double radiusFactor)
{
    std::vector<double> reach(samples.size());
    for (size_t i = 0; i < samples.size(); ++i)
        reach[i] = 2 * radiusFactor * samples[i].spacing;
    return neighboursWithin(points, reach);
}

std::vector<SkinFace> pivotBall(const std::vector<SkinSample> &samples,
                                const std::vector<Vec> &points,
                                const NeighbourLists &neighbours,
                                const SkinSolid &solid,
                                double radiusFactor,
                                PivotStats *stats,
                                const std::atomic<bool> *cancel)
{
    if (samples.size() < 3 || neighbours.start.size() != samples.size() + 1)
        return {};
    const int regions = slabCount(samples.size());
    if (regions <= 1) {
        Pivoter pivoter(samples, points, neighbours, solid, radiusFactor);
        return pivoter.run(stats, cancel);
    }
    // Large surfaces: the first pass runs on slabs of the samples side by side, then one
    // pivoter takes the pieces over and pivots on across the slabs' borders and through the
    // later passes. The slabs and the order of joining depend on the samples only, so the
    // result does not depend on the threads.
    const std::vector<int> region = slabRegions(points, regions);
    std::vector<std::optional<Pivoter>> parts(static_cast<size_t>(regions));
    parallelTasks(parts.size(), [&](size_t r, int) {
        parts[r].emplace(samples,
                         points,
                         neighbours,
                         solid,
                         radiusFactor,
                         &region,
                         int(r),
                         r == 0 ? samples.size() : samples.size() / size_t(regions));
        parts[r]->runRegion(cancel);
    });
    if (cancel && cancel->load(std::memory_order_relaxed))
        return {};
    Pivoter &whole = *parts[0];
    for (size_t r = 1; r < parts.size(); ++r) {
        whole.absorb(*parts[r]);
        parts[r].reset();
    }
    whole.reopen();
    return whole.run(stats, cancel);
}

std::vector<SkinFace> pivotIntoHoles(const std::vector<SkinSample> &samples,
                                     const std::vector<Vec> &points,
                                     const NeighbourLists &neighbours,
                                     const SkinSolid &solid,
                                     double radiusFactor,
                                     const std::vector<SkinFace> &faces,
                                     PivotStats *stats,
                                     const std::atomic<bool> *cancel)
{
    if (samples.size() < 3 || neighbours.start.size() != samples.size() + 1)
        return {};
    Pivoter pivoter(samples, points, neighbours, solid, radiusFactor);
    pivoter.takeOver(faces);
    return pivoter.madeFaces(stats, cancel);
}

} // namespace nereid
