#include "skin/solid.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace nereid {

namespace {

// See the constructor: the grid's cells per primitive, on average, at most.
constexpr double kMaxCellsPerPrimitive = 2000;

std::int64_t packCell(std::int64_t x, std::int64_t y, std::int64_t z)
{
    constexpr std::int64_t mask = (std::int64_t(1) << 21) - 1;
    return ((x & mask) << 42) | ((y & mask) << 21) | (z & mask);
}

} // namespace

SkinSolid::SkinSolid(const SkinInput &input, double alpha)
    : m_balls(input.balls)
    , m_alpha(alpha)
{
    const int n = int(m_balls.size());
    m_ballLinks.resize(size_t(n));
    for (const auto &[a, b] : input.links) {
        if (a < 0 || b < 0 || a >= n || b >= n || a == b)
            continue;
        const double d = (m_balls[size_t(a)].center - m_balls[size_t(b)].center).norm();
        // A hull adds nothing when one ball holds the other (impossible for touching balls).
        if (d <= std::abs(m_balls[size_t(a)].radius - m_balls[size_t(b)].radius) + 1e-12)
            continue;
        const int prim = n + int(m_links.size());
        m_links.emplace_back(a, b);
        m_ballLinks[size_t(a)].push_back(prim);
        m_ballLinks[size_t(b)].push_back(prim);
    }

    updateFrames();

    std::vector<double> radii;
    double maxRadius = 0;
    for (const auto &b : m_balls) {
        radii.push_back(b.radius);
        maxRadius = std::max(maxRadius, b.radius);
    }
    if (radii.empty())
        return;
    std::nth_element(radii.begin(), radii.begin() + long(radii.size() / 2), radii.end());
    m_medianRadius = radii[radii.size() / 2];
    m_cell = std::max(2.0 * m_medianRadius, 1e-9);
    m_margin = 0.5 * maxRadius;

    // Every primitive's box at alpha = 1, grown by half its largest radius, and the cells it
    // covers.
    const auto boxOf = [&](int prim) {
        const auto [a, b] = coneBalls(prim);
        const SkinBall &ba = m_balls[size_t(a)];
        const SkinBall &bb = m_balls[size_t(b)];
        const double grow = 1.5 * std::max(ba.radius, bb.radius);
        return std::pair<Eigen::Vector3d, Eigen::Vector3d>{
            ba.center.cwiseMin(bb.center).array() - grow,
            ba.center.cwiseMax(bb.center).array() + grow};
    };
    const auto cellsOf = [&](int prim) {
        const auto [lo, hi] = boxOf(prim);
        return ((hi / m_cell).array().floor() - (lo / m_cell).array().floor() + 1).prod();
    };
    // Big balls among many small ones (whose median sets the cell) would cover millions of
    // cells each: the cell doubles until they cover at most kMaxCellsPerPrimitive on average
    // (the built-in creatures' cover 20 to 150).
    for (int widen = 0; widen < 64; ++widen) {
        double cells = 0;
        for (int prim = 0; prim < primitiveCount(); ++prim)
            cells += cellsOf(prim);
        if (cells <= kMaxCellsPerPrimitive * primitiveCount())
            break;
        m_cell *= 2;
    }

    // Hash the boxes: count the primitives of each cell, then fill the cells in primitive order.
    const auto forCellsOf = [&](int prim, auto &&visit) {
        const auto [lo, hi] = boxOf(prim);
        const Eigen::Vector3d cl = (lo / m_cell).array().floor();
        const Eigen::Vector3d ch = (hi / m_cell).array().floor();
        for (auto x = std::int64_t(cl.x()); x <= std::int64_t(ch.x()); ++x)
            for (auto y = std::int64_t(cl.y()); y <= std::int64_t(ch.y()); ++y)
                for (auto z = std::int64_t(cl.z()); z <= std::int64_t(ch.z()); ++z)
                    visit(std::uint64_t(packCell(x, y, z)));
    };
    std::vector<std::uint32_t> counts;
    for (int prim = 0; prim < primitiveCount(); ++prim)
        forCellsOf(prim, [&](std::uint64_t key) {
            if (const int *id = m_cellIds.find(key)) {
                ++counts[size_t(*id)];
            } else {
                m_cellIds.insert(key, int(counts.size()));
                counts.push_back(1);
            }
        });
    m_cellStart.assign(counts.size() + 1, 0);
    for (size_t c = 0; c < counts.size(); ++c)
        m_cellStart[c + 1] = m_cellStart[c] + counts[c];
    m_cellPrims.resize(m_cellStart.back());
    std::vector<std::uint32_t> fill(m_cellStart.begin(), m_cellStart.end() - 1);
    for (int prim = 0; prim < primitiveCount(); ++prim)
        forCellsOf(prim, [&](std::uint64_t key) {
            m_cellPrims[fill[size_t(*m_cellIds.find(key))]++] = prim;
        });
}

void SkinSolid::setAlpha(double alpha)
{
    m_alpha = alpha;
    updateFrames();
}

