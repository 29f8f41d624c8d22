#include "skin/meshrefine.h"

#include "skin/facegrid.h"
#include "skin/meshchecks.h"
#include "skin/parallel.h"
#include "skin/pointindex.h"
#include "skin/triangleangle.h"
#include "skin/trianglepoint.h"
#include "skin/vertexedgemap.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <optional>

namespace nereid {

namespace {

using Vec = Eigen::Vector3d;

// An edge is split when longer than this many times its endpoints' smaller spacing...
constexpr double kMaxEdge = 1.9;
// ...or when its faces stand off the solid by more than this fraction of the local radius
// (the property tests allow 0.05) at resolution 1; the chord error grows as the spacing squared,
// so a coarser resolution allows more...
constexpr double kMaxDeviation = 0.02;
// ...unless it is already shorter than this many spacings (nothing more to gain there).
constexpr double kMinEdge = 0.25;
// A split may not make a triangle thinner than this (the property tests want at least 5 degrees).
constexpr double kMinAngle = 8 * std::numbers::pi / 180;
// A star (insertStar()) may go down to this: it is the last way in for a point that no split
// took, and at 8 degrees it was refused where three or more surfaces meet in a pit (the frames
// of the built-in creatures built from scratch that meet the bounds: 152 at 8 degrees, 154 at 7,
// 157 at 6).
constexpr double kStarAngle = 6 * std::numbers::pi / 180;
// Triangles with a smallest angle under this are offered a flip of their longest edge.
constexpr double kFlipAngle = 25 * std::numbers::pi / 180;
// A split point this close to an end of its edge (as a fraction of the edge) moves that end
// there instead: a split would leave a sliver.
constexpr double kMoveFraction = 0.25;
// New faces may meet a neighbour at a dihedral angle up to about 154 degrees (normals' dot):
// the mesh must fold that sharply to follow a narrow valley into a pit. Meshes meeting the
// bounds, with the corner samples in: of the property tests' random creatures (357), creatures
// 200-299 (174) and 300-1299 (1 792), and the built-in creatures' frames built from scratch (197):
// at -0.8, 348, 162, 1 707 and 175; at -0.85, 351, 166, 1 714 and 179; at -0.9, 349, 167, 1 715
// and 179; at -0.95, 352, 166, 1 711 and 182; with no limit, 346, 164, 1 717 and 158 (the
// manta's folds run away).
constexpr double kMostFolded = -0.9;
// A point goes into a face (rather than onto its nearest edge) when each barycentric
// coordinate is above this.
constexpr double kInsideFraction = 0.15;
// Faces per task when every face's deviation is measured up front.
constexpr std::size_t kDeviationChunk = 4096;
// A sample pivoting passed over goes into a face around one of its nearest used vertices...
constexpr std::size_t kMissedNeighbours = 6;
// ...found through a kd-tree of the used vertices when more than this many were passed over.
constexpr std::size_t kMissedForIndex = 64;
// A move meant to bring a vertex's faces closer to the solid must cut their deviation by at
// least this factor: each move queues its faces again, and moves that gain next to nothing
// crept on towards their limit by the thousand (over a second on one creature).
constexpr double kCloserFactor = 0.98;
// Rounds of splitting, moving and flipping.
constexpr int kRounds = 4;
// Passes that even out the patches still off the solid after the rounds (moving their corners
// towards their neighbours' centres, then splitting again).
constexpr int kEvenPasses = 3;
// Triangles still thinner than this afterwards get their corners relaxed (the property tests
// want at least 5 degrees)...
constexpr double kSliverAngle = 6 * std::numbers::pi / 180;
// ...for at most this many passes.
constexpr int kSliverPasses = 3;

// Sorts v and drops its repeats.
void sortUnique(std::vector<int> &v)
{
    std::sort(v.begin(), v.end());
    v.erase(std::unique(v.begin(), v.end()), v.end());
}

class Refiner
{
public:
    Refiner(const SkinSolid &solid,
            std::vector<SkinSample> &samples,
            std::vector<Vec> &points,
            std::vector<SkinFace> &faces,
            double resolution,
            bool pointInLongFaces)
        : m_solid(solid)
        , m_s(samples)
        , m_p(points)
        , m_f(faces)
        , m_resolution(resolution)
        , m_maxDeviation(kMaxDeviation / std::min(1.0, resolution * resolution))
        , m_pointInLongFaces(pointInLongFaces)
        , m_edges(points.size())
    {
        m_vertexFace.assign(points.size(), -1);
        m_faceCount.assign(points.size(), 0);
        // Three independent jobs that only read the mesh, side by side on all cores: the face
        // grid, the edge and vertex links, and every face's deviation (a pure function of the
        // geometry; a face changed later has its entry forgotten). One after the other they
        // took a third of the refinement's time on the octopus.
        m_faceDeviation.resize(faces.size());
        m_straddleDeviation.resize(faces.size());
        const size_t chunks = (faces.size() + kDeviationChunk - 1) / kDeviationChunk;
        parallelTasks(2 + chunks, [&](size_t task, int) {
            if (task == 0) {
                m_grid.emplace(points, faces, FaceGrid::typicalCell(points, faces));
            } else if (task == 1) {
                for (size_t i = 0; i < faces.size(); ++i)
                    link(int(i));
            } else {
                const size_t begin = (task - 2) * kDeviationChunk;
                for (size_t f = begin; f < std::min(faces.size(), begin + kDeviationChunk); ++f) {
                    m_faceDeviation[f] = float(deviation(centre(m_f[f])));
                    m_straddleDeviation[f] = float(straddleDeviation(m_f[f]));
                }
            }
        });
    }

    // `settled`: per face, whether the first split round may pass over it (see refineMesh()).
    void run(const std::atomic<bool> *cancel, const std::vector<char> *settled)
    {
        m_changed.clear();
        insertMissedSamples();
        // A settled face the inserted samples changed is one no longer.
        std::vector<char> stillSettled;
        if (settled) {
            stillSettled = *settled;
            for (int f : m_changed)
                if (size_t(f) < stillSettled.size())
                    stillSettled[size_t(f)] = 0;
        }
        // Bounded: refinement never more than doubles the mesh.
        const size_t budget = m_f.size();
        // The faces the inserted samples made or changed (their deviations forgotten).
        m_faceDeviation.resize(m_f.size(), -1);
        for (size_t f = 0; f < m_f.size(); ++f)
            faceDeviation(int(f));
        // The first round looks at every face, later ones at the faces the last one changed.
        std::vector<int> work(m_f.size());
        for (size_t i = 0; i < work.size(); ++i)
            work[i] = int(i);
        for (int round = 0; round < kRounds; ++round) {
            const RefineStats before = stats;
            m_changed.clear();
            std::vector<int> looked = round == 0 ? std::vector<int>{} : work;
            if (round == 0) {
                markQuietFaces();
                for (size_t f = 0; f < std::min(stillSettled.size(), m_quiet.size()); ++f)
                    m_quiet[f] = m_quiet[f] || stillSettled[f];
            }
            splitPass(std::move(work), budget, cancel);
            m_quiet = {};
            if (cancel && cancel->load(std::memory_order_relaxed))
                return;
            if (round == 0) {
                flipPass();
            } else {
                // The faces looked at and those the splits made.
                looked.insert(looked.end(), m_changed.begin(), m_changed.end());
                flipAround(looked);
            }
            if (stats.splits == before.splits && stats.moves == before.moves
                && stats.flips == before.flips)
                break;
            sortUnique(m_changed);
            work = m_changed;
        }
        evenOutCoarsePatches(cancel);
        relaxSlivers();
    }

