#include "skin/solidvolume.h"

#include "skin/parallel.h"
#include "skin/solid.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace nereid {

namespace {

// The axes of the rays' frame: rays along z, laid out over x and y.
constexpr int kU = 0, kV = 1, kAlong = 2;
// The primitives' boxes may cover this many rays per ray the lattice may have, in all.
constexpr double kMaxPairsPerRay = 20;

struct Chord
{
    double t0, t1;
};

// The part of [t0, t1] (possibly unbounded) inside [lo, hi]; false if none.
bool clip(double t0, double t1, double lo, double hi, Chord *out)
{
    out->t0 = std::max(t0, lo);
    out->t1 = std::min(t1, hi);
    return out->t0 < out->t1;
}

} // namespace

SolidVolume::SolidVolume(const SkinSolid &solid, double spacing, std::size_t maxRays)
{
    for (int i = 0; i < solid.ballCount(); ++i)
        m_balls.push_back(solid.ball(i));
    for (int prim = 0; prim < solid.primitiveCount(); ++prim) {
        const auto [a, b] = solid.coneBalls(prim);
        m_prims.push_back({a, b});
    }
    if (m_balls.empty())
        return;
    Eigen::Vector3d lo, hi;
    ballsBox(m_balls, &lo, &hi);
    // The rays run along the longest extent, so that the lattice covers the smallest
    // cross-section, but tilted off it: a cylinder along a ray has a chord that jumps from 0 to
    // its full length at its outline, which a lattice samples badly (0.4% for the cone of two
    // equal balls), and creatures are often built along an axis.
    int longest = 0;
    (hi - lo).maxCoeff(&longest);
    const Eigen::Vector3d along
        = (Eigen::Vector3d::Unit(longest) + 0.29 * Eigen::Vector3d::Unit((longest + 1) % 3)
           + 0.17 * Eigen::Vector3d::Unit((longest + 2) % 3))
              .normalized();
    const Eigen::Vector3d across = along.unitOrthogonal();
    Eigen::Matrix3d rotation;
    rotation.row(0) = across;
    rotation.row(1) = along.cross(across);
    rotation.row(2) = along;
    // From here on the balls are in the rays' frame: along z, laid out over x and y.
    for (SkinBall &b : m_balls)
        b.center = rotation * b.center;
    ballsBox(m_balls, &lo, &hi);
    const Eigen::Vector3d extent = hi - lo;
    m_spacing = std::max(spacing, 1e-9 * std::max(1.0, extent.maxCoeff()));
    // Widened until the lattice has at most maxRays rays and the primitives' boxes cover at most
    // kMaxPairsPerRay times maxRays (many big balls stacked along the rays among small ones
    // would otherwise ask for each a large patch of a fine lattice).
    const auto lattice = [&](int k) { return std::max(1.0, std::ceil(extent[k] / m_spacing)); };
    // A primitive's box (at alpha 1) along axis k.
    const auto span = [&](const Primitive &p, int k) {
        const SkinBall &ba = m_balls[size_t(p.a)];
        const SkinBall &bb = m_balls[size_t(p.b)];
        return std::pair{std::min(ba.center[k] - ba.radius, bb.center[k] - bb.radius),
                         std::max(ba.center[k] + ba.radius, bb.center[k] + bb.radius)};
    };
    const auto boxRays = [&] {
        double pairs = 0;
        for (const Primitive &p : m_prims) {
            double cells = 1;
            for (int k : {kU, kV}) {
                const auto [l, h] = span(p, k);
                cells *= 1 + (h - l) / m_spacing;
            }
            pairs += cells;
        }
        return pairs;
    };
    const double rayLimit = double(std::max<std::size_t>(1, maxRays));
    for (int widen = 0; widen < 64; ++widen) {
        const double excess = std::max(lattice(kU) * lattice(kV) / rayLimit,
                                       boxRays() / (kMaxPairsPerRay * rayLimit));
        if (excess <= 1)
            break;
        m_spacing *= std::sqrt(excess) * 1.01;
    }
    m_columns = int(lattice(kU));
    const int rows = int(lattice(kV));
    m_origin = Eigen::Vector2d(lo[kU] + 0.5 * m_spacing, lo[kV] + 0.5 * m_spacing);

    // Which rays each primitive's box (at alpha 1) spans: counted, then filled in primitive order.
    const auto forRaysOf = [&](const Primitive &p, auto &&visit) {
        const auto range = [&](int k, double origin, int count) {
            const auto [l, h] = span(p, k);
            return std::pair{std::max(0, int(std::ceil((l - origin) / m_spacing))),
                             std::min(count - 1, int(std::floor((h - origin) / m_spacing)))};
        };
        const auto [i0, i1] = range(kU, m_origin.x(), m_columns);
        const auto [j0, j1] = range(kV, m_origin.y(), rows);
        for (int j = j0; j <= j1; ++j)
            for (int i = i0; i <= i1; ++i)
                visit(size_t(j) * size_t(m_columns) + size_t(i));
    };
    const size_t rays = size_t(m_columns) * size_t(rows);
    m_rayStart.assign(rays + 1, 0);
    for (const Primitive &p : m_prims)
        forRaysOf(p, [&](size_t r) { ++m_rayStart[r + 1]; });
    for (size_t r = 0; r < rays; ++r)
        m_rayStart[r + 1] += m_rayStart[r];
    m_rayPrims.resize(m_rayStart.back());
    std::vector<std::uint32_t> fill(m_rayStart.begin(), m_rayStart.end() - 1);
    for (size_t k = 0; k < m_prims.size(); ++k)
        forRaysOf(m_prims[k], [&](size_t r) { m_rayPrims[fill[r]++] = std::uint32_t(k); });
}