void SkinSolid::updateFrames()
{
    m_frames.resize(m_links.size());
    for (size_t k = 0; k < m_links.size(); ++k) {
        const SkinBall &A = m_balls[size_t(m_links[k].first)];
        const SkinBall &B = m_balls[size_t(m_links[k].second)];
        ConeFrame &f = m_frames[k];
        const Eigen::Vector3d axis = B.center - A.center;
        f.a = A.center;
        f.d = axis.norm();
        f.u = axis / f.d;
        f.ra = m_alpha * A.radius;
        f.rb = m_alpha * B.radius;
        f.sb = (f.ra - f.rb) / f.d;
        f.cb = std::sqrt(std::max(0.0, 1 - f.sb * f.sb));
    }
    m_boxes.resize(size_t(primitiveCount()));
    for (int prim = 0; prim < primitiveCount(); ++prim) {
        const auto [a, b] = coneBalls(prim);
        const SkinBall &A = m_balls[size_t(a)];
        const SkinBall &B = m_balls[size_t(b)];
        const Eigen::Vector3d lo = (A.center.array() - m_alpha * A.radius)
                                       .cwiseMin(B.center.array() - m_alpha * B.radius);
        const Eigen::Vector3d hi = (A.center.array() + m_alpha * A.radius)
                                       .cwiseMax(B.center.array() + m_alpha * B.radius);
        const double scale = std::max(lo.cwiseAbs().maxCoeff(), hi.cwiseAbs().maxCoeff())
                             + m_alpha * std::max(A.radius, B.radius);
        const double widen = 1e-9 * scale;
        m_boxes[size_t(prim)] = PrimitiveBox{lo.array() - widen, hi.array() + widen};
    }
}

void SkinSolid::setDetail(int prim, double detail)
{
    if (m_detail.empty())
        m_detail.assign(size_t(primitiveCount()), 1.0f);
    m_detail[size_t(prim)] = float(detail);
}

std::int64_t SkinSolid::cellKey(const Eigen::Vector3d &p) const
{
    return packCell(std::int64_t(std::floor(p.x() / m_cell)),
                    std::int64_t(std::floor(p.y() / m_cell)),
                    std::int64_t(std::floor(p.z() / m_cell)));
}

double SkinSolid::distance(const Eigen::Vector3d &p, int *nearestPrim) const
{
    double best = std::numeric_limits<double>::max();
    int bestPrim = -1;
    forEachNear(p, [&](int prim) {
        if (isFartherThan(prim, p, best))
            return;
        const double d = primitiveDistance(prim, p);
        if (d < best) {
            best = d;
            bestPrim = prim;
        }
    });
    if (nearestPrim)
        *nearestPrim = bestPrim;
    return best;
}

double SkinSolid::localRadius(const Eigen::Vector3d &p) const
{
    double best = std::numeric_limits<double>::max();
    double radius = 0;
    forEachNear(p, [&](int prim) {
        if (isFartherThan(prim, p, best))
            return;
        const double d = std::abs(primitiveDistance(prim, p));
        if (d < best) {
            best = d;
            radius = primitiveRadius(prim);
        }
    });
    return radius;
}

double SkinSolid::distance(const Eigen::Vector3d &p, double *localRadius) const
{
    double best = std::numeric_limits<double>::max();
    double nearest = std::numeric_limits<double>::max();
    double radius = 0;
    forEachNear(p, [&](int prim) {
        if (isFartherThan(prim, p, std::max(best, nearest)))
            return;
        const double d = primitiveDistance(prim, p);
        best = std::min(best, d);
        if (std::abs(d) < nearest) {
            nearest = std::abs(d);
            radius = primitiveRadius(prim);
        }
    });
    *localRadius = radius;
    return best;
}

int SkinSolid::coveringPrimitive(const Eigen::Vector3d &p, int own, int skip, int skip2) const
{
    int cover = -1;
    double deepest = -1e-12 * primitiveRadius(own);
    forEachNear(p, [&](int q) {
        if (q == own || q == skip || q == skip2 || isFartherThan(q, p, 0))
            return;
        const double d = primitiveDistance(q, p);
        if (d < deepest) {
            deepest = d;
            cover = q;
        }
    });
    return cover;
}

Eigen::Vector3d SkinSolid::coneAxis(int prim) const
{
    return m_frames[size_t(prim - ballCount())].u;
}

Eigen::Vector3d SkinSolid::conePoint(int prim,
                                     double t,
                                     const Eigen::Vector3d &w,
                                     Eigen::Vector3d *normal) const
{
    const ConeFrame &f = m_frames[size_t(prim - ballCount())];
    const Eigen::Vector3d m = f.sb * f.u + f.cb * w;
    if (normal)
        *normal = m;
    const SkinBall &B = m_balls[size_t(coneBalls(prim).second)];
    return (1 - t) * (f.a + f.ra * m) + t * (B.center + f.rb * m);
}

double SkinSolid::targetVolume() const
{
    double v = 0;
    for (const auto &b : m_balls)
        v += 4.0 / 3.0 * std::numbers::pi * b.radius * b.radius * b.radius;
    return v;
}

} // namespace nereid