    RefineStats stats;

private:
    double deviation(const Vec &x) const
    {
        double r = 0;
        const double d = m_solid.distance(x, &r);
        return r > 0 ? std::abs(d) / r : 0;
    }
    // Do samples a and b lie on one smooth piece of the surface (one primitive, or a ball and
    // a cone tangent to it)? Then the edge between them is a chord, not a bridge over a crease.
    bool onOneSurface(int a, int b) const
    {
        const SkinSample &sa = m_s[size_t(a)], &sb = m_s[size_t(b)];
        if (sa.kind == SampleKind::Crease || sb.kind == SampleKind::Crease
            || sa.kind == SampleKind::Corner || sb.kind == SampleKind::Corner)
            return false;
        return sa.prim == sb.prim || m_solid.isSmoothNeighbour(sa.prim, sb.prim);
    }

    // Deviation of face f's centre, cached until the face changes.
    double faceDeviation(int f)
    {
        if (m_faceDeviation.size() < m_f.size())
            m_faceDeviation.resize(m_f.size(), -1);
        float &cached = m_faceDeviation[size_t(f)];
        if (cached < 0)
            cached = float(deviation(centre(m_f[size_t(f)])));
        return cached;
    }
    // Smallest angle of face f, cached until the face changes.
    double faceAngle(int f)
    {
        if (m_faceAngle.size() < m_f.size())
            m_faceAngle.resize(m_f.size() * 2, -1);
        double &cached = m_faceAngle[size_t(f)];
        if (cached < 0)
            cached = thinnest(m_f[size_t(f)]);
        return cached;
    }
    // Called for every face an operation changed or made.
    void forgetDeviation(const std::vector<int> &faces)
    {
        m_changed.insert(m_changed.end(), faces.begin(), faces.end());
        // A face is quiet no longer once it or a face across its edges changed.
        const auto unquiet = [&](int f) {
            if (f >= 0 && size_t(f) < m_quiet.size())
                m_quiet[size_t(f)] = 0;
        };
        if (!m_quiet.empty())
            for (int f : faces) {
                unquiet(f);
                const SkinFace &t = m_f[size_t(f)];
                for (int k = 0; k < 3; ++k)
                    unquiet(faceOf(t[size_t((k + 1) % 3)], t[size_t(k)]));
            }
        for (int f : faces) {
            if (size_t(f) < m_faceDeviation.size())
                m_faceDeviation[size_t(f)] = -1;
            if (size_t(f) < m_straddleDeviation.size())
                m_straddleDeviation[size_t(f)] = -1;
            if (size_t(f) < m_faceAngle.size())
                m_faceAngle[size_t(f)] = -1;
        }
    }

    Vec centre(const SkinFace &t) const
    {
        return (m_p[size_t(t[0])] + m_p[size_t(t[1])] + m_p[size_t(t[2])]) / 3;
    }
    double thinnest(const SkinFace &t) const
    {
        return smallestAngle(m_p[size_t(t[0])], m_p[size_t(t[1])], m_p[size_t(t[2])]);
    }
    double thinnestCosine(const SkinFace &t) const
    {
        return smallestAngleCosine(m_p[size_t(t[0])], m_p[size_t(t[1])], m_p[size_t(t[2])]);
    }
    double spacingOf(int a, int b) const
    {
        return std::min(m_s[size_t(a)].spacing, m_s[size_t(b)].spacing);
    }

    // Splits faces that stand off the solid or have an edge long for its spacing: at the edge
    // whose midpoint stands off most (or the longest), with the new point on the solid; where
    // that point lies near an end of the edge, the end moves there instead.
    void splitPass(std::vector<int> work, size_t budget, const std::atomic<bool> *cancel)
    {
        std::vector<int> touched;
        while (!work.empty() && size_t(stats.splits) < budget) {
            if ((work.size() & 255) == 0 && cancel && cancel->load(std::memory_order_relaxed))
                return;
            const int f = work.back();
            work.pop_back();
            if (size_t(f) < m_quiet.size() && m_quiet[size_t(f)])
                continue;
            const SkinFace t = m_f[size_t(f)];
            double longest = 0;
            bool tooLong = false;
            int worst = edgeToSplit(t, &longest, &tooLong);
            if (worst < 0)
                continue;
            touched.clear();
            if (!tooLong) {
                if (faceDeviation(f) <= m_maxDeviation) {
                    // On the solid, but maybe a crease or a corner of creases runs by under
                    // the mesh, or a face across one stands off away from its centre.
                    SkinSample crease;
                    int nearest = -1;
                    if (creaseOffMesh(t, &crease, &nearest)
                        && insertPoint(nearest, crease, touched))
                        work.insert(work.end(), touched.begin(), touched.end());
                    else if (straddlerOffSolid(f, &crease) && insertPoint(f, crease, touched))
                        work.insert(work.end(), touched.begin(), touched.end());
                    continue;
                }
                // Off the solid: the edge whose midpoint stands off most.
                double most = -1;
                for (int k = 0; k < 3; ++k) {
                    const int a = t[size_t(k)], b = t[size_t((k + 1) % 3)];
                    const double len = (m_p[size_t(a)] - m_p[size_t(b)]).norm();
                    const double dev = deviation(0.5 * (m_p[size_t(a)] + m_p[size_t(b)]));
                    if (len >= kMinEdge * spacingOf(a, b) && dev > most) {
                        most = dev;
                        worst = k;
                    }
                }
            }
            bool done = refineEdge(
                t[size_t(worst)], t[size_t((worst + 1) % 3)], touched, nullptr, tooLong);
            // Failing that, a face off the solid gets the solid's point nearest its centre
            // (where it bridges a patch of a primitive none of its corners lies on), and so,
            // where asked, does a face too long for its spacing.
            SkinSample inner;
            if (!done && (!tooLong || m_pointInLongFaces)
                && sampleNear(m_solid, centre(t), 0.5 * longest, m_resolution, &inner))
                done = insertPoint(f, inner, touched);
            if (done)
                work.insert(work.end(), touched.begin(), touched.end());
        }
    }

    // The edge of t a split would take (k for the edge from corner k): the longest of those not
    // too short for their spacing, -1 if none is; `longest` is its length, `tooLong` whether it
    // is too long for its spacing.
    int edgeToSplit(const SkinFace &t, double *longest, bool *tooLong) const
    {
        int worst = -1;
        *longest = 0;
        *tooLong = false;
        for (int k = 0; k < 3; ++k) {
            const int a = t[size_t(k)], b = t[size_t((k + 1) % 3)];
            const double len = (m_p[size_t(a)] - m_p[size_t(b)]).norm();
            const double spacing = spacingOf(a, b);
            if (len < kMinEdge * spacing || len <= *longest)
                continue;
            *longest = len;
            worst = k;
            *tooLong = len > kMaxEdge * spacing;
        }
        return worst;
    }

