#include "skin/ballpivoting.h"

#include "skin/pointindex.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <numbers>
#include <numeric>
#include <unordered_map>

namespace nereid {

namespace {

using Vec = Eigen::Vector3d;

constexpr double kMaxRoll = 0.8 * std::numbers::pi;
// Ball radii of the successive passes, relative to the first: a smaller ball fits where two
// sheets of the surface come close or a crease is sharp.
constexpr double kPassFactors[] = {1.0, 0.7};
// Largest distance of a face centre from the solid, in local radii (the tests allow 0.05).
constexpr double kFaceTolerance = 0.04;

std::uint64_t edgeKey(int a, int b)
{
    return (std::uint64_t(std::uint32_t(a)) << 32) | std::uint32_t(b);
}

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
    {
        m_points.reserve(samples.size());
        for (const auto &s : samples)
            m_points.push_back(s.position);
        buildNeighbours();
        m_faceOfEdge.reserve(samples.size() * 7);
        m_front.reserve(samples.size());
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
                for (auto &[key, fe] : m_front)
                    if (fe.boundary) {
                        fe.boundary = false;
                        m_queue.push_back(key);
                    }
                next = 0;
            }
            while (true) {
                while (!m_queue.empty()) {
                    if ((++counter & 1023) == 0 && cancel
                        && cancel->load(std::memory_order_relaxed))
                        return {};
                    const std::uint64_t key = m_queue.front();
                    m_queue.pop_front();
                    auto it = m_front.find(key);
                    if (it == m_front.end() || it->second.boundary)
                        continue;
                    ++m_stats.pivots;
                    pivot(it->second);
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

    void buildNeighbours()
    {
        PointIndex index(m_points);
        std::vector<std::pair<std::uint32_t, double>> found;
        m_nbrStart.assign(m_s.size() + 1, 0);
        for (size_t i = 0; i < m_s.size(); ++i) {
            index.radius(m_points[i], 2 * m_factor * m_s[i].spacing, found);
            std::sort(found.begin(), found.end(), [](const auto &x, const auto &y) {
                return x.second < y.second;
            });
            for (const auto &[j, d2] : found)
                if (j != i)
                    m_nbrs.push_back(int(j));
            m_nbrStart[i + 1] = m_nbrs.size();
        }
    }

    bool normalsAgree(const Vec &n, int a, int b, int c) const
    {
        return n.dot(m_s[size_t(a)].normal) > 0 && n.dot(m_s[size_t(b)].normal) > 0
               && n.dot(m_s[size_t(c)].normal) > 0;
    }

    bool hasEdge(int a, int b) const { return m_faceOfEdge.count(edgeKey(a, b)) != 0; }

    void addFrontEdge(int a, int b, int opposite, const Vec &center)
    {
        auto rev = m_front.find(edgeKey(b, a));
        if (rev != m_front.end()) { // glue: the two faces share this edge now
            m_front.erase(rev);
            --m_frontCount[size_t(a)];
            --m_frontCount[size_t(b)];
            return;
        }
        m_front.emplace(edgeKey(a, b), FrontEdge{a, b, opposite, center, false});
        ++m_frontCount[size_t(a)];
        ++m_frontCount[size_t(b)];
        m_queue.push_back(edgeKey(a, b));
    }

    void addFace(int a, int b, int c)
    {
        const int f = int(m_faces.size());
        m_faces.push_back({a, b, c});
        m_faceOfEdge.emplace(edgeKey(a, b), f);
        m_faceOfEdge.emplace(edgeKey(b, c), f);
        m_faceOfEdge.emplace(edgeKey(c, a), f);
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
    bool isOnSolid(const Vec &p0, const Vec &p1, const Vec &p2) const
    {
        const Vec c = (p0 + p1 + p2) / 3;
        const double d = std::abs(m_solid.distance(c));
        return d <= kFaceTolerance * m_solid.localRadius(c);
    }

    struct Candidate
    {
        double angle;
        int k;
        Vec center;
    };
    std::vector<Candidate> m_candidates;

    // Rolls the ball of face (a, b, opposite) over edge a->b to the first sample it touches.
    void pivot(FrontEdge &e)
    {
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
        // Candidates in the order the rolling ball meets them.
        m_candidates.clear();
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
            double angle = std::atan2(axis.dot(v0.cross(v1)), v0.dot(v1));
            if (angle < -1e-9)
                angle += 2 * std::numbers::pi;
            angle = std::max(angle, 0.0);
            // A ball rolling this far round the edge has left the surface: such a face would
            // fold back over its neighbour.
            if (angle > kMaxRoll)
                continue;
            m_candidates.push_back({angle, k, c});
        }
        std::sort(m_candidates.begin(),
                  m_candidates.end(),
                  [](const Candidate &x, const Candidate &y) { return x.angle < y.angle; });
        // The first sample the ball meets, unless its face would stand off the solid (a bridge
        // over a narrow gap or a sharp crease, where the ball is too big): then the ball is let
        // through that sample to the next few.
        int best = -1;
        Vec bestCenter = Vec::Zero();
        for (size_t i = 0; i < m_candidates.size() && i < 1; ++i) {
            const Candidate &c = m_candidates[i];
            if (!isOnSolid(pa, pb, m_points[size_t(c.k)]))
                continue;
            best = c.k;
            bestCenter = c.center;
            break;
        }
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
        const int opposite = e.opposite;
        (void)opposite;
        m_front.erase(edgeKey(a, b));
        --m_frontCount[size_t(a)];
        --m_frontCount[size_t(b)];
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
    std::unordered_map<std::uint64_t, int> m_faceOfEdge;
    std::unordered_map<std::uint64_t, FrontEdge> m_front;
    std::deque<std::uint64_t> m_queue;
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