std::vector<SolidVolume::Frame> SolidVolume::frames(double alpha) const
{
    std::vector<Frame> out;
    out.reserve(m_prims.size());
    for (const Primitive &p : m_prims) {
        const SkinBall &ba = m_balls[size_t(p.a)];
        const SkinBall &bb = m_balls[size_t(p.b)];
        Frame f;
        f.a = ba.center;
        f.b = bb.center;
        f.ra = alpha * ba.radius;
        f.rb = alpha * bb.radius;
        const Eigen::Vector3d axis = bb.center - ba.center;
        f.d = axis.norm();
        // A ball, or a cone one of whose balls holds the other: no side.
        f.cone = p.a != p.b && f.d > std::abs(f.ra - f.rb);
        if (f.cone) {
            f.u = axis / f.d;
            f.sb = (f.ra - f.rb) / f.d;
            const double cb2 = std::max(1e-300, 1 - f.sb * f.sb);
            f.icb2 = 1 / cb2;
            f.xA = f.ra * f.sb;
            f.xB = f.d + f.rb * f.sb;
        }
        out.push_back(f);
    }
    return out;
}

bool SolidVolume::chord(const Frame &f, const Eigen::Vector3d &origin, double *t0, double *t1) const
{
    const auto sphere = [&](const Eigen::Vector3d &c, double r, Chord *out) {
        const double du = origin[kU] - c[kU], dv = origin[kV] - c[kV];
        const double h2 = r * r - du * du - dv * dv;
        if (h2 <= 0)
            return false;
        const double h = std::sqrt(h2);
        *out = {c[kAlong] - h, c[kAlong] + h};
        return true;
    };
    Chord pieces[3];
    int found = 0;
    if (sphere(f.a, f.ra, &pieces[found]))
        ++found;
    if (f.cone) {
        if (sphere(f.b, f.rb, &pieces[found]))
            ++found;
        // The side between the two balls' tangent circles: in the axis frame of A (x along
        // the axis, y from it) the points with x in [xA, xB] and x*sb + y*cb <= ra.
        const Eigen::Vector3d w = origin - f.a;
        const double x0 = w.dot(f.u), ux = f.u[kAlong];
        double lo = -1e300, hi = 1e300;
        if (std::abs(ux) > 1e-12) {
            lo = (f.xA - x0) / ux;
            hi = (f.xB - x0) / ux;
            if (lo > hi)
                std::swap(lo, hi);
        } else if (x0 < f.xA || x0 > f.xB) {
            lo = hi = 0;
        }
        if (lo < hi) {
            // |w + t e|^2 - x(t)^2 - R(t)^2 <= 0, with R(t) = (c0 - c1 t) / cb the side's
            // radius at the ray's point t: a quadratic qa t^2 + qb t + qc.
            const double c0 = f.ra - f.sb * x0, c1 = f.sb * ux;
            const double qa = 1 - ux * ux - c1 * c1 * f.icb2;
            const double qb = 2 * (w[kAlong] - x0 * ux + c0 * c1 * f.icb2);
            const double qc = w.squaredNorm() - x0 * x0 - c0 * c0 * f.icb2;
            const double disc = qb * qb - 4 * qa * qc;
            Chord side;
            if (std::abs(qa) < 1e-12) {
                // Parallel to the side's generatrix: a half-line, or all or nothing.
                if (std::abs(qb) > 1e-300) {
                    const double root = -qc / qb;
                    if (qb > 0 ? clip(-1e300, root, lo, hi, &side)
                               : clip(root, 1e300, lo, hi, &side))
                        pieces[found++] = side;
                } else if (qc <= 0) {
                    pieces[found++] = {lo, hi};
                }
            } else if (disc < 0) {
                if (qa < 0) // inside everywhere along the ray, within the slab
                    pieces[found++] = {lo, hi};
            } else {
                const double s = std::sqrt(disc);
                const double q = -0.5 * (qb + (qb >= 0 ? s : -s));
                double r0 = q / qa, r1 = q != 0 ? qc / q : r0;
                if (r0 > r1)
                    std::swap(r0, r1);
                if (qa > 0) {
                    if (clip(r0, r1, lo, hi, &side))
                        pieces[found++] = side;
                } else if (clip(-1e300, r0, lo, hi, &side) || clip(r1, 1e300, lo, hi, &side)) {
                    // Outside the roots; the slab holds one nappe only, so one piece.
                    pieces[found++] = side;
                }
            }
        }
    } else if (f.rb > f.ra && sphere(f.b, f.rb, &pieces[found])) {
        ++found; // a link whose second ball holds the first: that ball
    }
    if (found == 0)
        return false;
    // The round cone is convex: its chord is the hull of its pieces'.
    *t0 = pieces[0].t0;
    *t1 = pieces[0].t1;
    for (int k = 1; k < found; ++k) {
        *t0 = std::min(*t0, pieces[k].t0);
        *t1 = std::max(*t1, pieces[k].t1);
    }
    return true;
}