    // Would the split pass pass over face f at once, as the mesh stands: no edge to split, or
    // on the solid, with no crease point off the mesh beside it (as far as f and the faces
    // across its edges tell: one that needs the face grid to say counts as not quiet) and not
    // straddling a crease (as the caches tell)? Reads only those faces and the filled caches,
    // so it may run on several threads.
    bool isQuiet(int f)
    {
        const SkinFace &t = m_f[size_t(f)];
        double longest = 0;
        bool tooLong = false;
        if (edgeToSplit(t, &longest, &tooLong) < 0)
            return true;
        const float deviation = m_faceDeviation[size_t(f)];
        const float straddle = m_straddleDeviation[size_t(f)];
        if (tooLong || !(deviation >= 0 && deviation <= m_maxDeviation)
            || !(straddle >= 0 && straddle <= m_maxDeviation))
            return false;
        SkinSample crease;
        int nearest = -1;
        bool needsGrid = false;
        return !creaseOffMesh(t, &crease, &nearest, &needsGrid) && !needsGrid;
    }
    // Works out isQuiet() for every face, on all cores (the first split pass looks at them all,
    // and most are quiet).
    void markQuietFaces()
    {
        // (Faces past the caches, made since they were filled, are not.)
        m_quiet.assign(std::min({m_f.size(), m_faceDeviation.size(), m_straddleDeviation.size()}),
                       0);
        parallelChunks(m_quiet.size(), kDeviationChunk, [&](size_t begin, size_t end, int) {
            for (size_t f = begin; f < end; ++f)
                m_quiet[f] = isQuiet(int(f));
        });
    }

    // Puts sample s into face f: a split of the face where s lies well inside it, else of the
    // edge nearest s (or a move of that edge's nearer end).
    bool insertPoint(int f, const SkinSample &s, std::vector<int> &touched)
    {
        const SkinFace t = m_f[size_t(f)];
        const Vec &p0 = m_p[size_t(t[0])], &p1 = m_p[size_t(t[1])], &p2 = m_p[size_t(t[2])];
        const Vec normal = (p1 - p0).cross(p2 - p0);
        const double area2 = normal.squaredNorm();
        if (area2 <= 0)
            return false;
        const Vec &x = s.position;
        const double b0 = (p1 - x).cross(p2 - x).dot(normal) / area2;
        const double b1 = (p2 - x).cross(p0 - x).dot(normal) / area2;
        const double b2 = 1 - b0 - b1;
        if (std::min({b0, b1, b2}) > kInsideFraction && splitFace(f, s, touched))
            return true;
        // The edge opposite the smallest barycentric coordinate is the nearest.
        const int k = b0 <= b1 && b0 <= b2 ? 1 : (b1 <= b2 ? 2 : 0);
        if (refineEdge(t[size_t(k)], t[size_t((k + 1) % 3)], touched, &s))
            return true;
        // Where a split leaves a sliver or folds (s lies deep under a face that spans a pit,
        // say), s becomes the centre of a star over the nearest edge's two faces and their
        // neighbours, or else over the face and its neighbours: the neighbours' far corners
        // join it directly.
        const int a = t[size_t(k)], b = t[size_t((k + 1) % 3)];
        const int across = faceOf(b, a);
        return (across >= 0 && insertStar(withNeighbours({f, across}), s, touched))
               || insertStar(withNeighbours({f}), s, touched);
    }

    // Faces `faces` and every face across one of their edges, each once.
    std::vector<int> withNeighbours(const std::vector<int> &faces) const
    {
        std::vector<int> region = faces;
        for (int f : faces)
            for (int k = 0; k < 3; ++k) {
                const SkinFace &t = m_f[size_t(f)];
                const int across = faceOf(t[size_t((k + 1) % 3)], t[size_t(k)]);
                if (across >= 0)
                    region.push_back(across);
            }
        sortUnique(region);
        return region;
    }

    // Replaces the faces of `region` by a fan from the new vertex s to their boundary, if that
    // is a single loop through distinct vertices that holds all of theirs (the region is a
    // disk without inner vertices) and the fan is acceptable (replace()).
    bool insertStar(const std::vector<int> &region, const SkinSample &s, std::vector<int> &touched)
    {
        // The boundary: the directed edges of the region whose reverse it does not hold, each
        // found from its start vertex.
        std::vector<std::pair<int, int>> boundary;
        Vec reference = Vec::Zero();
        for (int f : region) {
            const SkinFace &t = m_f[size_t(f)];
            reference += nereid::faceNormal(m_p, t);
            for (int k = 0; k < 3; ++k) {
                const int a = t[size_t(k)], b = t[size_t((k + 1) % 3)];
                const int back = faceOf(b, a);
                if (std::find(region.begin(), region.end(), back) == region.end())
                    boundary.emplace_back(a, b);
            }
        }
        if (boundary.size() < 3 || reference.squaredNorm() <= 0)
            return false;
        std::sort(boundary.begin(), boundary.end());
        for (size_t i = 1; i < boundary.size(); ++i)
            if (boundary[i].first == boundary[i - 1].first)
                return false; // a vertex twice on the boundary: not a disk
        std::vector<int> loop{boundary.front().first};
        while (loop.size() <= boundary.size()) {
            const auto next
                = std::lower_bound(boundary.begin(),
                                   boundary.end(),
                                   std::pair{loop.back(), std::numeric_limits<int>::min()});
            if (next == boundary.end() || next->first != loop.back())
                return false;
            if (next->second == loop.front())
                break;
            loop.push_back(next->second);
        }
        if (loop.size() != boundary.size())
            return false; // more than one loop
        // A vertex inside the region would be left without faces: not a star over it.
        for (int f : region)
            for (int v : m_f[size_t(f)])
                if (std::find(loop.begin(), loop.end(), v) == loop.end())
                    return false;
        const int m = int(m_p.size());
        m_p.push_back(s.position);
        m_s.push_back(s);
        std::vector<SkinFace> fan;
        for (size_t i = 0; i < loop.size(); ++i)
            fan.push_back({loop[i], loop[(i + 1) % loop.size()], m});
        if (!replace(region,
                     fan,
                     std::vector<Vec>(fan.size(), reference.normalized()),
                     &touched,
                     kStarAngle)) {
            m_p.pop_back();
            m_s.pop_back();
            return false;
        }
        ++stats.splits;
        return true;
    }

    bool splitFace(int f, const SkinSample &s, std::vector<int> &touched)
    {
        const SkinFace t = m_f[size_t(f)];
        const int m = int(m_p.size());
        m_p.push_back(s.position);
        m_s.push_back(s);
        const Vec n = faceNormal(t);
        if (!replace(
                {f}, {{t[0], t[1], m}, {t[1], t[2], m}, {t[2], t[0], m}}, {n, n, n}, &touched)) {
            m_p.pop_back();
            m_s.pop_back();
            return false;
        }
        ++stats.splits;
        return true;
    }

    // Samples that pivoting passed over (in a crease's valley, say) and that lie off the mesh:
    // each goes into the face nearest it, so the mesh reaches every part of the solid sampled.
    void insertMissedSamples()
    {
        std::vector<char> used(m_p.size(), 0);
        for (const SkinFace &t : m_f)
            for (int v : t)
                used[size_t(v)] = 1;
        std::vector<Vec> usedPoints;
        std::vector<int> usedIds;
        for (size_t i = 0; i < used.size(); ++i)
            if (used[i]) {
                usedPoints.push_back(m_p[i]);
                usedIds.push_back(int(i));
            }
        if (usedPoints.empty())
            return;
        // The used points nearest a missed sample, nearest first: a kd-tree of them pays for
        // itself only when many samples were missed (usually a handful are).
        const size_t missed = used.size() - usedPoints.size();
        std::optional<PointIndex> index;
        if (missed > kMissedForIndex)
            index.emplace(usedPoints);
        const auto nearestUsed = [&](const Vec &x, std::uint32_t *ids, double *d2) {
            if (index)
                return index->nearest(x, kMissedNeighbours, ids, d2);
            size_t found = 0;
            for (size_t j = 0; j < usedPoints.size(); ++j)
                found = keepNearest(std::uint32_t(j),
                                    (usedPoints[j] - x).squaredNorm(),
                                    kMissedNeighbours,
                                    found,
                                    ids,
                                    d2);
            return found;
        };
        const size_t original = used.size();
        std::vector<int> fan, touched;
        for (size_t i = 0; i < original; ++i) {
            if (used[i])
                continue;
            const SkinSample sample = m_s[i];
            const Vec x = sample.position;
            std::uint32_t nearest[kMissedNeighbours];
            double d2[kMissedNeighbours];
            const size_t found = nearestUsed(x, nearest, d2);
            int bestFace = -1;
            double best = std::numeric_limits<double>::max();
            for (size_t k = 0; k < found; ++k) {
                if (!fanOf(usedIds[nearest[k]], fan))
                    continue;
                for (int f : fan) {
                    const SkinFace &t = m_f[size_t(f)];
                    // Only a face of the same sheet (not one across a narrow gap).
                    if (faceNormal(t).dot(sample.normal) < 0.5)
                        continue;
                    const double d
                        = (nearestOnTriangle(
                               x, m_p[size_t(t[0])], m_p[size_t(t[1])], m_p[size_t(t[2])])
                           - x)
                              .norm();
                    if (d < best) {
                        best = d;
                        bestFace = f;
                    }
                }
            }
            if (bestFace < 0 || best <= m_maxDeviation * sampleRadius(m_solid, sample))
                continue;
            touched.clear();
            if (insertPoint(bestFace, sample, touched))
                ++stats.inserted;
            else
                ++stats.leftOff;
        }
    }

