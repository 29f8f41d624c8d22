#include "skin/buildskin.h"

#include "skin/ballpivoting.h"
#include "skin/coveredvertices.h"
#include "skin/edgetable.h"
#include "skin/facegrid.h"
#include "skin/holeclosing.h"
#include "skin/meshchecks.h"
#include "skin/meshrefine.h"
#include "skin/meshrepair.h"
#include "skin/meshverify.h"
#include "skin/parallel.h"
#include "skin/pointindex.h"
#include "skin/repulsion.h"
#include "skin/sampling.h"
#include "skin/slivercollapse.h"
#include "skin/solid.h"
#include "skin/solidvolume.h"
#include "skin/standoff.h"
#include "skin/triangleangle.h"
#include "skin/trimeshbuild.h"
#include "skin/volumesearch.h"

#include <QtGlobal>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>

namespace nereid {

namespace {

using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point t)
{
    return std::chrono::duration<double, std::milli>(Clock::now() - t).count();
}

bool isCancelled(const std::atomic<bool> *cancel)
{
    return cancel && cancel->load(std::memory_order_relaxed);
}

// The volume search stops within this share of the target volume (the spec allows 0.1%).
constexpr double kVolumeTolerance = 2e-4;
// Remesh a verified mesh when the alpha search moved alpha by more than this (relative).
constexpr double kRemeshAlphaChange = 0.03;
// Ball radius of the pivoting, relative to the local sample spacing.
constexpr double kPivotFactor = 1.3;
// Samples below which a surface gets all of the passes (see below).
constexpr std::size_t kSmallSurface = 10000;
// Below this resolution a large surface (kSmallSurface samples or more at resolution 1) skips
// the perturbed passes. There its pivoting ball, 0.39 / resolution local radii, is too big for
// the valleys between thin cones whatever the sampling: on the jellyfish at 0.5 each of them
// missed the bound (0.25-0.71 local radii against 0.2 at the first pass) at about 250 ms a pass,
// its frames took 4-5 times as long as at resolution 1 and two ended 0.32 and 0.42 off; going
// straight to a detail pass at resolution 1's spacing there, 9 of 10 sampled frames meet the
// bound as before, in a third of the time. At 0.7 the perturbed passes mend the misses (without
// them 3 of its 10 frames missed, against none).
constexpr double kCoarsestPerturbed = 0.6;
// Triangles thinner than this (the property tests want at least 5 degrees) are collapsed away
// at the end where that keeps the mesh sound.
constexpr double kCollapseAngle = 5 * std::numbers::pi / 180;
// They go first where each vertex taken out lies within this share of the stand-off bound of the
// faces that take its place, then the rest: a crease vertex collapsed into its neighbour left the
// crease bridged beside a corner, 0.056 local radii off (creature 1393 of the independent radii).
// On seeds 1300-1499 the first verified mesh came nearer the solid on 4 and further on none, and
// 8 were left under 5 degrees against 10 (against 14 with the first round alone).
constexpr double kCollapseKeepWithin = 0.4;

// Samples, faces over the used samples only, and pass statistics.
struct Surface
{
    std::vector<SkinSample> samples;
    std::vector<SkinFace> faces;
    // Samples of the solid's surface no face uses (pivoting passed them over and refinement
    // could not put them in): where the mesh may miss the solid.
    std::vector<SkinSample> missed;
    int holes = 0;
    bool ok = true;
};

// A judged surface's figures (judge() in buildSkin()): the alpha its volume search found, how
// far it misses the bounds by the build's measures (and boundsMiss() of that), and where.
struct Verdict
{
    double found = 0;
    double standOff = std::numeric_limits<double>::infinity();
    double minAngle = 0;
    double miss = std::numeric_limits<double>::infinity();
    std::vector<Eigen::Vector3d> off;     // the points the measures found beyond the bound
    std::vector<Eigen::Vector3d> slivers; // the centres of the faces under the angle bound
    bool anglesMissMost = false;          // the thinnest triangle misses by more than the distance
    // Where to mend: beyond the distance bound, and at the slivers where only angles miss or
    // they miss by more. A mend is kept only if it brings the mesh nearer the bounds, so one
    // beyond the distance bound alone could never be kept there: a 60-ball creature's mends,
    // each at up to 300 points beyond it, all left its triangle of 1.15 degrees as it was.
    std::vector<Eigen::Vector3d> mendAt() const
    {
        if (!anglesMissMost)
            return off.empty() ? slivers : off;
        std::vector<Eigen::Vector3d> at = off;
        at.insert(at.end(), slivers.begin(), slivers.end());
        return at;
    }
};

// The faces with a corner on a hole's rim or at a point hole closing put in (index >= first):
// the faces hole closing made and pivoting's faces beside the holes. Where the mesh crosses
// itself after closing, one of these is in each crossing pair (a hole's faces, or two of
// pivoting's fronts that met across a gap and stopped there).
std::vector<int> facesAtRims(const std::vector<SkinFace> &faces,
                             const std::vector<int> &rims,
                             size_t first,
                             size_t pointCount)
{
    std::vector<char> marked(pointCount, 0);
    for (int v : rims)
        marked[size_t(v)] = 1;
    std::fill(marked.begin() + long(first), marked.end(), 1);
    std::vector<int> out;
    for (size_t f = 0; f < faces.size(); ++f)
        if (marked[size_t(faces[f][0])] || marked[size_t(faces[f][1])]
            || marked[size_t(faces[f][2])])
            out.push_back(int(f));
    return out;
}

// Keeps the samples the faces use, renumbered in the order the faces first use them; the others
// join the missed ones.
void keepUsedSamples(Surface &s)
{
    std::vector<int> remap(s.samples.size(), -1);
    std::vector<SkinSample> used;
    for (auto &f : s.faces)
        for (int &v : f) {
            if (remap[size_t(v)] < 0) {
                remap[size_t(v)] = int(used.size());
                used.push_back(s.samples[size_t(v)]);
            }
            v = remap[size_t(v)];
        }
    for (size_t v = 0; v < remap.size(); ++v)
        if (remap[v] < 0)
            s.missed.push_back(s.samples[v]);
    s.samples = std::move(used);
}

// The samples' outward normals, in their order.
std::vector<Eigen::Vector3d> normalsOf(const std::vector<SkinSample> &samples)
{
    std::vector<Eigen::Vector3d> normals(samples.size());
    for (size_t i = 0; i < samples.size(); ++i)
        normals[i] = samples[i].normal;
    return normals;
}

// Per face of `faces`, whether `among` holds it too (with its corners in the same turn).
std::vector<char> facesAmong(const std::vector<SkinFace> &faces, const std::vector<SkinFace> &among)
{
    EdgeTable third(among.size()); // a face's first directed edge -> its third corner
    for (const SkinFace &f : among)
        third.insert(EdgeTable::key(f[0], f[1]), f[2]);
    std::vector<char> found(faces.size(), 0);
    for (size_t i = 0; i < faces.size(); ++i) {
        const SkinFace &f = faces[i];
        for (int k = 0; k < 3 && !found[i]; ++k) {
            const int *c = third.find(EdgeTable::key(f[size_t(k)], f[size_t((k + 1) % 3)]));
            found[i] = c && *c == f[size_t((k + 2) % 3)];
        }
    }
    return found;
}

// Meshes the samples of `s` (at the solid's alpha): pivots the ball over them, closes the holes
// it leaves, opens again and closes where the filled holes cut through the mesh, and refines
// the mesh where it is coarse or off the solid. With `kept` faces (a mesh over some of the
// samples, with holes cut in it), the balls pivot on from their open edges into the holes over
// the samples no kept face uses; `s.faces` is then `kept` and the faces made.
// `searchEverywhere`: crossings are looked for over the whole mesh after the holes are closed,
// not only beside them.
void meshSamples(SkinSolid &solid,
                 Surface &s,
                 double resolution,
                 SkinTimings &t,
                 const std::atomic<bool> *cancel,
                 bool searchEverywhere,
                 const std::vector<SkinFace> &kept = {})
{
    auto t0 = Clock::now();
    std::vector<Eigen::Vector3d> points(s.samples.size());
    for (size_t i = 0; i < s.samples.size(); ++i)
        points[i] = s.samples[i].position;
    // An index of the samples for hole closing (which only appends points; it goes before
    // refinement moves them), built while pivoting's neighbour lists are found.
    std::optional<PointIndex> sampleIndex;
    NeighbourLists neighbours;
    runSideBySide([&] { sampleIndex.emplace(points); },
                  [&] { neighbours = pivotNeighbours(s.samples, points, kPivotFactor); });
    PivotStats pivotStats;
    if (kept.empty()) {
        s.faces
            = pivotBall(s.samples, points, neighbours, solid, kPivotFactor, &pivotStats, cancel);
    } else {
        s.faces = kept;
        const std::vector<SkinFace> made = pivotIntoHoles(
            s.samples, points, neighbours, solid, kPivotFactor, kept, &pivotStats, cancel);
        s.faces.insert(s.faces.end(), made.begin(), made.end());
    }
    neighbours = {};
    t.pivoting += msSince(t0);
    if (isCancelled(cancel))
        return;
    t0 = Clock::now();
    const bool debug = qEnvironmentVariableIsSet("NEREID_SKIN_DEBUG");
    if (debug) {
        const auto r = checkTopology(points.size(), s.faces);
        qInfo("pivot: %zu samples %zu faces seeds %d pivots %d boundary %d pinch %d; topo boundary "
              "%d nmV %d comps %d selfX %d",
              s.samples.size(),
              s.faces.size(),
              pivotStats.seeds,
              pivotStats.pivots,
              pivotStats.boundaryEdges,
              0,
              r.boundaryEdges,
              r.nonManifoldVertices,
              r.components,
              countSelfIntersections(points, s.faces));
    }
    std::vector<Eigen::Vector3d> normals = normalsOf(s.samples);
    const auto fits
        = [&](const Eigen::Vector3d &p0, const Eigen::Vector3d &p1, const Eigen::Vector3d &p2) {
              const Eigen::Vector3d c = (p0 + p1 + p2) / 3;
              return std::abs(solid.distance(c)) <= 0.04 * solid.localRadius(c);
          };
    // A fan centre goes onto the solid, as a sample that follows it with alpha: onto the
    // nearest primitive, or onto a crease where that point is covered by another primitive or
    // another's surface passes close by (a vertex on the covered part of a surface lies inside
    // the solid).
    std::vector<SkinSample> centres;
    std::vector<Eigen::Vector3d> placed; // every centre of every round
    const auto sitsOnAnother = [&](const Eigen::Vector3d &q, double tolerance) {
        std::uint32_t nearest[1];
        double d2[1];
        if (sampleIndex->nearest(q, 1, nearest, d2) == 1 && d2[0] < tolerance * tolerance)
            return true;
        return std::any_of(placed.begin(), placed.end(), [&](const Eigen::Vector3d &other) {
            return (other - q).squaredNorm() < tolerance * tolerance;
        });
    };
    const auto placeCentre = [&](const Eigen::Vector3d &p) {
        int prim = -1;
        solid.distance(p, &prim);
        SkinSample c;
        if (prim < 0) {
            c = s.samples.front();
        } else {
            c = primitiveSample(solid, prim, p, resolution);
            const double reach = 2 * (c.position - p).norm() + c.spacing;
            SkinSample uncovered;
            if (sampleNear(solid, p, reach, resolution, &uncovered))
                c = uncovered;
            // Still inside another primitive (p lay deep in the solid, by a corner where no
            // crease point is clear of a third): onto the surface of the one that covers it,
            // and so on out, if the point stays as near p.
            else if (const auto out = hopOutOfSolid(solid, c, p, reach, resolution))
                c = *out;
            // Two corners of neighbouring holes may snap onto one crease point, or onto a
            // sample already there: a second vertex in the same place makes a flat fin of two
            // faces back to back. The plain point of the primitive instead.
            if (sitsOnAnother(c.position, 0.05 * c.spacing)) {
                SkinSample plain = primitiveSample(solid, prim, p, resolution);
                if (const auto out = hopOutOfSolid(solid, plain, p, reach, resolution))
                    c = *out;
            }
        }
        centres.push_back(c);
        placed.push_back(c.position);
        return c.position;
    };
    const size_t pivoted = s.faces.size();
    const size_t pivotedPoints = points.size();
    HoleStats holes = closeHoles(points, s.faces, 8, &normals, fits, placeCentre, &*sampleIndex);
    s.samples.insert(s.samples.end(), centres.begin(), centres.end());
    // Repair: where a filled hole cuts through the mesh, open it wider (the crossing faces and
    // every face touching them) and close it again; a few rounds. The first looks for crossings
    // of the faces at the holes' rims (in 931 builds of the tests' meshes, each of their 4 347
    // crossing pairs had one), or with searchEverywhere of every face; the later ones, of the
    // faces the last one made.
    size_t firstNew = pivoted;
    for (int round = 0; round < 3; ++round) {
        std::vector<std::pair<int, int>> crossings;
        if (round > 0)
            crossings = crossingsOf(points, s.faces, firstNew, &*sampleIndex);
        else if (!kept.empty())
            crossings = crossingsOf(points, s.faces, kept.size(), &*sampleIndex);
        else if (searchEverywhere)
            crossings = findSelfIntersections(points, s.faces, 100000);
        else
            crossings = crossingsOf(points,
                                    s.faces,
                                    facesAtRims(s.faces, holes.rims, pivotedPoints, points.size()),
                                    &*sampleIndex);
        if (crossings.empty())
            break;
        std::vector<char> badVertex(points.size(), 0);
        for (const auto &[f, g] : crossings)
            for (int face : {f, g})
                for (int v : s.faces[size_t(face)])
                    badVertex[size_t(v)] = 1;
        std::erase_if(s.faces, [&](const SkinFace &f) {
            return badVertex[size_t(f[0])] || badVertex[size_t(f[1])] || badVertex[size_t(f[2])];
        });
        firstNew = s.faces.size();
        normals.resize(points.size());
        for (size_t i = 0; i < s.samples.size(); ++i)
            normals[i] = s.samples[i].normal;
        centres.clear();
        const HoleStats again
            = closeHoles(points, s.faces, 8, &normals, fits, placeCentre, &*sampleIndex);
        s.samples.insert(s.samples.end(), centres.begin(), centres.end());
        holes.loops += again.loops;
        holes.unclosed = again.unclosed;
    }
    if (debug) {
        const auto r = checkTopology(points.size(), s.faces);
        qInfo("close: loops %d added %d removed %d unclosed %d fans %d; boundary %d nmV %d "
              "selfX %d",
              holes.loops,
              holes.facesAdded,
              holes.removedPieces,
              holes.unclosed,
              holes.fans,
              r.boundaryEdges,
              r.nonManifoldVertices,
              countSelfIntersections(points, s.faces));
    }
    sampleIndex.reset();
    // Where pivoting or hole closing left the mesh coarse or off the solid, refine it there.
    t.closing += msSince(t0);
    t0 = Clock::now();
    if (holes.unclosed == 0) {
        // A patch goes into a mesh refined already: the faces kept round it are split again
        // only where the patch's changes reach them. Refined anew after every mend, they were
        // split anew each time: creature 1 of 30 balls (independent radii) grew from 15 052 to
        // 26 906 faces over four mends in 4.8 s; now 18 332 faces in 2.5 s, and it meets the
        // bounds. Meshes meeting every bound: 30 balls (seeds 1-40, pose 0) 34 -> 36 of 40,
        // independent radii 0-99 177 -> 178 of 178; the same on the other sets.
        const std::vector<char> settled
            = kept.empty() ? std::vector<char>{} : facesAmong(s.faces, kept);
        const RefineStats refined = refineMesh(solid,
                                               s.samples,
                                               points,
                                               s.faces,
                                               resolution,
                                               cancel,
                                               settled.empty() ? nullptr : &settled);
        if (debug)
            qInfo("refine: inserted %d left off %d splits %d moves %d flips %d rejected %d",
                  refined.inserted,
                  refined.leftOff,
                  refined.splits,
                  refined.moves,
                  refined.flips,
                  refined.rejected);
    }
    // A piece cut off in closing or refining (a doubled triangle, say) encloses nothing.
    removeTinyPieces(s.faces, points.size(), 8);
    t.refinement += msSince(t0);
    t0 = Clock::now();
    s.holes = holes.loops;
    s.ok = holes.unclosed == 0;
    keepUsedSamples(s);
    t.closing += msSince(t0);
}

// Samples the solid's surface at its alpha, spreads the samples out and meshes them.
Surface meshSurface(SkinSolid &solid,
                    double resolution,
                    SkinTimings &t,
                    const std::atomic<bool> *cancel,
                    bool searchEverywhere = false)
{
    Surface s;
    auto t0 = Clock::now();
    s.samples = sampleSurface(solid, resolution, cancel);
    t.sampling += msSince(t0);
    if (isCancelled(cancel))
        return s;
    t0 = Clock::now();
    relaxSamples(solid, s.samples, kRepulsionRounds);
    t.repulsion += msSince(t0);
    meshSamples(solid, s, resolution, t, cancel, searchEverywhere);
    return s;
}

// The smallest angle of any face, in degrees: the largest of their smallest angles' cosines,
// taken back once (an acos per face cost the octopus 2.6 ms). The centres of the faces with an
// angle under `bound` (radians) go into `slivers`.
double smallestAngleDegrees(const std::vector<Eigen::Vector3d> &points,
                            const std::vector<SkinFace> &faces,
                            double bound,
                            std::vector<Eigen::Vector3d> *slivers)
{
    const double boundCosine = std::cos(bound);
    double cosine = -1;
    for (const SkinFace &f : faces) {
        const Eigen::Vector3d &a = points[size_t(f[0])], &b = points[size_t(f[1])],
                              &c = points[size_t(f[2])];
        const double own = smallestAngleCosine(a, b, c);
        cosine = std::max(cosine, own);
        if (own > boundCosine)
            slivers->push_back((a + b + c) / 3);
    }
    return std::acos(cosine) * 180 / std::numbers::pi;
}

// Renumbers the vertices the faces use from 0 and drops the rest: the pieces removed and the
// edges collapsed leave vertices no face uses, which the output would carry as isolated points.
void dropUnusedVertices(std::vector<SkinSample> &samples,
                        std::vector<Eigen::Vector3d> &points,
                        std::vector<SkinFace> &faces)
{
    Q_ASSERT(samples.size() == points.size());
    std::vector<int> remap(points.size(), -1);
    for (const SkinFace &f : faces)
        for (int v : f)
            remap[size_t(v)] = 0;
    size_t used = 0;
    for (size_t v = 0; v < points.size(); ++v)
        if (remap[v] == 0) {
            remap[v] = int(used);
            samples[used] = samples[v];
            points[used] = points[v];
            ++used;
        }
    if (used == points.size())
        return;
    samples.resize(used);
    points.resize(used);
    for (SkinFace &f : faces)
        for (int &v : f)
            v = remap[size_t(v)];
}

// Fills `mesh` (empty) with a surface; returns how many of its faces OpenMesh took.
// `closedManifold`: the faces are known to form a closed 2-manifold (a faster way in).
size_t fillOutput(SkinTriMesh &mesh,
                  const Surface &surface,
                  const std::vector<Eigen::Vector3d> &points,
                  bool closedManifold)
{
    return fillTriMesh(mesh, points, normalsOf(surface.samples), surface.faces, closedManifold);
}

// buildSkin() with the solid where it is.
SkinMesh buildSkinInPlace(const SkinInput &input,
                          const SkinOptions &asked,
                          const std::atomic<bool> *cancel,
                          const ProvisionalSkin &provisional)
{
    const auto start = Clock::now();
    SkinOptions options = asked;
    options.resolution = std::max(asked.resolution, kCoarsestResolution);
    SkinMesh out;
    out.resolution = options.resolution;
    SkinSolid solid(input, 1.0);
    out.targetVolume = solid.targetVolume();
    const bool valid = std::all_of(input.balls.begin(), input.balls.end(), [](const SkinBall &b) {
        return b.center.allFinite() && std::isfinite(b.radius) && b.radius > 0;
    });
    if (solid.ballCount() == 0 || !valid)
        return out; // nothing to skin (or not a pose): empty, not watertight

    double alpha
        = options.preserveVolume
              ? (options.alphaHint > 0 ? options.alphaHint : (input.links.empty() ? 1.0 : 0.9))
              : std::clamp(options.alpha, 1e-3, 1.0);
    Surface surface;
    std::vector<Eigen::Vector3d> points;
    std::vector<Eigen::Vector3d> ballCentres;
    for (const SkinBall &b : input.balls)
        ballCentres.push_back(b.center);
    if (options.preserveVolume && options.alphaHint <= 0 && !input.links.empty()) {
        // First guess of alpha from the solid's own volume (no mesh yet), so the mesh is
        // sampled close to the alpha it will end at. The mesh encloses 0.1 to 0.6% more than
        // the solid (its samples' lift), so the guess is 0.05 to 0.2% high on the built-in
        // creatures: far inside kRemeshAlphaChange.
        alpha = guessAlpha(solid, out.targetVolume);
        out.timings.estimate = msSince(start);
    }
    std::optional<Surface> kept;
    // Set when out.mesh holds the current surface (filled beside its verdict): the faces it took.
    std::optional<size_t> filled;
    const auto forgetFilled = [&] {
        if (filled)
            out.mesh = SkinTriMesh();
        filled.reset();
    };
    std::vector<Eigen::Vector3d> keptPoints;
    Verdict keptVerdict; // of `kept`
    // Completes `m` with a surface at alpha `a`: its figures and, unless `took` says it was
    // filled beside the checks, its OpenMesh mesh.
    const auto complete = [&](SkinMesh &m,
                              const Surface &s,
                              const std::vector<Eigen::Vector3d> &p,
                              double a,
                              std::optional<size_t> took) {
        m.alpha = a;
        m.holesClosed = s.holes;
        m.sampleCount = int(s.samples.size());
        m.volume = enclosedVolume(p, s.faces);
        const auto t0 = Clock::now();
        if (!took)
            took = fillOutput(m.mesh, s, p, m.watertight);
        if (*took != s.faces.size())
            m.watertight = false; // OpenMesh refused a non-manifold face
        m.timings.output = msSince(t0);
        m.ms = msSince(start);
    };
    // Sampling density of each pass relative to the asked resolution: the second pass re-meshes
    // at the alpha found; while no pass has given a verified mesh within the stand-off bound,
    // the others try a slightly different sampling, which moves the samples off whatever
    // configuration defeated the first (the last two: meshes meeting every bound, of creatures
    // with independent radii 0-399, 625 -> 637 of 713).
    constexpr std::array<double, 6> kPassResolution{1.0, 1.0, 1.08, 0.93, 1.04, 0.96};
    // Where a verified mesh still misses the bounds after them, one more pass at the asked
    // resolution samples the primitives near where each pass missed more finely (detail()).
    // Meshes meeting every bound: the built-in creatures' frames built from scratch 190 -> 194 of
    // 197 and chained 96 -> 100 of 101, seeds 300-1299 1 779 -> 1 784 of 1 792, independent radii
    // 0-399 669 -> 673 of 715. Finer from the first miss on instead traded as many away as it won
    // (the perturbed passes mend most misses of small creatures, and better).
    constexpr std::size_t kDetailPass = kPassResolution.size();
    // A detail pass that still misses is followed by one more, finer again where it missed: the
    // jellyfish's frame 1 at resolution 0.5 went from 0.23 local radii off (bound 0.2) to 0.08,
    // and independent radii 1300-1699 meeting every bound 755 -> 760 of 800.
    constexpr int kDetailPasses = 2;
    // A mesh still beyond the bounds after the passes is mended where it misses up to this many
    // times: each time meshed again round the points where it misses (a patch) and, if that
    // does not bring it nearer, refined there (refineWhereOff()). Meshes meeting every bound, of
    // the creatures with independent radii: seeds 1300-1699 773 -> 785 of 800 and 0-99 196 -> 198
    // of 200, against refining alone twice; and of 15 creatures of 60 balls each, 5 -> 11. (With
    // the fresh samples chosen by their distance alone, refining first and then a patch met 10;
    // patches alone 7; two rounds instead of four, 1300-1499 395 -> 393 of 400; six instead of
    // four, 1300-1699 708 -> 709 of 711, where the fourth had met the distance bound but for a
    // sliver.)
    constexpr int kMends = 6;
    // Where neither brings it nearer, a patch with holes this many times as wide: 1300-1699
    // 785 -> 788 of 800, 0-99 198 of 200 either way, the 60-ball creatures 11 -> 12 of 15 (0.6
    // times as wide: 11).
    constexpr double kWiderPatch = 1.5;
    // Where that fails too, patches sampled this many times finer there, in turn, until one is
    // kept. Most of the large creatures' misses are narrow gaps between parts that share no
    // ball, which the pivoting ball bridges unless the samples there are far finer than a
    // mend's. Meshes meeting every bound: 30 balls (seeds 1-40, pose 0) 36 -> 39 of 40, 60 balls
    // (independent radii, seeds 1-15) 9 -> 10 and (random, seeds 0-14) 14 -> 15, independent
    // radii 200-299 175 -> 177 of 180. Each step alone mended some of the large ones (3: two,
    // 4.5: three, 6: two). Only a mesh every other mend left beyond the bounds gets here, so the
    // rest keep their meshes.
    constexpr std::array<double, 3> kFinerPatches{3, 4.5, 6};
    // Where every mend is taken back, the first this many of them (a patch, a refining mend, a
    // wider patch) are tried as the first of two steps.
    constexpr std::size_t kTwoStepWays = 3;
    // A refining mend after the passes may leave at most this many times the faces of the mesh
    // the mends began on. It refines the whole mesh again, and the mends of creature 278 of the
    // independent radii (9 balls, second pose) left it 355 226 faces where the first step of a
    // two-step mend was a refining one (13 282 without two-step mends). (Twice: 241
    // and 3117 at pose 1 missed, whose refining mends had met the bound with 8 501 splits of
    // 10 306 faces. A patch grows the mesh only where it patches.)
    constexpr double kMostMendGrowth = 3;
    // A first pass that misses the bounds by at most this factor is mended before any other
    // pass: the eel's first pass misses by 0.6% (0.0503 local radii), and a mend took it from
    // 245 to 126 ms, 0.021 / 0.024 local radii off, where sampling again at 1.08 met the bound
    // too. Independent radii 1300-1699 met every bound as often as with mends at the end alone
    // (770 of 800); run side by side on 1300-1399, their mean build took the same time.
    constexpr double kNearMiss = 1.2;
    std::vector<std::vector<Eigen::Vector3d>> missesByPass;
    int detailPasses = 0; // begun so far
    // The verdict on `surface` (sampled at `alpha`, meshed and refined): alpha found by the
    // volume search, then the checks that make it a closed, unpinched, sliver-free manifold, and
    // the measures of how far it misses the bounds. False if cancelled.
    const bool debug = qEnvironmentVariableIsSet("NEREID_SKIN_DEBUG");
    Verdict verdict;
    // `mended`: the samples are where a mend left them, to be searched again only if the
    // volume moved out of tolerance (placing them anew would take back the partial moves that
    // uncovered vertices made, and the faces mended around them would cross).
    const auto judge = [&](std::size_t pass, double passResolution, bool mended) -> bool {
        auto t0 = Clock::now();
        points.resize(surface.samples.size());
        for (size_t i = 0; i < surface.samples.size(); ++i)
            points[i] = surface.samples[i].position;
        verdict.found = alpha;
        verdict.slivers.clear();
        if (options.preserveVolume && !surface.faces.empty()
            && !(mended
                 && std::abs(enclosedVolume(points, surface.faces) - out.targetVolume)
                        <= kVolumeTolerance * out.targetVolume)) {
            const AlphaSearch search = searchAlpha(solid,
                                                   surface.samples,
                                                   surface.faces,
                                                   out.targetVolume,
                                                   points,
                                                   kVolumeTolerance,
                                                   1.1,
                                                   cancel);
            verdict.found = search.alpha;
        }
        out.timings.volume += msSince(t0);
        if (isCancelled(cancel))
            return false;
        t0 = Clock::now();
        // Vertices the search left inside the solid (a crease point a third primitive covers at
        // the smaller alpha) go out onto its surface.
        uncoverVertices(solid, surface.samples, points, surface.faces, passResolution);
        std::vector<int> origin;
        const std::vector<Eigen::Vector3d> normals = normalsOf(surface.samples);
        splitPinchedVertices(points, surface.faces, &origin, &normals);
        for (int o : origin)
            surface.samples.push_back(surface.samples[size_t(o)]);
        // Once the pinches are split, the pieces they held on go, since each piece of the solid
        // holds a ball's centre and these hold none: a doubled triangle, a bubble turned inside
        // out in a crease (the jellyfish's frame 11 chained from frame 10: eight faces), a blob
        // of a small ball's cap (creature 1467 of the independent radii at pose 1), a tent of six
        // faces over a crease (the jellyfish's frame 3 at resolution 0.5). Their vertices are
        // samples of the solid no face uses now: how far the mesh passes from them is measured
        // with the others (the bubble of creature 241 lined a pit a local radius deep).
        std::vector<int> cutOff;
        removeStrayPieces(points, surface.faces, ballCentres, &cutOff);
        for (int v : cutOff) {
            surface.missed.push_back(surface.samples[size_t(v)]);
            surface.missed.back().position = points[size_t(v)];
        }
        // With each sheet on its own vertex, the slivers left in pockets there can go: first
        // where the vertices taken out stay near the faces taking their place, then the rest.
        collapseSlivers(points, surface.faces, kCollapseAngle, [&](int v) {
            SkinSample at = surface.samples[size_t(v)];
            at.position = points[size_t(v)];
            return kCollapseKeepWithin * standOffBoundAt(options.resolution)
                   * sampleRadius(solid, at);
        });
        collapseSlivers(points, surface.faces, kCollapseAngle);
        dropUnusedVertices(surface.samples, points, surface.faces);
        // The verdict's topology first. Where it holds, how far the mesh misses the issue's
        // bounds: its vertices and faces' centres off the solid (on every core); then, handed
        // out to the cores as they come free, the self-intersection search, after it how far the
        // mesh passes from the samples of the solid no face uses and its thinnest triangle, the
        // OpenMesh mesh (the output if this pass's mesh is the one returned), and in parts how
        // far the mesh passes from the solid beside its creases (where it may cut across a
        // valley); last, how far it passes from the wide ends of flaring cones (where thin cones
        // leave a big ball together: the eel at resolution 0.5 met its bound on 4 of 10 frames
        // without that measure, 10 with it).
        // Together they say how far it misses the bounds (boundsMiss(); the angle counts
        // too since with it seeds 300-1299 meeting both went 1 776 -> 1 779 of 1 792, none left
        // under 5 degrees where a cap of 0.7 was, and independent radii 0-399 662 -> 669 of 715).
        // They also keep the points where the mesh misses the bound (for the detail pass).
        out.watertight = surface.ok && verifyWatertight(points, surface.faces, false);
        forgetFilled();
        double strays = 0, missed = 0, minAngle = 0;
        const double bound = standOffBoundAt(options.resolution);
        OffBound offThere{bound, {}}, offHere{bound, {}};
        if (out.watertight) {
            strays = worstStandOff(solid, points, surface.faces, &offThere);
            std::optional<FaceGrid> grid; // shared by the two measures beside the creases
            CreaseGapMeasure creases(solid, surface.samples, points, surface.faces, &grid);
            const std::size_t parts = creases.partCount();
            std::vector<double> creaseGap(parts, strays);
            std::vector<OffBound> creaseOff(parts, OffBound{bound, {}});
            const bool search = options.checkSelfIntersections;
            parallelTasks(2 + parts, [&](std::size_t task, int) {
                if (task == 0) {
                    if (search)
                        out.watertight = findSelfIntersections(points, surface.faces, 1).empty();
                    missed
                        = worstMissedSample(solid, surface.missed, points, surface.faces, &offHere);
                    minAngle = smallestAngleDegrees(
                        points, surface.faces, kCollapseAngle, &verdict.slivers);
                } else if (task == 1) {
                    if (search)
                        filled = fillOutput(out.mesh, surface, points, true);
                } else {
                    const std::size_t part = task - 2;
                    creaseGap[part] = creases.measure(part, strays, &creaseOff[part]);
                }
            });
            for (std::size_t part = 0; part < parts; ++part) {
                strays = std::max(strays, creaseGap[part]);
                offThere.points.insert(offThere.points.end(),
                                       creaseOff[part].points.begin(),
                                       creaseOff[part].points.end());
            }
            strays = worstFlaringConeGap(solid, points, surface.faces, strays, &offThere, &grid);
        }
        double standOff = std::max(strays, missed);
        if (debug)
            qInfo(
                "pass %zu: alpha %.5f, resolution %.3f, strays %.4f, missed %.4f (%zu), angle %.2f",
                pass,
                verdict.found,
                passResolution,
                strays,
                missed,
                surface.missed.size(),
                minAngle);
        if (!out.watertight) {
            standOff = std::numeric_limits<double>::infinity();
            minAngle = 0;
        }
        verdict.standOff = standOff;
        verdict.minAngle = minAngle;
        verdict.miss = boundsMiss(standOff, minAngle, options.resolution);
        verdict.anglesMissMost = kAngleBound / std::max(minAngle, 1e-9)
                                 > standOff / standOffBoundAt(options.resolution);
        verdict.off = std::move(offThere.points);
        verdict.off.insert(verdict.off.end(), offHere.points.begin(), offHere.points.end());
        out.timings.checks += msSince(t0);
        return true;
    };
    // Mends `surface` where the measures found it beyond the bounds, at the alpha the search
    // found for it, and judges it again. Refining, the mesh refines in place there
    // (refineWhereOff()) for a fraction of a pass's time. Patching, holes are cut round those
    // points and meshed again over samples drawn finer there (cutPatches(), pivotIntoHoles()):
    // the rest of the mesh stays as it is, where a pass would sample it all again and, on a
    // large creature, miss somewhere else. The mend is kept if it verifies and misses by less
    // (or, with `keepVerified`, if it verifies at all), and taken back otherwise.
    enum class Mend { Kept, TakenBack, Cancelled };
    enum class MendBy { Refining, Patching };
    // The most faces a refining mend may leave: see kMostMendGrowth.
    std::size_t mostFaces = std::numeric_limits<std::size_t>::max();
    // What a mend changes, to be given back if it is taken back.
    struct Mendable
    {
        Surface surface;
        std::vector<Eigen::Vector3d> points;
        Verdict verdict;
        int mends = 0;
    };
    const auto keep = [&] { return Mendable{surface, points, verdict, out.mends}; };
    const auto giveBack = [&](Mendable &kept) {
        forgetFilled();
        surface = std::move(kept.surface);
        points = std::move(kept.points);
        verdict = std::move(kept.verdict);
        out.mends = kept.mends;
        out.watertight = true;
    };
    const auto mend = [&](std::size_t index,
                          MendBy by,
                          double reachFactor = 1,
                          double detailStep = kDetailStep,
                          bool keepVerified = false) {
        Mendable before = keep();
        const Verdict &beforeVerdict = before.verdict;
        const double sampledAt = alpha;
        alpha = verdict.found;
        solid.setAlpha(verdict.found);
        for (size_t i = 0; i < surface.samples.size(); ++i)
            surface.samples[i].position = points[i];
        const auto t0 = Clock::now();
        RefineStats mended;
        if (by == MendBy::Refining) {
            mended = refineWhereOff(solid,
                                    surface.samples,
                                    points,
                                    surface.faces,
                                    verdict.mendAt(),
                                    options.resolution,
                                    cancel);
            removeTinyPieces(surface.faces, points.size(), 8);
            keepUsedSamples(surface);
            out.timings.refinement += msSince(t0);
        } else {
            PatchCut cut = cutPatches(solid,
                                      surface.samples,
                                      points,
                                      surface.faces,
                                      verdict.mendAt(),
                                      options.resolution,
                                      cancel,
                                      reachFactor,
                                      detailStep);
            out.timings.sampling += msSince(t0);
            if (isCancelled(cancel)) {
                alpha = sampledAt;
                return Mend::Cancelled;
            }
            Surface patched;
            patched.samples = surface.samples;
            patched.samples.insert(patched.samples.end(), cut.fresh.begin(), cut.fresh.end());
            patched.missed = surface.missed;
            if (debug)
                qInfo("patch: kept %zu of %zu faces, %zu fresh samples",
                      cut.kept.size(),
                      surface.faces.size(),
                      cut.fresh.size());
            meshSamples(solid, patched, options.resolution, out.timings, cancel, false, cut.kept);
            surface = std::move(patched);
        }
        forgetFilled();
        const bool judged = judge(index, options.resolution, true);
        alpha = sampledAt;
        if (!judged)
            return Mend::Cancelled;
        if (debug)
            qInfo("mend by %s: at %zu points, inserted %d of %d, splits %d; miss %.3f -> %.3f",
                  by == MendBy::Refining ? "refining" : "patching",
                  beforeVerdict.mendAt().size(),
                  mended.inserted,
                  mended.inserted + mended.leftOff,
                  mended.splits,
                  beforeVerdict.miss,
                  out.watertight ? verdict.miss : std::numeric_limits<double>::infinity());
        if (out.watertight && (verdict.miss < beforeVerdict.miss || keepVerified)
            && (by == MendBy::Patching || surface.faces.size() <= mostFaces)) {
            ++out.mends;
            return Mend::Kept;
        }
        giveBack(before);
        return Mend::TakenBack;
    };
    for (std::size_t pass = 0; pass <= kDetailPass; ++pass) {
        solid.setAlpha(alpha);
        const double passResolution
            = options.resolution * (pass < kDetailPass ? kPassResolution[pass] : 1.0);
        // After a mesh that failed the checks, crossings are looked for over the whole mesh.
        const bool searchEverywhere = pass > 0 && !out.watertight;
        surface = meshSurface(solid, passResolution, out.timings, cancel, searchEverywhere);
        if (isCancelled(cancel)) {
            out.cancelled = true;
            return out;
        }
        if (!judge(pass, passResolution, false)) {
            out.cancelled = true;
            return out;
        }
        // A first pass that misses by a little is mended before anything is sampled again.
        if (pass == 0 && options.retryForBounds && out.watertight && verdict.miss > 1
            && verdict.miss <= kNearMiss && !verdict.off.empty()
            && mend(kDetailPass + 1, MendBy::Refining) == Mend::Cancelled) {
            out.cancelled = true;
            return out;
        }
        // So is any pass whose angles alone miss, round its slivers: creature 3113 of the
        // independent radii kept 0.068 local radii off from another pass, where its second detail
        // pass had met the distance bound with a triangle of 3.2 degrees (now 7.7).
        if (options.retryForBounds && out.watertight && verdict.miss > 1 && verdict.off.empty()
            && !verdict.slivers.empty()
            && mend(kDetailPass + 1, MendBy::Patching) == Mend::Cancelled) {
            out.cancelled = true;
            return out;
        }
        // Missed with points to show where (the detail pass samples finer there).
        const bool missedHere = out.watertight && verdict.miss > 1 && !verdict.off.empty();
        if (missedHere)
            missesByPass.push_back(verdict.off);
        // Sample and pivot again at the alpha found if the mesh failed the checks, or if alpha
        // moved so far that samples drawn there fit the solid better, or if it misses the bounds
        // (by the measures above): a slightly different sampling moves the samples off whatever
        // configuration defeated this one. A verified mesh is never traded for an unverified
        // one, nor for one that misses the bounds further.
        const bool moved = std::abs(verdict.found - alpha) > kRemeshAlphaChange * alpha;
        alpha = verdict.found;
        // The last two passes only for a small surface, where they are cheap: a pass costs in
        // proportion to the samples, and on the jellyfish (20 000) a frame that missed on every
        // pass took 2 s.
        const bool settled = out.watertight && (!moved || pass > 0);
        // A large surface asked for coarser than kCoarsestPerturbed goes from a verified mesh
        // that misses the bounds (once settled at its alpha) straight to the detail pass, which
        // samples the primitives where it missed as finely as resolution 1 does.
        const bool straightToDetail
            = options.resolution < kCoarsestPerturbed && out.watertight && !missesByPass.empty()
              && double(surface.samples.size())
                     >= double(kSmallSurface) * options.resolution * options.resolution;
        const std::size_t passes = straightToDetail ? (settled ? pass + 1 : pass + 2)
                                   : surface.samples.size() < kSmallSurface
                                       ? kPassResolution.size()
                                       : kPassResolution.size() - 2;
        const bool beforeDetail = pass < kDetailPass && pass + 1 >= passes;
        // A detail pass that still misses, with points to refine, may be followed by one more,
        // finer again there.
        const bool detailAgain = pass == kDetailPass && missedHere && detailPasses < kDetailPasses;
        const bool lastPass
            = (pass == kDetailPass && !detailAgain) || (beforeDetail && missesByPass.empty());
        out.standOff = verdict.standOff;
        out.minAngle = verdict.minAngle;
        if (settled && (verdict.miss <= 1 || !options.retryForBounds))
            break;
        // A pass that fails the checks after a verified mesh ends the passes only where they do
        // not retry for the bounds; otherwise the next tries a different sampling as after a miss
        // (creature 368 at pose 1 ended with a miss of 0.27 local radii, its second pass failed).
        if (lastPass || (!out.watertight && kept && !options.retryForBounds)) {
            if (kept && (!out.watertight || keptVerdict.miss < verdict.miss)) {
                surface = std::move(*kept);
                points = std::move(keptPoints);
                alpha = keptVerdict.found;
                out.watertight = true;
                verdict = std::move(keptVerdict);
                out.standOff = verdict.standOff;
                out.minAngle = verdict.minAngle;
                forgetFilled();
            }
            break;
        }
        if (out.watertight && verdict.miss < keptVerdict.miss) {
            if (provisional) {
                SkinMesh shown = out; // with this surface's OpenMesh mesh, where it was filled
                shown.provisional = true;
                complete(shown, surface, points, alpha, filled);
                if (isCancelled(cancel)) {
                    out.cancelled = true;
                    return out;
                }
                provisional(std::move(shown));
            }
            kept = std::move(surface);
            keptPoints = points;
            keptVerdict = verdict;
        }
        const double detailStep
            = straightToDetail ? std::max(kDetailStep, 1 / options.resolution) : kDetailStep;
        if (beforeDetail || detailAgain) {
            // Finer where every pass missed before the first detail pass, where it missed before
            // the next.
            if (detailAgain)
                sampleFinerNear(solid, missesByPass.back(), detailStep);
            else
                for (const auto &misses : missesByPass)
                    sampleFinerNear(solid, misses, detailStep);
            pass = kDetailPass - 1;
            ++detailPasses;
        }
        ++out.remeshes;
        // The second pass re-meshes at a moved alpha; without that it would repeat this one.
        if (pass == 0 && settled)
            ++pass;
    }
    // A verified mesh that still misses the bounds is mended where it misses, while each mend
    // brings it nearer (kMends at most). Where only its angles miss, round its slivers (their
    // mends stopped for want of a point: creature 9 of 60 balls kept a triangle of 4.5 degrees,
    // and 60 balls with independent radii came to meet every bound 10 -> 11 of 15).
    // The ways to mend, in the order they are tried: a patch, a refining mend, a wider patch,
    // then the finer patches.
    struct MendWay
    {
        MendBy by;
        double reach = 1;
        double step = kDetailStep;
    };
    std::vector<MendWay> ways{
        {MendBy::Patching}, {MendBy::Refining}, {MendBy::Patching, kWiderPatch}};
    for (const double step : kFinerPatches)
        ways.push_back({MendBy::Patching, 1, step});
    // Each round tries them in turn until one is kept.
    const auto mendInTurn = [&](std::size_t index, std::size_t count) {
        Mend outcome = Mend::TakenBack;
        for (std::size_t w = 0; w < count && outcome == Mend::TakenBack; ++w)
            outcome = mend(index, ways[w].by, ways[w].reach, ways[w].step);
        return outcome;
    };
    // Where every one was taken back, one of the first kTwoStepWays is kept whatever it misses
    // by, and the mesh it leaves mended in turn where it misses: the two are kept if together
    // they miss by less. A patch often closes the gap it was cut for and leaves a new one at its
    // rim, which a second mend closes.
    const auto mendInTwoSteps = [&](std::size_t index) {
        Mend outcome = Mend::TakenBack;
        for (std::size_t first = 0; first < kTwoStepWays && outcome == Mend::TakenBack; ++first) {
            Mendable before = keep();
            const MendWay &way = ways[first];
            outcome = mend(index, way.by, way.reach, way.step, true);
            if (outcome != Mend::Kept)
                continue;
            if (verdict.miss > 1 && !verdict.mendAt().empty())
                outcome = mendInTurn(index, kTwoStepWays);
            if (outcome != Mend::Cancelled
                && !(out.watertight && verdict.miss < before.verdict.miss)) {
                giveBack(before);
                outcome = Mend::TakenBack;
            }
        }
        return outcome;
    };
    mostFaces = std::size_t(kMostMendGrowth * double(surface.faces.size()));
    for (int round = 0; round < kMends && options.retryForBounds && out.watertight
                        && verdict.miss > 1 && !verdict.mendAt().empty();
         ++round) {
        Mend outcome = mendInTurn(kDetailPass + 1 + size_t(round), ways.size());
        if (outcome == Mend::TakenBack)
            outcome = mendInTwoSteps(kDetailPass + 1 + size_t(round));
        if (outcome == Mend::Cancelled) {
            out.cancelled = true;
            return out;
        }
        if (outcome == Mend::TakenBack)
            break;
        alpha = verdict.found;
        out.standOff = verdict.standOff;
        out.minAngle = verdict.minAngle;
    }
    complete(out, surface, points, alpha, filled);
    return out;
}

// Where to build the skin of `input` from: the centre of the balls' box when the creature lies
// farther from the origin than its own size, else the origin. The pipeline's sums of products of
// coordinates lose digits as the coordinates grow, so far away it works about that centre.
Eigen::Vector3d localOrigin(const SkinInput &input)
{
    if (input.balls.empty())
        return Eigen::Vector3d::Zero();
    Eigen::Vector3d lo, hi;
    ballsBox(input.balls, &lo, &hi);
    const Eigen::Vector3d centre = (lo + hi) / 2;
    if (!centre.allFinite() || !liesFarFromOrigin(lo, hi))
        return Eigen::Vector3d::Zero();
    return centre;
}

void moveBy(SkinMesh &skin, const Eigen::Vector3d &offset)
{
    const SkinTriMesh::Point by(offset.x(), offset.y(), offset.z());
    for (const auto v : skin.mesh.vertices())
        skin.mesh.point(v) += by;
}

} // namespace

SkinMesh buildSkin(const SkinInput &input,
                   const SkinOptions &options,
                   const std::atomic<bool> *cancel,
                   const ProvisionalSkin &provisional)
{
    const Eigen::Vector3d origin = localOrigin(input);
    if (origin.isZero())
        return buildSkinInPlace(input, options, cancel, provisional);
    SkinInput local = input;
    for (SkinBall &b : local.balls)
        b.center -= origin;
    ProvisionalSkin moved;
    if (provisional)
        moved = [&](SkinMesh shown) {
            moveBy(shown, origin);
            provisional(std::move(shown));
        };
    SkinMesh out = buildSkinInPlace(local, options, cancel, moved);
    moveBy(out, origin);
    return out;
}

} // namespace nereid
