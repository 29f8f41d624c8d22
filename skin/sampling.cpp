#include "skin/sampling.h"

#include "skin/neighbourlists.h"
#include "skin/parallel.h"

#include <Eigen/LU>

#include <algorithm>
#include <array>
#include <cmath>
#include <initializer_list>
#include <numbers>
#include <numeric>
#include <optional>

namespace nereid {

namespace {

// Least volume spanned by the three unit normals at a corner (their determinant) for the corner
// to count as one: below it two surfaces are nearly tangent there.
constexpr double kCornerMinSpan = 0.02;

// Samples per thread when the conflicts between contested samples are looked up.
constexpr std::size_t kConflictChunk = 4096;

bool isCancelled(const std::atomic<bool> *cancel)
{
    return cancel && cancel->load(std::memory_order_relaxed);
}

// Generatrix parameter t of the point of cone `prim`'s side nearest p, unclamped.
double coneParameter(const SkinSolid &solid, int prim, const Eigen::Vector3d &p)
{
    const auto [ia, ib] = solid.coneBalls(prim);
    const SkinBall &A = solid.ball(ia);
    const SkinBall &B = solid.ball(ib);
    const Eigen::Vector3d axis = B.center - A.center;
    const double d = axis.norm();
    const Eigen::Vector3d u = axis / d;
    const double sb = solid.alpha() * (A.radius - B.radius) / d;
    const double cb = std::sqrt(std::max(0.0, 1 - sb * sb));
    const Eigen::Vector3d v = p - A.center;
    const double x = v.dot(u);
    const double y = (v - x * u).norm();
    return (x * cb - y * sb) / (d * cb);
}

// A primitive other than those in `except` that covers q by more than `depth`, or -1 (the last
// one found, if several do).
int coverOf(const SkinSolid &solid,
            const Eigen::Vector3d &q,
            std::initializer_list<int> except,
            double depth)
{
    int cover = -1;
    solid.forEachNear(q, [&](int prim) {
        if (std::find(except.begin(), except.end(), prim) == except.end()
            && !solid.isFartherThan(prim, q, 0) && solid.primitiveDistance(prim, q) < -depth)
            cover = prim;
    });
    return cover;
}

// The spacing on a cone where its radius is rho (its smaller radius rmin): see kConeChordFactor.
double coneSpacing(double rho, double rmin, double resolution)
{
    return std::min(kSpacingFactor * rho, std::sqrt(kConeChordFactor * rho * rmin)) / resolution;
}

// How far a ball or cone sample stands off its primitive along its normal (its lift, relative to
// the primitive's radius there); 0 for the other kinds.
double liftDistance(const SkinSolid &solid, const SkinSample &s)
{
    if (s.kind == SampleKind::Ball)
        return s.lift * solid.alpha() * solid.ball(s.prim).radius;
    if (s.kind != SampleKind::Cone || s.lift <= 0)
        return 0;
    const auto [ia, ib] = solid.coneBalls(s.prim);
    const double rho
        = solid.alpha() * ((1 - s.t) * solid.ball(ia).radius + s.t * solid.ball(ib).radius);
    return s.lift * rho;
}

} // namespace

Eigen::Vector3d perpendicular(const Eigen::Vector3d &u)
{
    const Eigen::Vector3d a
        = std::abs(u.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
    return (a - a.dot(u) * u).normalized();
}

double spacingOn(const SkinSolid &solid, int prim, const Eigen::Vector3d &p, double resolution)
{
    resolution *= solid.detail(prim);
    if (!solid.isCone(prim))
        return kSpacingFactor / resolution * solid.alpha() * solid.ball(prim).radius;
    const auto [ia, ib] = solid.coneBalls(prim);
    const double t = std::clamp(coneParameter(solid, prim, p), 0.0, 1.0);
    const double ra = solid.alpha() * solid.ball(ia).radius;
    const double rb = solid.alpha() * solid.ball(ib).radius;
    return coneSpacing((1 - t) * ra + t * rb, std::min(ra, rb), resolution);
}

void sampleFinerNear(SkinSolid &solid, const std::vector<Eigen::Vector3d> &misses, double step)
{
    std::vector<char> near(size_t(solid.primitiveCount()), 0);
    for (const Eigen::Vector3d &p : misses) {
        const double reach = kDetailReach * solid.localRadius(p);
        solid.forEachNear(p, [&](int prim) {
            if (!solid.isFartherThan(prim, p, reach)
                && std::abs(solid.primitiveDistance(prim, p)) <= reach)
                near[size_t(prim)] = 1;
        });
    }
    for (int prim = 0; prim < solid.primitiveCount(); ++prim)
        if (near[size_t(prim)])
            solid.setDetail(prim, std::min(std::max(kMostDetail, step), step * solid.detail(prim)));
}

bool projectToCrease(const SkinSolid &solid, int a, int b, Eigen::Vector3d &p, double maxMove)
{
    const Eigen::Vector3d start = p;
    Eigen::Vector3d q = p;
    const double scale = std::max(solid.primitiveRadius(a), solid.primitiveRadius(b));
    for (int it = 0; it < 12; ++it) {
        Eigen::Vector3d ga, gb;
        const double fa = solid.primitiveDistance(a, q, &ga);
        const double fb = solid.primitiveDistance(b, q, &gb);
        if (std::abs(fa) < 1e-12 * scale && std::abs(fb) < 1e-12 * scale)
            break;
        const double c = ga.dot(gb);
        if (std::abs(c) > 0.995) // nearly tangent: no well-defined crease here
            return false;
        const double inv = 1 / (1 - c * c);
        const double la = inv * (fa - c * fb);
        const double lb = inv * (fb - c * fa);
        q -= la * ga + lb * gb;
        if ((q - start).norm() > maxMove)
            return false;
    }
    if (std::abs(solid.primitiveDistance(a, q)) > 1e-9 * scale
        || std::abs(solid.primitiveDistance(b, q)) > 1e-9 * scale)
        return false;
    p = q;
    return true;
}

bool projectToCorner(
    const SkinSolid &solid, int a, int b, int c, Eigen::Vector3d &p, double maxMove)
{
    const std::array<int, 3> prims{a, b, c};
    const double scale
        = std::max({solid.primitiveRadius(a), solid.primitiveRadius(b), solid.primitiveRadius(c)});
    const auto residual = [&](const Eigen::Vector3d &q, Eigen::Matrix3d *jacobian) {
        Eigen::Vector3d f;
        for (int k = 0; k < 3; ++k) {
            Eigen::Vector3d g;
            f[k] = solid.primitiveDistance(prims[size_t(k)], q, &g);
            jacobian->row(k) = g.transpose();
        }
        return f;
    };
    Eigen::Vector3d q = p;
    Eigen::Matrix3d jacobian;
    for (int it = 0; it < 16; ++it) {
        const Eigen::Vector3d f = residual(q, &jacobian);
        if (f.cwiseAbs().maxCoeff() < 1e-12 * scale)
            break;
        // The rows are unit normals: the determinant is the volume they span, small where two
        // surfaces are nearly tangent or all three normals nearly share a plane.
        if (std::abs(jacobian.determinant()) < kCornerMinSpan)
            return false;
        q -= jacobian.partialPivLu().solve(f);
        if ((q - p).norm() > maxMove)
            return false;
    }
    if (residual(q, &jacobian).cwiseAbs().maxCoeff() > 1e-9 * scale
        || std::abs(jacobian.determinant()) < kCornerMinSpan)
        return false;
    p = q;
    return true;
}

SkinSample creaseSample(
    const SkinSolid &solid, int a, int b, const Eigen::Vector3d &q, double spacing)
{
    SkinSample s;
    s.kind = SampleKind::Crease;
    s.prim = std::min(a, b);
    s.prim2 = std::max(a, b);
    s.position = q;
    Eigen::Vector3d ga, gb;
    solid.primitiveDistance(s.prim, q, &ga);
    solid.primitiveDistance(s.prim2, q, &gb);
    s.normal = (ga + gb).normalized();
    s.spacing = spacing;
    s.nearSeam = true;
    return s;
}

SkinSample cornerSample(
    const SkinSolid &solid, int a, int b, int c, const Eigen::Vector3d &q, double spacing)
{
    SkinSample s;
    s.kind = SampleKind::Corner;
    s.prim = a;
    s.prim2 = b;
    s.prim3 = c;
    s.position = q;
    Eigen::Vector3d normal = Eigen::Vector3d::Zero();
    for (int prim : {a, b, c}) {
        Eigen::Vector3d g;
        solid.primitiveDistance(prim, q, &g);
        normal += g;
    }
    s.normal = normal.normalized();
    s.spacing = spacing;
    s.nearSeam = true;
    return s;
}

bool placeSample(const SkinSolid &solid, SkinSample &s)
{
    switch (s.kind) {
    case SampleKind::Ball:
        s.position = solid.ballPoint(s.prim, s.dir) + liftDistance(solid, s) * s.dir;
        s.normal = s.dir;
        return true;
    case SampleKind::Cone:
        s.position = solid.conePoint(s.prim, s.t, s.dir, &s.normal);
        s.position += liftDistance(solid, s) * s.normal;
        return true;
    case SampleKind::Crease: {
        Eigen::Vector3d q = s.position;
        if (!projectToCrease(solid, s.prim, s.prim2, q, 4 * s.spacing))
            return false;
        s.position = q;
        s.normal = creaseSample(solid, s.prim, s.prim2, q, s.spacing).normal;
        return true;
    }
    case SampleKind::Corner: {
        Eigen::Vector3d q = s.position;
        if (!projectToCorner(solid, s.prim, s.prim2, s.prim3, q, 4 * s.spacing)
            && !projectToCrease(solid, s.prim, s.prim2, q, 4 * s.spacing))
            return false;
        s.position = q;
        s.normal = cornerSample(solid, s.prim, s.prim2, s.prim3, q, s.spacing).normal;
        return true;
    }
    }
    return false;
}

double sampleRadius(const SkinSolid &solid, const SkinSample &s)
{
    switch (s.kind) {
    case SampleKind::Crease:
        return std::min(solid.primitiveRadius(s.prim), solid.primitiveRadius(s.prim2));
    case SampleKind::Corner:
        return std::min({solid.primitiveRadius(s.prim),
                         solid.primitiveRadius(s.prim2),
                         solid.primitiveRadius(s.prim3)});
    case SampleKind::Ball:
    case SampleKind::Cone:
        break;
    }
    return solid.localRadius(s.position);
}

bool isCovered(const SkinSolid &solid, const SkinSample &sample)
{
    const double lift = liftDistance(solid, sample);
    const Eigen::Vector3d base = sample.position - lift * sample.normal;
    bool covered = false;
    solid.forEachNear(sample.position, [&](int other) {
        if (covered || other == sample.prim
            || solid.isFartherThan(other, sample.position, std::max(lift, 0.0)))
            return;
        // (The distance changes by at most the lift between the two points.)
        const double d = solid.primitiveDistance(other, sample.position);
        covered = d < -1e-12 * sample.spacing
                  || (d < lift && solid.primitiveDistance(other, base) < -1e-12 * sample.spacing);
    });
    return covered;
}

SkinSample primitiveSample(const SkinSolid &solid,
                           int prim,
                           const Eigen::Vector3d &target,
                           double resolution)
{
    SkinSample s;
    s.kind = solid.isCone(prim) ? SampleKind::Cone : SampleKind::Ball;
    s.prim = prim;
    s.spacing = spacingOn(solid, prim, target, resolution);
    moveOnPrimitive(solid, s, target);
    return s;
}

std::optional<SkinSample> hopOutOfSolid(const SkinSolid &solid,
                                        const SkinSample &start,
                                        const Eigen::Vector3d &p,
                                        double reach,
                                        double resolution)
{
    SkinSample out = start;
    for (int hop = 0; hop < 4; ++hop) {
        int cover = -1;
        const double d = solid.distance(out.position, &cover);
        if (cover < 0 || cover == out.prim || d >= -1e-6 * solid.primitiveRadius(cover)) {
            if ((out.position - p).norm() <= reach)
                return out;
            return std::nullopt;
        }
        out = primitiveSample(solid, cover, out.position, resolution);
    }
    return std::nullopt;
}

void moveOnPrimitive(const SkinSolid &solid, SkinSample &s, const Eigen::Vector3d &target)
{
    if (s.kind == SampleKind::Ball) {
        const Eigen::Vector3d v = target - solid.ball(s.prim).center;
        if (v.norm() > 0)
            s.dir = v.normalized();
    } else if (s.kind == SampleKind::Cone) {
        const auto [ia, ib] = solid.coneBalls(s.prim);
        const Eigen::Vector3d u = solid.coneAxis(s.prim);
        const Eigen::Vector3d v = target - solid.ball(ia).center;
        const Eigen::Vector3d radial = v - v.dot(u) * u;
        if (radial.norm() <= 0)
            return;
        s.dir = radial.normalized();
        // Nearest point on the generatrix through the new azimuth.
        const Eigen::Vector3d p0 = solid.conePoint(s.prim, 0, s.dir);
        const Eigen::Vector3d p1 = solid.conePoint(s.prim, 1, s.dir);
        const Eigen::Vector3d g = p1 - p0;
        s.t = std::clamp((target - p0).dot(g) / g.squaredNorm(), 0.0, 1.0);
        (void)ib;
    }
    placeSample(solid, s);
}

namespace {

// The lattice samples of one primitive, sorted by what they need next.
struct PrimitiveSamples
{
    std::vector<SkinSample> kept;    // uncovered and far from every other primitive
    std::vector<SkinSample> seam;    // uncovered, near another primitive: thinned below
    std::vector<SkinSample> creases; // on intersection curves: thinned below, first
};

// Lays the lattice on primitive `prim` (a Fibonacci lattice on a ball, staggered rings on a
// cone's side) and classifies every point of it. `f` is the spacing relative to the radius (the
// primitive's detail() included); `resolution` is the one asked of the whole surface.
void samplePrimitive(
    const SkinSolid &solid, int prim, double f, double resolution, PrimitiveSamples &out)
{
    std::vector<SkinSample> &kept = out.kept;
    std::vector<SkinSample> &seam = out.seam;
    std::vector<SkinSample> &creases = out.creases;

    struct Pending
    {
        SkinSample sample;
        int level;
    };
    std::vector<Pending> todo;
    std::vector<int> nearPrims;
    // Classifies a lattice point of primitive `own`: covered, near a seam, or free; spawns
    // crease points where a non-tangent primitive's surface passes close by, and finer lattice
    // points (up to kMaxRefinement halvings) where it meets a primitive sampled at under half its
    // spacing (see kRefineReach).
    const auto consider = [&](const SkinSample &s, int level) {
        const int own = s.prim;
        bool contested = level > 0;
        bool refine = false;
        nearPrims.clear();
        // (Beyond every reach below, a primitive changes nothing.)
        const double reach = std::max(2.5, kRefineReach) * s.spacing;
        solid.forEachNear(s.position, [&](int other) {
            if (other == own || solid.isFartherThan(other, s.position, reach))
                return;
            const double d = solid.primitiveDistance(other, s.position);
            if (solid.isSmoothNeighbour(own, other)) {
                contested = contested || d < 0.7 * s.spacing;
                return;
            }
            contested = contested || std::abs(d) < 2.5 * s.spacing;
            if (std::abs(d) < 0.5 * s.spacing)
                nearPrims.push_back(other);
            if (d < kRefineReach * s.spacing
                && spacingOn(solid, other, s.position, resolution) < 0.5 * s.spacing)
                refine = true;
        });
        for (int other : nearPrims) {
            Eigen::Vector3d q = s.position;
            if (!projectToCrease(solid, own, other, q, s.spacing))
                continue;
            const int cover = coverOf(solid, q, {own, other}, 1e-9 * s.spacing);
            if (cover < 0) {
                creases.push_back(creaseSample(solid, own, other, q, s.spacing));
                continue;
            }
            // The crease ends in a third primitive near here. Where the three surfaces meet (the
            // bottom of a pit between three cones, as in the jellyfish's bell web) goes in too, or
            // the mesh cuts across the pit: frames of the built-in creatures built from scratch
            // meeting the bounds 167 -> 175 of 197 (jellyfish 13 -> 22).
            if (solid.isSmoothNeighbour(own, cover) || solid.isSmoothNeighbour(other, cover)
                || !projectToCorner(solid, own, other, cover, q, s.spacing))
                continue;
            if (coverOf(solid, q, {own, other, cover}, 1e-9 * s.spacing) >= 0)
                continue;
            // Pivoting sizes its ball by the spacing: the finest of the three surfaces'.
            const double spacing = std::min({s.spacing,
                                             spacingOn(solid, other, q, resolution),
                                             spacingOn(solid, cover, q, resolution)});
            creases.push_back(cornerSample(solid, own, other, cover, q, spacing));
        }
        if (refine && level < kMaxRefinement) {
            // Seven children (a centre and a hexagon) at half the spacing, on the primitive.
            const Eigen::Vector3d t1 = perpendicular(s.normal);
            const Eigen::Vector3d t2 = s.normal.cross(t1);
            const double h = 0.5 * s.spacing;
            for (int k = 0; k < 7; ++k) {
                SkinSample child = s;
                child.spacing = h;
                // The lift balances the chord error, which goes as the spacing squared.
                child.lift = 0.25 * s.lift;
                const double phi = std::numbers::pi / 3 * k;
                const Eigen::Vector3d offset
                    = k == 6 ? Eigen::Vector3d::Zero()
                             : Eigen::Vector3d(h * (std::cos(phi) * t1 + std::sin(phi) * t2));
                moveOnPrimitive(solid, child, s.position + offset);
                todo.push_back({child, level + 1});
            }
        }
        if (isCovered(solid, s))
            return;
        SkinSample out = s;
        out.nearSeam = contested;
        (contested ? seam : kept).push_back(out);
    };
    const auto drain = [&](const SkinSample &s) {
        consider(s, 0);
        while (!todo.empty()) {
            const Pending p = todo.back();
            todo.pop_back();
            consider(p.sample, p.level);
        }
    };

    if (!solid.isCone(prim)) {
        // A Fibonacci lattice, about one point per sqrt(3)/2 s^2 of area.
        const int b = prim;
        const int ballPoints
            = std::max(12, int(std::ceil(4 * std::numbers::pi / (std::sqrt(3.0) / 2 * f * f))));
        const double golden = std::numbers::pi * (3 - std::sqrt(5.0));
        const double spacing = f * solid.alpha() * solid.ball(b).radius;
        // The lattice's actual spacing on the unit sphere, squared: its area per point is
        // sqrt(3)/2 s^2.
        const double ballLift
            = kBallLift * 4 * std::numbers::pi / (std::sqrt(3.0) / 2 * ballPoints);
        for (int k = 0; k < ballPoints; ++k) {
            const double z = 1 - (2 * k + 1.0) / ballPoints;
            const double rho = std::sqrt(std::max(0.0, 1 - z * z));
            const double phi = golden * k;
            SkinSample s;
            s.kind = SampleKind::Ball;
            s.prim = b;
            s.dir = Eigen::Vector3d(rho * std::cos(phi), rho * std::sin(phi), z);
            s.spacing = spacing;
            s.lift = ballLift;
            placeSample(solid, s);
            drain(s);
        }
        return;
    }
    // A cone's side: staggered rings. Spacing follows the local radius, and near a wide end it
    // is also kept fine enough for the chord error to stay small against the cone's small
    // radius.
    const auto [ia, ib] = solid.coneBalls(prim);
    const double ra = solid.alpha() * solid.ball(ia).radius;
    const double rb = solid.alpha() * solid.ball(ib).radius;
    const double rmin = std::min(ra, rb);
    const double detailed = resolution * solid.detail(prim);
    const Eigen::Vector3d u = solid.coneAxis(prim);
    const double d = (solid.ball(ib).center - solid.ball(ia).center).norm();
    const double sb = (ra - rb) / d;
    const double cb = std::sqrt(std::max(0.0, 1 - sb * sb));
    const double length = d * cb;
    const auto spacingAt
        = [&](double t) { return coneSpacing((1 - t) * ra + t * rb, rmin, detailed); };
    const Eigen::Vector3d e1 = perpendicular(u);
    const Eigen::Vector3d e2 = u.cross(e1);
    std::vector<double> rings{0.0};
    while (true) {
        const double t = rings.back();
        const double step = std::max(1e-4, std::sqrt(3.0) / 2 * spacingAt(t) / length);
        if (t + 1.5 * step >= 1) {
            rings.push_back(1.0);
            break;
        }
        rings.push_back(t + step);
    }
    for (size_t ring = 0; ring < rings.size(); ++ring) {
        const double t = rings[ring];
        const double spacing = spacingAt(t);
        const double circle = 2 * std::numbers::pi * cb * ((1 - t) * ra + t * rb);
        const int perRing = std::max(6, int(std::ceil(circle / spacing)));
        const double offset = (ring % 2) * 0.5;
        for (int k = 0; k < perRing; ++k) {
            const double phi = 2 * std::numbers::pi * (k + offset) / perRing;
            SkinSample s;
            s.kind = SampleKind::Cone;
            s.prim = prim;
            s.t = t;
            s.dir = std::cos(phi) * e1 + std::sin(phi) * e2;
            s.spacing = spacing;
            // The ring's chord, against the radius of its circle.
            const double chord = circle / perRing;
            const double ringRadius = cb * ((1 - t) * ra + t * rb);
            s.lift = kConeLift * chord * chord / (ringRadius * ringRadius) * cb;
            placeSample(solid, s);
            drain(s);
        }
    }
}

} // namespace

std::vector<SkinSample> sampleSurface(const SkinSolid &solid,
                                      double resolution,
                                      const std::atomic<bool> *cancel)
{
    resolution = std::clamp(resolution, 0.05, 20.0);
    const double f = kSpacingFactor / resolution;
    // Each primitive's lattice on its own (on all cores), gathered in primitive order so the
    // result does not depend on the threads.
    std::vector<PrimitiveSamples> perPrimitive(size_t(solid.primitiveCount()));
    parallelTasks(perPrimitive.size(), [&](std::size_t prim, int) {
        if (!isCancelled(cancel))
            samplePrimitive(
                solid, int(prim), f / solid.detail(int(prim)), resolution, perPrimitive[prim]);
    });
    if (isCancelled(cancel))
        return {};
    // The paper's second remedy: redraw (here: drop) a sample that lands too close to one
    // already accepted. Creases go first so the curves stay sampled, then finer samples first
    // so refined regions replace the coarse lattice there. The samples are large (112 bytes)
    // and copying them took a third of the sampling's time: the contested ones are handled by
    // pointer into the per-primitive lists, and only the result is copied.
    std::vector<const SkinSample *> creases, seam;
    size_t keptCount = 0;
    for (const PrimitiveSamples &p : perPrimitive) {
        keptCount += p.kept.size();
        for (const SkinSample &c : p.creases)
            creases.push_back(&c);
        for (const SkinSample &c : p.seam)
            seam.push_back(&c);
    }
    const size_t creaseCount = creases.size();
    const size_t contestedCount = creaseCount + seam.size();
    // The contested samples' positions in primitive order (creases, then seams), each one's
    // neighbours within 0.7 of its spacing (the most a drop below reaches), and the samples'
    // order of precedence: each list by spacing (a sort of pointers, as a sort of the samples
    // would order them). The neighbours are found while the lists are sorted.
    std::vector<Eigen::Vector3d> points(contestedCount);
    std::vector<double> reach(contestedCount);
    for (size_t u = 0; u < contestedCount; ++u) {
        const SkinSample *c = u < creaseCount ? creases[u] : seam[u - creaseCount];
        points[u] = c->position;
        reach[u] = 0.7 * c->spacing;
    }
    std::vector<const SkinSample *> contested(contestedCount);
    // rank[u]: the precedence of the sample at points[u].
    std::vector<std::uint32_t> rank(contestedCount);
    const auto sortByPrecedence = [&](const std::vector<const SkinSample *> &list, size_t offset) {
        std::vector<std::uint32_t> order(list.size());
        std::iota(order.begin(), order.end(), 0u);
        std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
            // Corners before the creases that end at them.
            const bool ca = list[a]->kind == SampleKind::Corner;
            const bool cb = list[b]->kind == SampleKind::Corner;
            return ca != cb ? ca : list[a]->spacing < list[b]->spacing;
        });
        for (size_t r = 0; r < order.size(); ++r) {
            contested[offset + r] = list[order[r]];
            rank[offset + order[r]] = std::uint32_t(offset + r);
        }
    };
    NeighbourLists neighbours;
    runSideBySide(
        [&] {
            sortByPrecedence(creases, 0);
            sortByPrecedence(seam, creaseCount);
        },
        [&] { neighbours = neighboursWithin(points, reach); });
    std::vector<std::uint32_t> at(contestedCount); // at[rank[u]] = u
    for (size_t u = 0; u < contestedCount; ++u)
        at[rank[u]] = std::uint32_t(u);
    // Which later (coarser) samples j each sample i would drop: within 0.6 * min(s_i, s_j)
    // = 0.6 * s_i, 0.7 between two crease samples. Independent, on all cores; the drops
    // themselves go in order below.
    std::vector<std::vector<std::uint32_t>> drops(contestedCount);
    parallelChunks(contestedCount, kConflictChunk, [&](size_t begin, size_t end, int) {
        for (size_t i = begin; i < end; ++i) {
            const std::uint32_t u = at[i];
            const Eigen::Vector3d &p = points[u];
            for (size_t k = neighbours.start[u]; k < neighbours.start[u + 1]; ++k) {
                const std::uint32_t v = std::uint32_t(neighbours.list[k]);
                const std::uint32_t j = rank[v];
                if (j <= i)
                    continue;
                const bool bothCrease = i < creaseCount && j < creaseCount;
                const double limit = (bothCrease ? 0.7 : 0.6)
                                     * std::min(contested[i]->spacing, contested[j]->spacing);
                const double dx = p.x() - points[v].x(), dy = p.y() - points[v].y(),
                             dz = p.z() - points[v].z();
                if (dx * dx + dy * dy + dz * dz < limit * limit)
                    drops[i].push_back(j);
            }
        }
    });
    std::vector<char> removed(contestedCount, 0);
    for (size_t i = 0; i < contestedCount; ++i)
        if (!removed[i])
            for (std::uint32_t j : drops[i])
                removed[j] = 1;
    std::vector<SkinSample> kept;
    kept.reserve(keptCount + contestedCount);
    for (const PrimitiveSamples &p : perPrimitive)
        kept.insert(kept.end(), p.kept.begin(), p.kept.end());
    for (size_t i = 0; i < contestedCount; ++i)
        if (!removed[i])
            kept.push_back(*contested[i]);
    return kept;
}

} // namespace nereid