    // flipPass() for the edges of some faces only.
    void flipAround(const std::vector<int> &faces)
    {
        for (int f : faces) {
            if (size_t(f) >= m_f.size())
                continue;
            for (int k = 0; k < 3; ++k) {
                const SkinFace t = m_f[size_t(f)];
                if (flipEdge(t[size_t(k)], t[size_t((k + 1) % 3)]))
                    ++stats.flips;
            }
        }
    }

    // Flips an edge where the other diagonal lies closer to the solid, or where it makes the
    // thinnest of the two triangles fatter without standing further off the solid.
    void flipPass()
    {
        cacheMidDeviations();
        // What flipEdge() sees at a glance, for every edge at once on all cores (the faces'
        // caches first): in the pass, an edge the glance settled is passed over while neither
        // of its faces has changed.
        const size_t faces = m_f.size();
        m_faceAngle.resize(std::max(m_faceAngle.size(), faces), -1);
        m_faceDeviation.resize(std::max(m_faceDeviation.size(), faces), -1);
        parallelChunks(faces, kDeviationChunk, [&](size_t begin, size_t end, int) {
            for (size_t f = begin; f < end; ++f) {
                if (m_faceAngle[f] < 0)
                    m_faceAngle[f] = thinnest(m_f[f]);
                if (m_faceDeviation[f] < 0)
                    m_faceDeviation[f] = float(deviation(centre(m_f[f])));
            }
        });
        std::vector<int> settledAcross(3 * faces, -1); // per face corner k: the face across
                                                       // edge k if the glance settled it
        parallelChunks(faces, kDeviationChunk, [&](size_t begin, size_t end, int) {
            for (size_t f = begin; f < end; ++f)
                for (int k = 0; k < 3; ++k) {
                    const SkinFace &t = m_f[f];
                    const int a = t[size_t(k)], b = t[size_t((k + 1) % 3)];
                    const int g = a < b ? faceOf(b, a) : -1;
                    if (g < 0)
                        continue;
                    const int c = third(t, a, b), d = third(m_f[size_t(g)], a, b);
                    if (c != d && staysAtAGlance(a, b, c, d, int(f), g))
                        settledAcross[3 * f + size_t(k)] = g;
                }
        });
        m_replaced.assign(faces, 0);
        for (size_t f = 0; f < faces; ++f) {
            for (int k = 0; k < 3; ++k) {
                const SkinFace t = m_f[f];
                const int a = t[size_t(k)], b = t[size_t((k + 1) % 3)];
                const int g = settledAcross[3 * f + size_t(k)];
                if (g >= 0 && !m_replaced[f] && !m_replaced[size_t(g)])
                    continue;
                if (a < b && flipEdge(a, b))
                    ++stats.flips;
            }
        }
        m_replaced = {};
    }

    // The deviation of the midpoint of every edge that does not lie on one smooth piece, on
    // all cores: the flip test asks it of nearly every such edge, and no flip moves a vertex.
    void cacheMidDeviations()
    {
        std::vector<std::pair<int, int>> edges;
        for (const SkinFace &t : m_f)
            for (int k = 0; k < 3; ++k) {
                const int a = t[size_t(k)], b = t[size_t((k + 1) % 3)];
                if (a < b && !onOneSurface(a, b)) // each edge once: a < b in one of its faces
                    edges.emplace_back(a, b);
            }
        m_midDeviation.resize(edges.size());
        parallelChunks(edges.size(), kDeviationChunk, [&](size_t begin, size_t end, int) {
            for (size_t i = begin; i < end; ++i)
                m_midDeviation[i]
                    = deviation(0.5 * (m_p[size_t(edges[i].first)] + m_p[size_t(edges[i].second)]));
        });
        m_midIndex = VertexEdgeMap<7>(m_p.size());
        m_movedSinceCache.assign(m_p.size(), 0);
        for (size_t i = 0; i < edges.size(); ++i)
            m_midIndex.insert(edges[i].first, edges[i].second, int(i));
    }
    // Deviation of edge (a, b)'s midpoint (from the cache while neither end has moved since).
    double midDeviation(int a, int b) const
    {
        const auto moved = [&](int v) {
            return size_t(v) < m_movedSinceCache.size() && m_movedSinceCache[size_t(v)];
        };
        if (const int *i = m_midIndex.find(std::min(a, b), std::max(a, b));
            i && !moved(a) && !moved(b))
            return m_midDeviation[size_t(*i)];
        return deviation(0.5 * (m_p[size_t(a)] + m_p[size_t(b)]));
    }

    void link(int f)
    {
        const SkinFace &t = m_f[size_t(f)];
        for (int k = 0; k < 3; ++k) {
            const int a = t[size_t(k)], b = t[size_t((k + 1) % 3)];
            if (int *value = m_edges.find(a, b))
                *value = f;
            else
                m_edges.insert(a, b, f);
            const auto v = size_t(t[size_t(k)]);
            if (v >= m_vertexFace.size()) {
                m_vertexFace.resize(v + 1, -1);
                m_faceCount.resize(v + 1, 0);
            }
            m_vertexFace[v] = f;
            ++m_faceCount[v];
        }
    }
    void unlink(int f)
    {
        const SkinFace &t = m_f[size_t(f)];
        for (int k = 0; k < 3; ++k) {
            m_edges.erase(t[size_t(k)], t[size_t((k + 1) % 3)]);
            --m_faceCount[size_t(t[size_t(k)])];
        }
    }
    int faceOf(int a, int b) const
    {
        const int *value = m_edges.find(a, b);
        return value ? *value : -1;
    }
    static int third(const SkinFace &t, int a, int b)
    {
        for (int v : t)
            if (v != a && v != b)
                return v;
        return -1;
    }
    // The corner after v in t's order.
    static int next(const SkinFace &t, int v)
    {
        for (int k = 0; k < 3; ++k)
            if (t[size_t(k)] == v)
                return t[size_t((k + 1) % 3)];
        return -1;
    }

