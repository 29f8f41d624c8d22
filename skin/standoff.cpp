#include "skin/standoff.h"

#include "skin/facegrid.h"
#include "skin/parallel.h"
#include "skin/pointindex.h"
#include "skin/trianglepoint.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <optional>

namespace nereid {

namespace {
// Points per thread.
constexpr std::size_t kChunk = 8192;
// Unused samples measured against the faces at a time (the octopus has 4, the built-in creatures
// up to 19; the random creatures of the property tests up to 138), and at most.
constexpr std::size_t kMostMissed = 64;
constexpr std::size_t kMostMissedAsked = 4 * kMostMissed;

// Where worstCreaseGap() asks, in spacings of the crease vertex: along the crease in steps of
// kWalkStep, at least kLeastWalk either way and on to the next crease vertex, at most kMostWalk
// (the crease points are sampled 0.7 spacings apart, but a mesh may keep fewer of them), and at
// each step across it on each primitive's surface. Asked only 0.2 and 0.4 along either way and
// across at the vertex and half way to the next crease point, it left gaps between sparse crease
// vertices unseen: meshes meeting every bound went 788 -> 794 of 800 with the walk (independent
// radii 1300-1699), 198 -> 199 of 200 (0-99), and 195 -> 197 of 197 (the built-in creatures'
// frames from scratch); the larger creatures lost, 38 -> 36 of 40 at 30 balls and 12 -> 9 of 15
// at 60 (their mends end on other meshes).
constexpr double kWalkStep = 0.2;
constexpr double kLeastWalk = 0.4;
constexpr double kMostWalk = 3;
// Across the crease: from kAcrossFirst of the pace (the spacing the thinner primitive's radius
// asks for, where finer than the vertex's), doubling, to kAcrossFarthest of the spacing; 0.2 and
// 0.4 spacings where the two are one. On a cone the spacing follows the cone's radius where it is
// sampled, and the bound its smaller radius: across the crease of a flaring cone (0.27 -> 0.71)
// the mesh stood off by 0.067 local radii unseen (independent radii 1649).
constexpr double kAcrossFirst = 0.2;
constexpr double kAcrossFarthest = 0.4;
// Where a step of the walk finds the mesh at least this share of the worst so far (or of the
// bound) off the crease, or the step before did, the point half way between the two is asked
// too, as a gap can peak between steps: independent radii 233 missed by 0.060 local radii beside
// a flaring cone's crease (0.19 -> 1.60), unseen by the build.
constexpr double kNearEnough = 0.6;
// Crease vertices per part of CreaseGapMeasure.
constexpr std::size_t kCreasePart = 128;
// Newton steps that bring a point across the crease onto its primitive's surface.
constexpr int kOntoSurfaceSteps = 2;
// Bisection steps that find where a crease walk meets a third primitive.
constexpr int kCornerSteps = 8;

// worstFlaringConeGap(): the cones it asks (larger radius over smaller), and its lattice on each,
// along the axis and round it.
constexpr double kFlaringRatio = 2;
constexpr int kFlaringAlong = 8;
constexpr int kFlaringRound = 24;
// ...and rings near its ends, at these shares of its length (those near the narrow end fall to
// the width test): where the wide end meets its big ball, the bound is still the small radius's
// while the ball's coarser faces reach onto the cone. Creature 1596 of the independent radii
// missed by 0.054 local radii beside its big ball, between the lattice's last ring (1/16 of the
// cone from the end) and the ball, where no measure looked; seen, a later pass meets the bound.
constexpr std::array<double, 6> kFlaringEnds{0.005, 0.02, 0.04, 0.96, 0.98, 0.995};

// The solid -> mesh side at q, a point of the solid's surface `distance` from the mesh, with local
// radius `radius`: that distance in local radii raises `worst`; past off's bound, q goes into
// `off`. Returns it.
double noteGap(
    const Eigen::Vector3d &q, double distance, double radius, double &worst, OffBound *off)
{
    const double e = radius > 0 ? distance / radius : std::numeric_limits<double>::infinity();
    worst = std::max(worst, e);
    if (off && e > off->bound)
        off->points.push_back(q);
    return e;
}

// noteGap() for q with outward normal n, against the nearest face facing its way.
void measureAgainstFaces(FaceGrid &grid,
                         const Eigen::Vector3d &q,
                         const Eigen::Vector3d &n,
                         double radius,
                         double &worst,
                         OffBound *off)
{
    double distance = 0;
    if (grid.nearestFace(q, n, &distance) >= 0)
        noteGap(q, distance, radius, worst, off);
}

// The points the faces use, in order (a collapsed vertex stays in `points`, used by none).
std::vector<Eigen::Vector3d> pointsInUse(const std::vector<Eigen::Vector3d> &points,
                                         const std::vector<SkinFace> &faces,
                                         std::size_t room = 0)
{
    std::vector<char> used(points.size(), 0);
    for (const SkinFace &f : faces)
        for (int v : f)
            used[size_t(v)] = 1;
    std::vector<Eigen::Vector3d> out;
    out.reserve(points.size() + room);
    for (std::size_t v = 0; v < points.size(); ++v)
        if (used[v])
            out.push_back(points[v]);
    return out;
}

} // namespace

double worstStandOff(const SkinSolid &solid,
                     const std::vector<Eigen::Vector3d> &points,
                     const std::vector<SkinFace> &faces,
                     OffBound *off)
{
    // The vertices the faces use, then the faces' centres.
    std::vector<Eigen::Vector3d> asked = pointsInUse(points, faces, faces.size());
    for (const SkinFace &f : faces)
        asked.push_back((points[size_t(f[0])] + points[size_t(f[1])] + points[size_t(f[2])]) / 3);
    const auto threadCount = static_cast<std::size_t>(skinThreads());
    std::vector<double> worst(threadCount, 0.0);
    std::vector<std::vector<Eigen::Vector3d>> beyond(threadCount);
    parallelChunks(asked.size(), kChunk, [&](std::size_t begin, std::size_t end, int chunk) {
        double w = 0;
        for (std::size_t i = begin; i < end; ++i) {
            double radius = 0;
            const double d = std::abs(solid.distance(asked[i], &radius));
            const double e = radius > 0 ? d / radius : std::numeric_limits<double>::infinity();
            w = std::max(w, e);
            if (off && e > off->bound)
                beyond[size_t(chunk)].push_back(asked[i]);
        }
        worst[size_t(chunk)] = w;
    });
    if (off)
        for (const auto &chunkPoints : beyond)
            off->points.insert(off->points.end(), chunkPoints.begin(), chunkPoints.end());
    return *std::max_element(worst.begin(), worst.end());
}

double worstMissedSample(const SkinSolid &solid,
                         std::vector<SkinSample> missed,
                         const std::vector<Eigen::Vector3d> &points,
                         const std::vector<SkinFace> &faces,
                         OffBound *off)
{
    // The samples still on the solid's surface at this alpha.
    std::erase_if(missed, [&](SkinSample &s) {
        if (!placeSample(solid, s))
            return true;
        if (s.kind == SampleKind::Ball || s.kind == SampleKind::Cone)
            return isCovered(solid, s);
        return solid.distance(s.position) < -1e-9 * s.spacing; // a crease point a third covers
    });
    if (missed.empty() || faces.empty())
        return 0;
    struct Asked
    {
        Eigen::Vector3d position;
        double radius;     // the local radius there
        double nearest2;   // squared distance to the nearest point of a face found so far
        double upperBound; // nearest2's root in local radii
    };
    std::vector<Asked> asked;
    asked.reserve(missed.size());
    for (const SkinSample &s : missed)
        asked.push_back({s.position,
                         sampleRadius(solid, s),
                         std::numeric_limits<double>::infinity(),
                         std::numeric_limits<double>::infinity()});
    // Many: the time below goes as samples times faces, so they are asked furthest first by how
    // far their nearest vertex is (a bound on the distance to the mesh), a batch at a time, until
    // none left can be further than the worst so far or, collecting, than the bound. Taking a
    // fixed share of them instead missed the worst in a cluster the detail pass sampled where
    // pivoting passed over them all (creature 1306 of the independent radii: 86 missed, the
    // worst at 0.19 local radii taken for 0.09).
    if (asked.size() > kMostMissed) {
        const std::vector<Eigen::Vector3d> corners = pointsInUse(points, faces);
        const PointIndex index(corners);
        for (Asked &a : asked) {
            std::uint32_t nearest[1];
            double d2[1];
            if (index.nearest(a.position, 1, nearest, d2) == 1) {
                a.nearest2 = d2[0];
                a.upperBound = a.radius > 0 ? std::sqrt(d2[0]) / a.radius
                                            : std::numeric_limits<double>::infinity();
            }
        }
        std::sort(asked.begin(), asked.end(), [](const Asked &a, const Asked &b) {
            return a.upperBound > b.upperBound;
        });
    }
    double worst = 0;
    for (std::size_t begin = 0; begin < asked.size() && begin < kMostMissedAsked;
         begin += kMostMissed) {
        const double enough = off ? std::min(worst, off->bound) : worst;
        if (asked[begin].upperBound <= enough)
            break;
        const std::size_t end = std::min(asked.size(), begin + kMostMissed);
        // One pass over the faces, each against every sample for which its box may hold a
        // nearer point than the nearest so far.
        for (const SkinFace &t : faces) {
            const Eigen::Vector3d &a = points[size_t(t[0])], &b = points[size_t(t[1])],
                                  &c = points[size_t(t[2])];
            const Eigen::AlignedBox3d box(a.cwiseMin(b).cwiseMin(c), a.cwiseMax(b).cwiseMax(c));
            for (std::size_t i = begin; i < end; ++i) {
                const Eigen::Vector3d &p = asked[i].position;
                if (box.squaredExteriorDistance(p) < asked[i].nearest2)
                    asked[i].nearest2 = std::min(asked[i].nearest2,
                                                 (nearestOnTriangle(p, a, b, c) - p).squaredNorm());
            }
        }
        for (std::size_t i = begin; i < end; ++i) {
            const double e = asked[i].radius > 0 ? std::sqrt(asked[i].nearest2) / asked[i].radius
                                                 : std::numeric_limits<double>::infinity();
            worst = std::max(worst, e);
            if (off && e > off->bound)
                off->points.push_back(asked[i].position);
        }
    }
    return worst;
}

double worstCreaseGap(const SkinSolid &solid,
                      const std::vector<SkinSample> &samples,
                      const std::vector<Eigen::Vector3d> &points,
                      const std::vector<SkinFace> &faces,
                      double floor,
                      OffBound *off,
                      std::optional<FaceGrid> *grid)
{
    CreaseGapMeasure measure(solid, samples, points, faces, grid);
    double worst = floor;
    for (std::size_t part = 0; part < measure.partCount(); ++part)
        worst = measure.measure(part, worst, off);
    return worst;
}

CreaseGapMeasure::CreaseGapMeasure(const SkinSolid &solid,
                                   const std::vector<SkinSample> &samples,
                                   const std::vector<Eigen::Vector3d> &points,
                                   const std::vector<SkinFace> &faces,
                                   std::optional<FaceGrid> *grid)
    : m_solid(solid)
    , m_samples(samples)
    , m_points(points)
    , m_faces(faces)
    , m_grid(grid ? *grid : m_ownGrid)
    , m_fans(vertexFaces(points.size(), faces))
{
    for (std::size_t v = 0; v < points.size() && v < samples.size(); ++v) {
        const SkinSample &s = samples[v];
        if (m_fans.start[v] != m_fans.start[v + 1] && s.kind == SampleKind::Crease)
            m_creaseVertices.emplace_back(
                (std::uint64_t(std::uint32_t(std::min(s.prim, s.prim2))) << 32)
                    | std::uint32_t(std::max(s.prim, s.prim2)),
                std::uint32_t(v));
    }
    std::sort(m_creaseVertices.begin(), m_creaseVertices.end());
}

std::size_t CreaseGapMeasure::partCount() const
{
    return (m_creaseVertices.size() + kCreasePart - 1) / kCreasePart;
}

bool CreaseGapMeasure::nearestFace(const Eigen::Vector3d &q,
                                   const Eigen::Vector3d &n,
                                   double *distance)
{
    const std::lock_guard<std::mutex> lock(m_gridLock);
    if (!m_grid)
        m_grid.emplace(m_points, m_faces, FaceGrid::typicalCell(m_points, m_faces));
    return m_grid->nearestFace(q, n, distance) >= 0;
}

double CreaseGapMeasure::measure(std::size_t part, double floor, OffBound *off)
{
    const SkinSolid &solid = m_solid;
    const std::vector<Eigen::Vector3d> &points = m_points;
    double worst = floor;
    const auto begin = m_creaseVertices.begin() + long(part * kCreasePart);
    const auto end = m_creaseVertices.begin()
                     + long(std::min(m_creaseVertices.size(), (part + 1) * kCreasePart));
    std::vector<std::uint32_t> others; // the crease vertices near v's walk
    for (auto it = begin; it != end; ++it) {
        const std::size_t v = it->second;
        const SkinSample &s = m_samples[v];
        const auto sameCrease
            = std::equal_range(m_creaseVertices.begin(),
                               m_creaseVertices.end(),
                               std::pair<std::uint64_t, std::uint32_t>{it->first, 0},
                               [](const auto &x, const auto &y) { return x.first < y.first; });
        // Is q nearer another crease vertex of these primitives than v? Of those, only the ones
        // within twice the walk of v can be: q is within the walk of v.
        const double within = 2 * kMostWalk * s.spacing;
        others.clear();
        for (auto other = sameCrease.first; other != sameCrease.second; ++other)
            if (other->second != v
                && (points[other->second] - points[v]).squaredNorm() < within * within)
                others.push_back(other->second);
        const auto nearerAnother = [&](const Eigen::Vector3d &q) {
            const double own = (q - points[v]).squaredNorm();
            return std::any_of(others.begin(), others.end(), [&](std::uint32_t other) {
                return (q - points[other]).squaredNorm() < own;
            });
        };
        const Eigen::Vector3d &p = points[v];
        const int prims[2] = {s.prim, s.prim2};
        // The local radius beside the crease is at least the smaller primitive's.
        const double least
            = std::min(solid.primitiveRadius(prims[0]), solid.primitiveRadius(prims[1]));
        const double pace = std::min(s.spacing, kSpacingFactor * least);
        const auto isCovered
            = [&](const Eigen::Vector3d &x) { return solid.distance(x) < -1e-9 * s.spacing; };
        // The two primitives' outward normals at x.
        const auto normalsAt = [&](const Eigen::Vector3d &x, Eigen::Vector3d(&n)[2]) {
            for (int k = 0; k < 2; ++k)
                solid.primitiveDistance(prims[k], x, &n[k]);
        };
        // Collecting, every point beyond the bound is wanted, not only the worst.
        const auto enough = [&] { return off ? std::min(worst, off->bound) : worst; };
        // The mesh's distance from q, a point of the solid's surface with outward normal n, in
        // `radius` (the local radius at q where 0), unless another primitive covers q (then 0).
        // The faces of v first: a point they pass within enough() of cannot make the worst
        // worse, and their distance (in `least`) is returned.
        const auto ask = [&](const Eigen::Vector3d &q, const Eigen::Vector3d &n, double radius) {
            const double within = enough() * least;
            for (std::uint32_t k = m_fans.start[v]; k < m_fans.start[v + 1]; ++k) {
                const SkinFace &t = m_faces[m_fans.faces[k]];
                const Eigen::Vector3d &a = points[size_t(t[0])], &b = points[size_t(t[1])],
                                      &c = points[size_t(t[2])];
                const double d2 = (nearestOnTriangle(q, a, b, c) - q).squaredNorm();
                if (d2 <= within * within)
                    return std::sqrt(d2) / least;
            }
            double local = 0;
            if (solid.distance(q, &local) < -1e-9 * s.spacing)
                return 0.0;
            double distance = 0;
            if (!nearestFace(q, n, &distance))
                return 0.0;
            return noteGap(q, distance, radius > 0 ? radius : local, worst, off);
        };
        // At x on the crease (the two primitives' outward normals there in n): across it on
        // each primitive's surface, away from the other primitive (out of it).
        const auto askAcross = [&](const Eigen::Vector3d &x, const Eigen::Vector3d(&n)[2]) {
            for (int k = 0; k < 2; ++k) {
                const Eigen::Vector3d &own = n[k], &other = n[1 - k];
                const Eigen::Vector3d away = (other - other.dot(own) * own).normalized();
                const double farthest = kAcrossFarthest * s.spacing;
                for (double step = kAcrossFirst * pace;; step = std::min(2 * step, farthest)) {
                    Eigen::Vector3d q = x + step * away;
                    Eigen::Vector3d normal = own;
                    for (int i = 0; i < kOntoSurfaceSteps; ++i)
                        q -= solid.primitiveDistance(prims[k], q, &normal) * normal;
                    ask(q, normal, 0);
                    if (step >= farthest)
                        break;
                }
            }
        };
        // Between `open`, a point of the crease, and `covered`, one that another primitive covers:
        // the corner where the three meet, the bottom of a pit (random creature 1379 at its
        // second pose: 0.060 local radii there, unseen by the build, which then met the bound on
        // the next pass).
        const auto askCorner = [&](Eigen::Vector3d open, Eigen::Vector3d covered) {
            for (int i = 0; i < kCornerSteps; ++i) {
                Eigen::Vector3d middle = (open + covered) / 2;
                if (!projectToCrease(solid, prims[0], prims[1], middle, s.spacing))
                    break;
                (isCovered(middle) ? covered : open) = middle;
            }
            Eigen::Vector3d n[2];
            normalsAt(open, n);
            ask(open, (n[0] + n[1]).normalized(), least);
            askAcross(open, n);
        };
        Eigen::Vector3d normal[2];
        normalsAt(p, normal);
        const Eigen::Vector3d along = normal[0].cross(normal[1]); // the crease's direction
        if (along.norm() < 1e-6)
            continue; // the two surfaces are tangent here: no valley
        askAcross(p, normal);
        // Along the crease either way, in steps, until the point is nearer another crease
        // vertex of the same two primitives (whose walk goes on from there), another primitive
        // covers it, or the walk has gone kMostWalk spacings.
        for (const double sign : {-1.0, 1.0}) {
            Eigen::Vector3d q = p, direction = sign * along.normalized();
            double gapAtQ = 0;
            for (int step = 1; step * kWalkStep <= kMostWalk; ++step) {
                Eigen::Vector3d next = q + kWalkStep * s.spacing * direction;
                if (!projectToCrease(solid, prims[0], prims[1], next, s.spacing)
                    || (step * kWalkStep > kLeastWalk && nearerAnother(next)))
                    break;
                Eigen::Vector3d n[2];
                normalsAt(next, n);
                const Eigen::Vector3d onward = n[0].cross(n[1]);
                if (onward.norm() < 1e-6)
                    break;
                if (isCovered(next)) {
                    askCorner(q, next);
                    break;
                }
                const double gap = ask(next, (n[0] + n[1]).normalized(), least);
                askAcross(next, n);
                if (std::max(gapAtQ, gap) >= kNearEnough * enough()) {
                    // A gap peaks between crease vertices, and may between two steps.
                    Eigen::Vector3d middle = (q + next) / 2;
                    if (projectToCrease(solid, prims[0], prims[1], middle, s.spacing)
                        && !isCovered(middle)) {
                        Eigen::Vector3d m[2];
                        normalsAt(middle, m);
                        ask(middle, (m[0] + m[1]).normalized(), least);
                    }
                }
                gapAtQ = gap;
                direction = onward.dot(direction) >= 0 ? onward.normalized()
                                                       : Eigen::Vector3d(-onward.normalized());
                q = next;
            }
        }
    }
    return worst;
}

double worstFlaringConeGap(const SkinSolid &solid,
                           const std::vector<Eigen::Vector3d> &points,
                           const std::vector<SkinFace> &faces,
                           double floor,
                           OffBound *off,
                           std::optional<FaceGrid> *sharedGrid)
{
    std::optional<FaceGrid> ownGrid; // built at the first flaring cone
    std::optional<FaceGrid> &grid = sharedGrid ? *sharedGrid : ownGrid;
    double worst = floor;
    if (faces.empty())
        return worst;
    for (int prim = solid.ballCount(); prim < solid.primitiveCount(); ++prim) {
        const auto [a, b] = solid.coneBalls(prim);
        const double ra = solid.ball(a).radius, rb = solid.ball(b).radius;
        if (std::max(ra, rb) < kFlaringRatio * std::min(ra, rb))
            continue;
        if (!grid)
            grid.emplace(points, faces, FaceGrid::typicalCell(points, faces));
        const Eigen::Vector3d u = solid.coneAxis(prim);
        const Eigen::Vector3d e1 = perpendicular(u);
        const Eigen::Vector3d e2 = u.cross(e1);
        for (int i = 0; i < kFlaringAlong + int(kFlaringEnds.size()); ++i) {
            const double t = i < kFlaringAlong ? (i + 0.5) / kFlaringAlong
                                               : kFlaringEnds[size_t(i - kFlaringAlong)];
            // Only where the cone is wide against its local radius.
            if ((1 - t) * ra + t * rb < kFlaringRatio * std::min(ra, rb))
                continue;
            for (int k = 0; k < kFlaringRound; ++k) {
                const double phi = 2 * std::numbers::pi * (k + 0.5 * (i % 2)) / kFlaringRound;
                Eigen::Vector3d n;
                const Eigen::Vector3d q
                    = solid.conePoint(prim, t, std::cos(phi) * e1 + std::sin(phi) * e2, &n);
                bool covered = false;
                solid.forEachNear(q, [&](int other) {
                    if (other != prim && !covered && !solid.isFartherThan(other, q, 0)
                        && solid.primitiveDistance(other, q) < 0)
                        covered = true;
                });
                if (!covered)
                    measureAgainstFaces(*grid, q, n, solid.localRadius(q), worst, off);
            }
        }
    }
    return worst;
}

} // namespace nereid
