#pragma once

#include "skin/edgetable.h"
#include "skin/skininput.h"

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

namespace nereid {

// The solid of spec section 6 for a shrink factor alpha: every ball shrunk to alpha*r and, for
// every linked pair, the convex hull of its two shrunk balls (a round cone). Primitive indices:
// balls first (primitive i is ball i), then one cone per link (primitive balls+k is link k).
// Lengths are in world units; signed distances are negative inside.
class SkinSolid
{
public:
    SkinSolid(const SkinInput &input, double alpha);

    void setAlpha(double alpha);
    double alpha() const { return m_alpha; }

    int primitiveCount() const { return int(m_balls.size() + m_links.size()); }
    // How many times finer than the asked resolution a primitive is sampled (1 unless set):
    // a pass that missed the bounds somewhere samples the primitives there more finely.
    double detail(int prim) const
    {
        return m_detail.empty() ? 1.0 : double(m_detail[size_t(prim)]);
    }
    void setDetail(int prim, double detail);
    // Every primitive's detail at once, to be given back by setDetails() (empty while all are 1).
    const std::vector<float> &details() const { return m_detail; }
    void setDetails(std::vector<float> details) { m_detail = std::move(details); }
    int ballCount() const { return int(m_balls.size()); }
    bool isCone(int prim) const { return prim >= ballCount(); }
    // The two balls of a cone primitive (or the ball twice).
    std::pair<int, int> coneBalls(int prim) const;
    const SkinBall &ball(int i) const { return m_balls[size_t(i)]; }

    // Signed distance from p to one primitive's surface (exact for spheres and round cones).
    double primitiveDistance(int prim, const Eigen::Vector3d &p) const;
    // Signed distance and its gradient (the outward unit normal of the nearest surface point).
    double primitiveDistance(int prim, const Eigen::Vector3d &p, Eigen::Vector3d *grad) const;
    // Radius of a primitive at the current alpha: the ball's, or the smaller of a cone's two.
    double primitiveRadius(int prim) const;
    // True if the primitives are tangent along a whole circle (a ball and a cone of its links),
    // so their union is smooth there and has no crease.
    bool isSmoothNeighbour(int a, int b) const;

    // Calls f(prim) for every primitive whose bounding box, at alpha = 1 and grown by the
    // margin given to the constructor's grid, contains p. Cheap: a hashed grid lookup.
    template<typename F>
    void forEachNear(const Eigen::Vector3d &p, F &&f) const
    {
        const int *cell = m_cellIds.find(std::uint64_t(cellKey(p)));
        if (!cell)
            return;
        for (std::uint32_t i = m_cellStart[size_t(*cell)]; i < m_cellStart[size_t(*cell) + 1]; ++i)
            f(m_cellPrims[i]);
    }
    // True if primitive prim's signed distance at p is surely above `bound`: p lies outside the
    // primitive's box (at the current alpha, a hair wider), farther from it than a positive
    // bound. A box costs a third of a distance, so loops after the least distance, or after
    // distances under a threshold, pass over the primitives it rules out: their results stay
    // exactly the same, the primitives near a point being many where radii vary.
    bool isFartherThan(int prim, const Eigen::Vector3d &p, double bound) const
    {
        const PrimitiveBox &b = m_boxes[size_t(prim)];
        const double dx = std::max({b.lo.x() - p.x(), 0.0, p.x() - b.hi.x()});
        const double dy = std::max({b.lo.y() - p.y(), 0.0, p.y() - b.hi.y()});
        const double dz = std::max({b.lo.z() - p.z(), 0.0, p.z() - b.hi.z()});
        const double gap2 = dx * dx + dy * dy + dz * dz;
        return gap2 > 0 && (bound <= 0 || gap2 > bound * bound);
    }
    // Signed distance of the union; also returns the nearest primitive. Far from the solid
    // (no primitive near) the result is +margin and prim = -1.
    double distance(const Eigen::Vector3d &p, int *nearestPrim = nullptr) const;
    // Local radius at p (spec of the Hausdorff bound): radius of the nearest primitive.
    double localRadius(const Eigen::Vector3d &p) const;
    // distance(p) and localRadius(p) in one pass over the primitives.
    double distance(const Eigen::Vector3d &p, double *localRadius) const;
    // The primitive that covers p most deeply, other than `own`, `skip` and `skip2` (-1 for
    // none); -1 if none does.
    int coveringPrimitive(const Eigen::Vector3d &p, int own, int skip = -1, int skip2 = -1) const;
    double margin() const { return m_margin; }
    // The balls' median radius at alpha 1 (0 without balls).
    double medianRadius() const { return m_medianRadius; }