    // The faces around vertex v, in order; false if they are not one closed cycle (a face
    // missing, or a pinch: v's faces form several fans, and changing v would change them all).
    bool fanOf(int v, std::vector<int> &fan) const
    {
        fan.clear();
        if (size_t(v) >= m_vertexFace.size() || m_vertexFace[size_t(v)] < 0)
            return false;
        const int start = m_vertexFace[size_t(v)];
        int f = start;
        for (int guard = 0; guard < 64; ++guard) {
            const SkinFace &t = m_f[size_t(f)];
            int k = 0;
            while (k < 3 && t[size_t(k)] != v)
                ++k;
            if (k == 3)
                return false; // stale: v left this face
            fan.push_back(f);
            // The face across v's incoming edge (prev -> v) holds v -> prev.
            const int prev = t[size_t((k + 2) % 3)];
            f = faceOf(v, prev);
            if (f < 0)
                return false;
            if (f == start)
                return int(fan.size()) == m_faceCount[size_t(v)];
        }
        return false;
    }

    Vec faceNormal(const SkinFace &t) const { return nereid::faceNormal(m_p, t).normalized(); }

    // Is face f non-degenerate, turned less than a right angle from `reference` (the normal of
    // the face it replaces) and not folded against the faces across its edges? Together with
    // the crossing test this keeps the surface embedded and its orientation.
    bool isSound(int f, const Vec &reference, double foldFloor) const
    {
        const SkinFace &t = m_f[size_t(f)];
        const Vec &a = m_p[size_t(t[0])], &b = m_p[size_t(t[1])], &c = m_p[size_t(t[2])];
        const Vec n = (b - a).cross(c - a);
        const double scale = std::max({(b - a).squaredNorm(), (c - a).squaredNorm()});
        if (n.norm() <= 1e-9 * scale)
            return false;
        const Vec unit = n.normalized();
        if (unit.dot(reference) <= 0)
            return false;
        for (int k = 0; k < 3; ++k) {
            const int across = faceOf(t[size_t((k + 1) % 3)], t[size_t(k)]);
            if (across >= 0 && across != f && unit.dot(faceNormal(m_f[size_t(across)])) < foldFloor)
                return false;
        }
        return true;
    }

    // The sharpest fold (smallest dot of normals) between any of `faces` and a face across
    // one of its edges, but at most kMostFolded: an operation may keep a fold that was there.
    double foldFloor(const std::vector<int> &faces) const
    {
        double worst = kMostFolded;
        for (int f : faces) {
            const SkinFace &t = m_f[size_t(f)];
            const Vec n = faceNormal(t);
            for (int k = 0; k < 3; ++k) {
                const int across = faceOf(t[size_t((k + 1) % 3)], t[size_t(k)]);
                if (across >= 0 && across != f)
                    worst = std::min(worst, n.dot(faceNormal(m_f[size_t(across)])) - 1e-9);
            }
        }
        return worst;
    }

    // Checks faces `used` (already in place) after an operation: sound against their
    // references and crossing nothing.
    bool acceptable(const std::vector<int> &used,
                    const std::vector<Vec> &references,
                    double foldFloor)
    {
        for (size_t i = 0; i < used.size(); ++i)
            if (!isSound(used[i], references[i], foldFloor))
                return false;
        for (int f : used)
            m_grid->insert(f);
        for (int f : used)
            if (m_grid->crosses(f))
                return false;
        return true;
    }

    // Replaces faces `ids` by `next` (reusing the indices, then appending) if no new triangle is
    // thinner than minAngle (unless the old ones were) and the result is acceptable; otherwise
    // leaves the mesh as it was. The faces now in place are appended to `touched`.
    bool replace(const std::vector<int> &ids,
                 const std::vector<SkinFace> &next,
                 const std::vector<Vec> &references,
                 std::vector<int> *touched,
                 double minAngle = kMinAngle)
    {
        double before = std::numbers::pi, after = std::numbers::pi;
        for (int f : ids)
            before = std::min(before, thinnest(m_f[size_t(f)]));
        for (const SkinFace &t : next)
            after = std::min(after, thinnest(t));
        if (after < std::min(before, minAngle)) {
            ++stats.rejected;
            return false;
        }
        const double floor = foldFloor(ids);
        std::vector<SkinFace> old;
        for (int f : ids) {
            old.push_back(m_f[size_t(f)]);
            unlink(f);
        }
        std::vector<int> used = ids;
        for (size_t i = 0; i < next.size(); ++i) {
            if (i < ids.size()) {
                m_f[size_t(ids[i])] = next[i];
            } else {
                used.push_back(int(m_f.size()));
                m_f.push_back(next[i]);
            }
        }
        if (!acceptable(used, references, floor)) {
            for (size_t i = 0; i < ids.size(); ++i)
                m_f[size_t(ids[i])] = old[i];
            m_f.resize(m_f.size() - (next.size() - ids.size()));
            for (int f : ids)
                link(f);
            ++stats.rejected;
            return false;
        }
        for (int f : used) {
            link(f);
            if (size_t(f) < m_replaced.size())
                m_replaced[size_t(f)] = 1;
        }
        forgetDeviation(used);
        if (touched)
            touched->insert(touched->end(), used.begin(), used.end());
        return true;
    }

    // The primitives t's corners lie on, each once; returns how many.
    int primitivesOf(const SkinFace &t, std::array<int, 9> &prims) const
    {
        int n = 0;
        for (int v : t) {
            const SkinSample &s = m_s[size_t(v)];
            for (int q : {s.prim, s.prim2, s.prim3})
                if (q >= 0 && std::find(prims.begin(), prims.begin() + n, q) == prims.begin() + n)
                    prims[size_t(n++)] = q;
        }
        return n;
    }

    double longestEdge(const SkinFace &t) const
    {
        const Vec &p0 = m_p[size_t(t[0])], &p1 = m_p[size_t(t[1])], &p2 = m_p[size_t(t[2])];
        return std::max({(p1 - p0).norm(), (p2 - p1).norm(), (p0 - p2).norm()});
    }
    double smallestSpacing(const SkinFace &t) const
    {
        return std::min(
            {m_s[size_t(t[0])].spacing, m_s[size_t(t[1])].spacing, m_s[size_t(t[2])].spacing});
    }