double SolidVolume::at(double alpha) const
{
    const size_t rays = rayCount();
    if (rays == 0)
        return 0;
    constexpr size_t kBlock = 2048;
    const std::vector<Frame> prims = frames(alpha);
    std::vector<double> sums((rays + kBlock - 1) / kBlock, 0.0);
    parallelBlocks(rays, kBlock, [&](size_t begin, size_t end, size_t block) {
        std::vector<Chord> chords;
        double sum = 0;
        for (size_t r = begin; r < end; ++r) {
            const std::uint32_t from = m_rayStart[r], to = m_rayStart[r + 1];
            if (from == to)
                continue;
            Eigen::Vector3d origin = Eigen::Vector3d::Zero();
            origin[kU] = m_origin.x() + double(r % size_t(m_columns)) * m_spacing;
            origin[kV] = m_origin.y() + double(r / size_t(m_columns)) * m_spacing;
            chords.clear();
            for (std::uint32_t k = from; k < to; ++k) {
                Chord c;
                if (chord(prims[m_rayPrims[k]], origin, &c.t0, &c.t1))
                    chords.push_back(c);
            }
            std::sort(chords.begin(), chords.end(), [](const Chord &x, const Chord &y) {
                return x.t0 < y.t0;
            });
            // The length of the chords' union.
            double start = 0, stop = -1e300;
            for (const Chord &c : chords) {
                if (c.t0 > stop) {
                    if (stop > start)
                        sum += stop - start;
                    start = c.t0;
                    stop = c.t1;
                } else {
                    stop = std::max(stop, c.t1);
                }
            }
            if (stop > start)
                sum += stop - start;
        }
        sums[block] = sum;
    });
    double length = 0;
    for (double s : sums) // in block order, so the result does not depend on the threads
        length += s;
    return length * m_spacing * m_spacing;
}

double estimateAlpha(const SolidVolume &volume, double target, double maxAlpha, double tolerance)
{
    const double lowest = 1e-3;
    double alpha = std::min(0.9, maxAlpha);
    double v = volume.at(alpha);
    // The volume grows about as alpha^p with p between 1 (long thin cones) and 3 (lone balls):
    // the first step takes p = 2.5, later ones the exponent the last two steps showed.
    double exponent = 2.5;
    for (int step = 0; step < 12 && v > 0; ++step) {
        if (std::abs(v - target) <= tolerance * target)
            break;
        const double next
            = std::clamp(alpha * std::pow(target / v, 1 / exponent), lowest, maxAlpha);
        if (next == alpha)
            break; // at a bound, and the volume asks to go beyond it
        const double nextVolume = volume.at(next);
        if (nextVolume > 0 && nextVolume != v)
            exponent = std::clamp(std::log(nextVolume / v) / std::log(next / alpha), 0.5, 4.0);
        alpha = next;
        v = nextVolume;
    }
    return alpha;
}

double guessAlpha(const SkinSolid &solid, double target, double maxAlpha)
{
    if (solid.ballCount() == 0)
        return maxAlpha;
    return estimateAlpha(SolidVolume(solid, 0.25 * solid.medianRadius()), target, maxAlpha);
}

} // namespace nereid