    // Point of a ball primitive for a fixed outward direction n (unit).
    Eigen::Vector3d ballPoint(int ball, const Eigen::Vector3d &n) const
    {
        return m_balls[size_t(ball)].center + m_alpha * m_balls[size_t(ball)].radius * n;
    }
    // Point on a cone's side: t in [0, 1] from the first ball's tangent circle to the second's,
    // w a unit vector perpendicular to the axis (the azimuth). Also returns the outward normal.
    Eigen::Vector3d conePoint(int prim,
                              double t,
                              const Eigen::Vector3d &w,
                              Eigen::Vector3d *normal = nullptr) const;
    // Unit axis of a cone (first ball to second).
    Eigen::Vector3d coneAxis(int prim) const;

    double targetVolume() const;

private:
    std::int64_t cellKey(const Eigen::Vector3d &p) const;

    // A cone's frame at the current alpha, worked out once (the distance is asked millions of
    // times per skin): first ball's centre, unit axis and length, the radii, and the sine and
    // cosine of the side's slope.
    struct ConeFrame
    {
        Eigen::Vector3d a, u;
        double d, ra, rb, sb, cb;
    };
    void updateFrames();
    // The box of a primitive's two balls at the current alpha (the hull lies in it), widened
    // by far more than the rounding of a distance, so isFartherThan() never rules out a
    // primitive whose computed distance would pass.
    struct PrimitiveBox
    {
        Eigen::Vector3d lo, hi;
    };

    std::vector<SkinBall> m_balls;
    std::vector<std::pair<int, int>> m_links;
    std::vector<ConeFrame> m_frames;           // one per link
    std::vector<PrimitiveBox> m_boxes;         // one per primitive
    std::vector<float> m_detail;               // per primitive, empty while all are 1
    std::vector<std::vector<int>> m_ballLinks; // cone primitives touching each ball
    double m_alpha = 1;
    double m_margin = 0;
    double m_medianRadius = 0;
    double m_cell = 1;
    // The primitives near each cell of a grid, in primitive order: cell key -> cell id, and
    // cell id c's primitives m_cellPrims[m_cellStart[c] .. m_cellStart[c + 1] - 1] (flat, as a
    // map of vectors cost a node and a vector to chase on every query).
    EdgeTable m_cellIds;
    std::vector<std::uint32_t> m_cellStart;
    std::vector<int> m_cellPrims;
};

// Inline, as the next: asked per primitive in loops all over the skin.
inline std::pair<int, int> SkinSolid::coneBalls(int prim) const
{
    if (prim < ballCount())
        return {prim, prim};
    return m_links[size_t(prim - ballCount())];
}

inline double SkinSolid::primitiveRadius(int prim) const
{
    const auto [a, b] = coneBalls(prim);
    return m_alpha * std::min(m_balls[size_t(a)].radius, m_balls[size_t(b)].radius);
}

inline bool SkinSolid::isSmoothNeighbour(int a, int b) const
{
    if (a == b)
        return true;
    if (isCone(a) == isCone(b))
        return false;
    const int ball = isCone(a) ? b : a;
    const auto [c0, c1] = coneBalls(isCone(a) ? a : b);
    return ball == c0 || ball == c1;
}

// Inline: the skin asks it millions of times, mostly from loops over the primitives near a point
// in other files (without the gradient, whose branches then fold away).
inline double SkinSolid::primitiveDistance(int prim,
                                           const Eigen::Vector3d &p,
                                           Eigen::Vector3d *grad) const
{
    const auto sphere = [&](const SkinBall &b) {
        const Eigen::Vector3d v = p - b.center;
        const double len = v.norm();
        if (grad)
            *grad = len > 0 ? Eigen::Vector3d(v / len) : Eigen::Vector3d::UnitZ();
        return len - m_alpha * b.radius;
    };
    if (!isCone(prim))
        return sphere(m_balls[size_t(prim)]);
    const ConeFrame &f = m_frames[size_t(prim - ballCount())];
    const Eigen::Vector3d v = p - f.a;
    const double x = v.dot(f.u);
    const Eigen::Vector3d radial = v - x * f.u;
    const double y = radial.norm();
    // Coordinate along the side's generatrix, 0 at A's tangent circle, d*cb at B's.
    const double q = x * f.cb - y * f.sb;
    if (q < 0)
        return sphere(m_balls[size_t(coneBalls(prim).first)]);
    if (q > f.d * f.cb)
        return sphere(m_balls[size_t(coneBalls(prim).second)]);
    if (grad) {
        // On the axis any direction across it will do.
        const Eigen::Vector3d a
            = std::abs(f.u.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
        const Eigen::Vector3d w
            = y > 1e-300 ? Eigen::Vector3d(radial / y) : (a - a.dot(f.u) * f.u).normalized();
        *grad = f.sb * f.u + f.cb * w;
    }
    return x * f.sb + y * f.cb - f.ra;
}

inline double SkinSolid::primitiveDistance(int prim, const Eigen::Vector3d &p) const
{
    return primitiveDistance(prim, p, nullptr);
}

} // namespace nereid