    // Where the crease of two primitives that t's corners lie on passes by t, the crease point
    // nearest t's centre; where three of them meet in a corner near t (a pit at the end of
    // three creases), that corner. Of those that stand off the mesh by more than allowed, the
    // one that stands off most goes to `out`, with the face nearest it in `face`.
    // With `needsGrid`, a point that only the face grid could place is not looked up: the flag
    // is set instead (so this may run on several threads).
    bool creaseOffMesh(const SkinFace &t, SkinSample *out, int *face, bool *needsGrid = nullptr)
    {
        std::array<int, 9> prims;
        const int n = primitivesOf(t, prims);
        if (n < 2)
            return false;
        const Vec c = centre(t);
        const double reach = longestEdge(t);
        double worst = m_maxDeviation;
        bool found = false;
        // x (on the solid, uncovered) stands off the mesh more than any so far?
        const auto consider = [&](const SkinSample &sample) {
            const Vec &x = sample.position;
            const double radius = sampleRadius(m_solid, sample);
            const auto near = [&](const SkinFace &u) {
                return (nearestOnTriangle(
                            x, m_p[size_t(u[0])], m_p[size_t(u[1])], m_p[size_t(u[2])])
                        - x)
                           .norm()
                       <= worst * radius;
            };
            // Near t or a face across its edges, so near the mesh: most points are.
            if (near(t))
                return;
            for (int k = 0; k < 3; ++k) {
                const int across = faceOf(t[size_t((k + 1) % 3)], t[size_t(k)]);
                if (across >= 0 && near(m_f[size_t(across)]))
                    return;
            }
            if (needsGrid) {
                *needsGrid = true;
                return;
            }
            double distance = 0;
            const int nearest = m_grid->nearestFace(x, sample.normal, &distance);
            if (nearest < 0 || distance <= worst * radius)
                return;
            worst = distance / radius;
            found = true;
            *out = sample;
            *face = nearest;
        };
        // Corners first: near one, the creases running into it are looked for from the
        // middles between t's centre and corners too (from the centre alone the projection
        // lands on one end of the crease, and the pit beside the corner goes unseen).
        bool nearCorner = false;
        for (int i = 0; i < n; ++i)
            for (int j = i + 1; j < n; ++j)
                for (int k = j + 1; k < n; ++k) {
                    const int a = prims[size_t(i)], b = prims[size_t(j)], d = prims[size_t(k)];
                    if (m_solid.isSmoothNeighbour(a, b) || m_solid.isSmoothNeighbour(a, d)
                        || m_solid.isSmoothNeighbour(b, d))
                        continue;
                    Vec x = c;
                    if (!projectToCorner(m_solid, a, b, d, x, reach))
                        continue;
                    nearCorner = true;
                    if (m_solid.coveringPrimitive(x, a, b, d) < 0)
                        consider(cornerSample(m_solid, a, b, d, x, smallestSpacing(t)));
                }
        for (int i = 0; i < n; ++i)
            for (int j = i + 1; j < n; ++j) {
                const int a = prims[size_t(i)], b = prims[size_t(j)];
                if (m_solid.isSmoothNeighbour(a, b))
                    continue;
                for (int from = nearCorner ? 0 : 3; from < 4; ++from) {
                    Vec x = from == 3 ? c : Vec(0.5 * (c + m_p[size_t(t[size_t(from)])]));
                    if (projectToCrease(m_solid, a, b, x, reach)
                        && m_solid.coveringPrimitive(x, a, b) < 0)
                        consider(creaseSample(m_solid, a, b, x, smallestSpacing(t)));
                }
            }
        return found;
    }

    // A face whose corners lie on primitives meeting at a crease is flat across a bend of the
    // surface, so its centre may lie on the solid while points nearer its corners stand off.
    // How far the one of the points half way from the centre to each corner that stands off
    // most does, in the smallest radius of those primitives (the solid's points under the face
    // have that one's radius as theirs, though the face's points may be nearer another), and
    // where it is; 0 for a face not across a crease. Const: it runs on all cores up front.
    double straddleDeviation(const SkinFace &t, Vec *at = nullptr) const
    {
        std::array<int, 9> prims;
        const int n = primitivesOf(t, prims);
        bool crease = false;
        for (int i = 0; i < n && !crease; ++i)
            for (int j = i + 1; j < n && !crease; ++j)
                crease = !m_solid.isSmoothNeighbour(prims[size_t(i)], prims[size_t(j)]);
        if (!crease)
            return 0;
        double radius = std::numeric_limits<double>::max();
        for (int i = 0; i < n; ++i)
            radius = std::min(radius, m_solid.primitiveRadius(prims[size_t(i)]));
        const Vec c = centre(t);
        double worst = 0;
        for (int v : t) {
            const Vec x = 0.5 * (c + m_p[size_t(v)]);
            const double d = std::abs(m_solid.distance(x)) / radius;
            if (d > worst) {
                worst = d;
                if (at)
                    *at = x;
            }
        }
        return worst;
    }
    // The solid's point nearest the worst of those points of face f, if it stands off by more
    // than allowed.
    bool straddlerOffSolid(int f, SkinSample *out)
    {
        if (m_straddleDeviation.size() < m_f.size())
            m_straddleDeviation.resize(m_f.size(), -1);
        float &cached = m_straddleDeviation[size_t(f)];
        if (cached >= 0 && cached <= m_maxDeviation)
            return false;
        const SkinFace &t = m_f[size_t(f)];
        Vec at = centre(t);
        cached = float(straddleDeviation(t, &at));
        return cached > m_maxDeviation
               && sampleNear(m_solid, at, 0.5 * longestEdge(t), m_resolution, out);
    }

    // Puts a point of the solid onto edge (a, b): a split, or a move of the nearer end. The
    // point is `given`, or the solid's point nearest the edge's midpoint.
    bool refineEdge(int a,
                    int b,
                    std::vector<int> &touched,
                    const SkinSample *given = nullptr,
                    bool plainFallback = false)
    {
        const int f1 = faceOf(a, b), f2 = faceOf(b, a);
        if (f1 < 0 || f2 < 0)
            return false;
        const Vec pa = m_p[size_t(a)], pb = m_p[size_t(b)];
        const double len = (pa - pb).norm();
        SkinSample s;
        if (given)
            s = *given;
        else if (!sampleNear(m_solid, 0.5 * (pa + pb), 0.5 * len, m_resolution, &s))
            return false;
        s.spacing = std::min(s.spacing, spacingOf(a, b));
        const double u = (s.position - pa).dot(pb - pa) / (len * len);
        if (u > kMoveFraction && u < 1 - kMoveFraction && splitEdge(a, b, s, touched))
            return true;
        const int nearer = u < 0.5 ? a : b;
        if (moveVertex(nearer, s, touched))
            return true;
        // The crease near the midpoint may lie beside the edge, by a third corner: the plain
        // point of the primitive there splits the edge without a sliver.
        if (!plainFallback || given || s.kind != SampleKind::Crease
            || !sampleNear(m_solid, 0.5 * (pa + pb), 0.5 * len, m_resolution, &s, false))
            return false;
        s.spacing = std::min(s.spacing, spacingOf(a, b));
        const double v = (s.position - pa).dot(pb - pa) / (len * len);
        return v > kMoveFraction && v < 1 - kMoveFraction && splitEdge(a, b, s, touched);
    }

    bool splitEdge(int a, int b, const SkinSample &s, std::vector<int> &touched)
    {
        const int f1 = faceOf(a, b), f2 = faceOf(b, a);
        const int c = third(m_f[size_t(f1)], a, b), d = third(m_f[size_t(f2)], a, b);
        if (c == d)
            return false;
        const int m = int(m_p.size());
        m_p.push_back(s.position);
        m_s.push_back(s);
        const Vec n1 = faceNormal(m_f[size_t(f1)]), n2 = faceNormal(m_f[size_t(f2)]);
        if (!replace({f1, f2},
                     {{a, m, c}, {m, b, c}, {b, m, d}, {m, a, d}},
                     {n1, n1, n2, n2},
                     &touched)) {
            m_p.pop_back();
            m_s.pop_back();
            return false;
        }
        ++stats.splits;
        return true;
    }

    // The slivers left after the rounds (from pivoting or hole closing, in folded spots where no
    // flip passes the fold test) get fatter by moving a corner: each corner in turn is offered
    // the solid's point nearest the centre of its neighbours, where a smooth mesh's vertex sits.
    void relaxSlivers()
    {
        std::vector<int> fan, touched;
        // Compared as cosines: an arc cosine per face cost the octopus about a millisecond.
        const double sliverCosine = std::cos(kSliverAngle);
        for (int pass = 0; pass < kSliverPasses; ++pass) {
            bool moved = false;
            for (size_t f = 0; f < m_f.size(); ++f) {
                if (thinnestCosine(m_f[f]) <= sliverCosine)
                    continue;
                const SkinFace t = m_f[f];
                for (int v : t) {
                    SkinSample sample;
                    if (!centreOfNeighbours(v, fan, &sample))
                        continue;
                    if (moveVertex(v, sample, touched, MoveGoal::Fatter)) {
                        ++stats.relaxed;
                        moved = true;
                        break;
                    }
                }
                for (int k = 0; k < 3 && thinnest(m_f[f]) < kSliverAngle; ++k) {
                    const SkinFace now = m_f[f];
                    if (flipEdge(now[size_t(k)], now[size_t((k + 1) % 3)]))
                        ++stats.flips;
                }
            }
            if (!moved)
                break;
        }
    }

    // Does face f stand off the solid: its centre, or the middle of an edge that bridges a
    // crease (a chord of one smooth piece stands off by its sag only)?
    bool standsOff(int f)
    {
        if (faceDeviation(f) > m_maxDeviation)
            return true;
        const SkinFace &t = m_f[size_t(f)];
        for (int k = 0; k < 3; ++k) {
            const int a = t[size_t(k)], b = t[size_t((k + 1) % 3)];
            if (!onOneSurface(a, b) && midDeviation(a, b) > m_maxDeviation)
                return true;
        }
        return false;
    }

    // The solid's point nearest the centre of v's neighbours (where the vertex of a smooth,
    // even mesh sits), with v's spacing; false if v has no closed fan or there is no such point.
    bool centreOfNeighbours(int v, std::vector<int> &fan, SkinSample *out) const
    {
        if (!fanOf(v, fan))
            return false;
        Vec middle = Vec::Zero();
        for (int g : fan)
            middle += m_p[size_t(next(m_f[size_t(g)], v))];
        middle /= double(fan.size());
        const double reach = (middle - m_p[size_t(v)]).norm();
        if (reach <= 0 || !sampleNear(m_solid, middle, 2 * reach + 1e-12, m_resolution, out))
            return false;
        out->spacing = m_s[size_t(v)].spacing;
        return true;
    }

    // Patches still off the solid after the rounds (where hole closing's ears left long edges
    // that no split could cut without a sliver, say): their corners move towards the centres of
    // their neighbours, which evens the patch out, and its faces are split and flipped again.
    void evenOutCoarsePatches(const std::atomic<bool> *cancel)
    {
        // The first pass looks at every face, on all cores (faceDeviation() only fills its own
        // entry of the cache once the cache has its size); later ones at the faces the last
        // pass changed.
        m_faceDeviation.resize(std::max(m_faceDeviation.size(), m_f.size()), -1);
        std::vector<char> offSolid(m_f.size(), 0);
        parallelChunks(m_f.size(), kDeviationChunk, [&](size_t begin, size_t end, int) {
            for (size_t f = begin; f < end; ++f)
                offSolid[f] = standsOff(int(f));
        });
        std::vector<int> fan, touched, coarse;
        for (size_t f = 0; f < m_f.size(); ++f)
            if (offSolid[f])
                coarse.push_back(int(f));
        for (int pass = 0; pass < kEvenPasses && !coarse.empty(); ++pass) {
            std::vector<int> vertices;
            for (int f : coarse)
                for (int v : m_f[size_t(f)])
                    vertices.push_back(v);
            sortUnique(vertices);
            m_changed.clear();
            for (int v : vertices) {
                SkinSample sample;
                touched.clear();
                if (centreOfNeighbours(v, fan, &sample)
                    && moveVertex(v, sample, touched, MoveGoal::Even))
                    ++stats.relaxed;
            }
            std::vector<int> work = coarse;
            work.insert(work.end(), m_changed.begin(), m_changed.end());
            sortUnique(work);
            m_changed.clear();
            splitPass(work, m_f.size(), cancel);
            work.insert(work.end(), m_changed.begin(), m_changed.end());
            flipAround(work);
            work.insert(work.end(), m_changed.begin(), m_changed.end());
            sortUnique(work);
            coarse.clear();
            for (int f : work)
                if (size_t(f) < m_f.size() && standsOff(f))
                    coarse.push_back(f);
        }
    }

    // What a vertex move must achieve besides keeping the mesh sound and uncrossed.
    enum class MoveGoal {
        Even,   ///< shorter edges for their spacing, or closer, or fatter; nothing worse
        Closer, ///< its faces stand off the solid 2% less, none thinner than kMinAngle (unless so)
        Fatter, ///< its thinnest face gets fatter, none standing off more than allowed (unless already)
    };

    // Moves vertex v to sample s if its faces stay sound and uncrossed and the move meets `goal`.
    bool moveVertex(int v,
                    const SkinSample &s,
                    std::vector<int> &touched,
                    MoveGoal goal = MoveGoal::Closer)
    {
        std::vector<int> fan;
        if (!fanOf(v, fan))
            return false;
        const auto measure = [&](double &angle, double &dev) {
            angle = std::numbers::pi;
            dev = 0;
            for (int f : fan) {
                angle = std::min(angle, thinnest(m_f[size_t(f)]));
                dev = std::max(dev, deviation(centre(m_f[size_t(f)])));
            }
        };
        const auto longestRelative = [&] {
            double most = 0;
            for (int f : fan) {
                const SkinFace &t = m_f[size_t(f)];
                for (int k = 0; k < 3; ++k) {
                    const int a = t[size_t(k)], b = t[size_t((k + 1) % 3)];
                    most = std::max(most,
                                    (m_p[size_t(a)] - m_p[size_t(b)]).norm() / spacingOf(a, b));
                }
            }
            return most;
        };
        double angleBefore, devBefore, angleAfter, devAfter;
        measure(angleBefore, devBefore);
        const double longBefore = goal == MoveGoal::Even ? longestRelative() : 0;
        std::vector<Vec> references;
        for (int f : fan)
            references.push_back(faceNormal(m_f[size_t(f)]));
        const double floor = foldFloor(fan);
        const Vec oldPosition = m_p[size_t(v)];
        const SkinSample oldSample = m_s[size_t(v)];
        m_p[size_t(v)] = s.position;
        m_s[size_t(v)] = s;
        measure(angleAfter, devAfter);
        bool meets = false;
        switch (goal) {
        case MoveGoal::Even: {
            const double longAfter = longestRelative();
            const bool noWorse = longAfter <= std::max(longBefore, kMaxEdge)
                                 && angleAfter >= std::min(angleBefore, kMinAngle)
                                 && devAfter <= std::max(m_maxDeviation, devBefore);
            meets = noWorse
                    && (longAfter < 0.95 * longBefore || devAfter < 0.9 * devBefore
                        || angleAfter > angleBefore + 0.02);
            break;
        }
        case MoveGoal::Closer:
            meets = devAfter < kCloserFactor * devBefore
                    && angleAfter >= std::min(angleBefore, kMinAngle);
            break;
        case MoveGoal::Fatter:
            meets = angleAfter > angleBefore + 1e-3
                    && devAfter <= std::max(m_maxDeviation, devBefore);
            break;
        }
        const bool better = meets && acceptable(fan, references, floor);
        if (!better) {
            m_p[size_t(v)] = oldPosition;
            m_s[size_t(v)] = oldSample;
            ++stats.rejected;
            return false;
        }
        forgetDeviation(fan);
        if (size_t(v) < m_movedSinceCache.size())
            m_movedSinceCache[size_t(v)] = 1;
        touched.insert(touched.end(), fan.begin(), fan.end());
        ++stats.moves;
        return true;
    }

    // The smallest angle of the two faces that flipping edge (a, b) between c and d would make.
    double flippedAngle(int a, int b, int c, int d) const
    {
        const Vec &pa = m_p[size_t(a)], &pb = m_p[size_t(b)], &pc = m_p[size_t(c)],
                  &pd = m_p[size_t(d)];
        return std::min(smallestAngle(pc, pa, pd), smallestAngle(pd, pb, pc));
    }

    // Does edge (a, b) between faces f1 (a -> b, third corner c) and f2 (third corner d) stay
    // as it is at first sight: both faces fat and on the solid, the edge not bridging a crease?
    // Reads the faces' caches (filled), so it may run on several threads at once.
    bool staysAtAGlance(int a, int b, int c, int d, int f1, int f2) const
    {
        const double angleBefore = std::min(m_faceAngle[size_t(f1)], m_faceAngle[size_t(f2)]);
        const bool thin = angleBefore < kFlipAngle && flippedAngle(a, b, c, d) > angleBefore + 1e-3;
        return !thin && m_faceDeviation[size_t(f1)] <= m_maxDeviation
               && m_faceDeviation[size_t(f2)] <= m_maxDeviation
               && (onOneSurface(a, b) || midDeviation(a, b) <= m_maxDeviation);
    }

    bool flipEdge(int a, int b)
    {
        const int f1 = faceOf(a, b), f2 = faceOf(b, a);
        if (f1 < 0 || f2 < 0)
            return false;
        const int c = third(m_f[size_t(f1)], a, b), d = third(m_f[size_t(f2)], a, b);
        if (c == d)
            return false;
        const Vec &pa = m_p[size_t(a)], &pb = m_p[size_t(b)], &pc = m_p[size_t(c)],
                  &pd = m_p[size_t(d)];
        // Cheap tests first: most edges have fat faces on the solid and stay.
        for (int f : {f1, f2}) { // fill what the glance reads
            faceAngle(f);
            faceDeviation(f);
        }
        if (staysAtAGlance(a, b, c, d, f1, f2))
            return false;
        if (faceOf(c, d) >= 0 || faceOf(d, c) >= 0)
            return false;
        const double angleBefore = std::min(faceAngle(f1), faceAngle(f2));
        const double angleAfter = flippedAngle(a, b, c, d);
        const bool thin = angleBefore < kFlipAngle && angleAfter > angleBefore + 1e-3;
        const auto standOff = [&](const Vec &p, const Vec &q, const Vec &r, const Vec &x) {
            return std::max(
                {deviation(0.5 * (p + q)), deviation((p + q + r) / 3), deviation((p + q + x) / 3)});
        };
        const double devBefore = standOff(pa, pb, pc, pd);
        const double devAfter = standOff(pc, pd, pa, pb);
        // Closer to the solid where the old diagonal stood off, not much thinner...
        const bool closer = devBefore > m_maxDeviation && devAfter < 0.8 * devBefore
                            && angleAfter >= std::min(angleBefore, kMinAngle);
        // ...or fatter where a triangle is thin, not standing off more.
        const bool fatter = thin && devAfter <= std::max(m_maxDeviation, devBefore);
        if (!closer && !fatter)
            return false;
        const Vec n = (faceNormal(m_f[size_t(f1)]) + faceNormal(m_f[size_t(f2)])).normalized();
        return replace({f1, f2}, {{c, a, d}, {d, b, c}}, {n, n}, nullptr);
    }

    const SkinSolid &m_solid;
    std::vector<SkinSample> &m_s;
    std::vector<Vec> &m_p;
    std::vector<SkinFace> &m_f;
    double m_resolution;
    double m_maxDeviation;
    bool m_pointInLongFaces;                // see refineMesh()
    std::optional<FaceGrid> m_grid;         // built in the constructor
    VertexEdgeMap<7> m_edges;               // directed edge -> its face
    std::vector<int> m_vertexFace;          // one face of each vertex (kept up to date by link())
    std::vector<int> m_faceCount;           // faces of each vertex (more than its fan's at a pinch)
    std::vector<float> m_faceDeviation;     // faceDeviation()'s cache; negative: not known
    std::vector<float> m_straddleDeviation; // straddleDeviation()'s, for straddlerOffSolid()
    std::vector<double> m_faceAngle;        // faceAngle()'s cache; negative: not known
    VertexEdgeMap<7> m_midIndex{0};         // edge (a < b) -> its entry in m_midDeviation
    std::vector<double> m_midDeviation;     // midDeviation()'s cache, filled in the first flip pass
    std::vector<char> m_movedSinceCache; // per vertex: moved since, so its edges' entries are stale
    std::vector<char> m_replaced;        // faces replaced during flipPass()
    std::vector<int> m_changed;          // faces changed or made in this round
    std::vector<char> m_quiet; // per face, in the first split pass: isQuiet() and unchanged since
};

} // namespace

bool sampleNear(const SkinSolid &solid,
                const Eigen::Vector3d &p,
                double maxMove,
                double resolution,
                SkinSample *out,
                bool snapToCrease)
{
    // The primitive whose surface is nearest; a ball wins a tie with its cone.
    int prim = -1;
    double best = std::numeric_limits<double>::max();
    solid.forEachNear(p, [&](int q) {
        if (solid.isFartherThan(q, p, best))
            return;
        const double d = std::abs(solid.primitiveDistance(q, p))
                         + (solid.isCone(q) ? 1e-9 * solid.primitiveRadius(q) : 0);
        if (d < best) {
            best = d;
            prim = q;
        }
    });
    if (prim < 0)
        return false;
    SkinSample s = primitiveSample(solid, prim, p, resolution);
    // Covered by a primitive tangent to this one: the surface there is that one's.
    for (int hop = 0; hop < 3; ++hop) {
        const int cover = solid.coveringPrimitive(s.position, s.prim, -1);
        if (cover < 0)
            break;
        if (solid.isSmoothNeighbour(s.prim, cover)) {
            s = primitiveSample(solid, cover, p, resolution);
            continue;
        }
        // A crease: the intersection curve of the two surfaces.
        Vec q = p;
        if (!projectToCrease(solid, s.prim, cover, q, maxMove)
            || solid.coveringPrimitive(q, s.prim, cover) >= 0)
            return false;
        s = creaseSample(solid, s.prim, cover, q, s.spacing);
        break;
    }
    // Near a crease (another primitive's surface passes close by), the crease itself: there the
    // mesh needs its vertices to follow the valley instead of bridging it.
    if (snapToCrease && s.kind != SampleKind::Crease) {
        int other = -1;
        double closest = 0.5 * maxMove;
        solid.forEachNear(s.position, [&](int q) {
            if (q == s.prim || solid.isSmoothNeighbour(q, s.prim)
                || solid.isFartherThan(q, s.position, closest))
                return;
            const double d = std::abs(solid.primitiveDistance(q, s.position));
            if (d < closest) {
                closest = d;
                other = q;
            }
        });
        Vec q = s.position;
        if (other >= 0 && projectToCrease(solid, s.prim, other, q, maxMove)
            && solid.coveringPrimitive(q, s.prim, other) < 0 && (q - p).norm() <= maxMove)
            s = creaseSample(solid, s.prim, other, q, s.spacing);
    }
    if (solid.coveringPrimitive(s.position, s.prim, s.prim2) >= 0
        || (s.position - p).norm() > maxMove)
        return false;
    *out = s;
    return true;
}

RefineStats refineMesh(const SkinSolid &solid,
                       std::vector<SkinSample> &samples,
                       std::vector<Eigen::Vector3d> &points,
                       std::vector<SkinFace> &faces,
                       double resolution,
                       const std::atomic<bool> *cancel,
                       const std::vector<char> *settled,
                       bool pointInLongFaces)
{
    if (faces.empty() || samples.size() != points.size())
        return {};
    Refiner refiner(solid, samples, points, faces, resolution, pointInLongFaces);
    refiner.run(cancel, settled);
    return refiner.stats;
}

} // namespace nereid
