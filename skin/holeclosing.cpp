#include "skin/holeclosing.h"

#include "skin/facegrid.h"
#include "skin/meshchecks.h"
#include "skin/parallel.h"
#include "skin/pointindex.h"
#include "skin/unionfind.h"
#include "skin/vertexedgemap.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>
#include <numeric>
#include <span>
#include <unordered_map>
#include <utility>

namespace nereid {

namespace {

using Vec = Eigen::Vector3d;

// Vertices per block handed to a thread when pinched vertices are looked for.
constexpr size_t kPinchScanBlock = 4096;

// The directed edges of the faces, each with the third corner of its face: a -> b of face
// (a, b, c) holds c, so the faces around a vertex can be walked.
using FaceEdges = VertexEdgeMap<7>;

// Adds face (a, b, c) and its edges.
void addFace(std::vector<SkinFace> &faces, FaceEdges &edges, int a, int b, int c)
{
    faces.push_back({a, b, c});
    edges.insert(a, b, c);
    edges.insert(b, c, a);
    edges.insert(c, a, b);
}

// Steps around a vertex of a fan before a walk gives up (a fan is a few dozen faces at most;
// the bound only stops a walk that a non-manifold edge would send round in circles).
constexpr int kMaxFanSteps = 256;

// At a pinched vertex v (faces of two or more fans meet there, so several hole edges leave it,
// listed in `leaving`), the one that goes on along the hole the walk arrived on from `prev`. The
// faces round v from edge v -> prev (one fan) end at a hole edge v -> t on the fan's far side,
// which borders another hole; of the other leaving edges, the one first met turning clockwise
// (seen from outside) from prev. Taking any leaving edge could walk along a ring of pinched
// vertices: where pivoting left a band of triangular holes round a thin tentacle, the walk went
// round the ring and its fill capped the tube (the jellyfish at resolution 0.5: all eight
// tentacles cut off, each a closed piece of its own).
int nextOnHole(int prev,
               int v,
               const std::vector<int> &leaving,
               const FaceEdges &edges,
               const std::vector<Vec> &points)
{
    int sameFan = -1;
    Vec normal = Vec::Zero();
    const Vec &pv = points[size_t(v)];
    for (int u = prev, step = 0; step < kMaxFanSteps; ++step) {
        const int *third = edges.find(v, u);
        if (!third)
            break;
        normal += (points[size_t(u)] - pv).cross(points[size_t(*third)] - pv);
        if (!edges.contains(v, *third)) {
            sameFan = *third;
            break;
        }
        u = *third;
    }
    const Vec toPrev = points[size_t(prev)] - pv;
    int best = -1;
    double bestAngle = 0;
    for (int next : leaving) {
        if (next == sameFan)
            continue;
        // Clockwise about the normal from prev to next, in [0, 2 pi).
        const Vec toNext = points[size_t(next)] - pv;
        double angle
            = -std::atan2(toPrev.cross(toNext).dot(normal), toPrev.dot(toNext) * normal.norm());
        if (angle < 0)
            angle += 2 * std::numbers::pi;
        if (best < 0 || angle < bestAngle) {
            best = next;
            bestAngle = angle;
        }
    }
    return best >= 0 ? best : leaving.front();
}

// Simple closed loops of missing directed edges (each hole edge v->u where u->v is a face edge
// without a twin), split at repeated vertices. At a pinched vertex the walk goes on along the
// same hole (nextOnHole()).
std::vector<std::vector<int>> holeLoops(const std::vector<SkinFace> &faces,
                                        const FaceEdges &edges,
                                        const std::vector<Vec> &points)
{
    std::unordered_multimap<int, int> out; // hole edges by start vertex
    for (const auto &f : faces)
        for (int i = 0; i < 3; ++i) {
            const int u = f[size_t(i)];
            const int v = f[size_t((i + 1) % 3)];
            if (!edges.contains(v, u))
                out.emplace(v, u);
        }
    std::vector<std::vector<int>> loops;
    std::vector<int> leaving;
    while (!out.empty()) {
        auto it = out.begin();
        const int start = it->first;
        std::vector<int> walk{start};
        int prev = start;
        int cur = it->second;
        out.erase(it);
        bool closed = true;
        while (cur != start) {
            walk.push_back(cur);
            const auto [first, last] = out.equal_range(cur);
            if (first == last) {
                closed = false;
                break;
            }
            auto chosen = first;
            if (std::next(first) != last) {
                leaving.clear();
                for (auto e = first; e != last; ++e)
                    leaving.push_back(e->second);
                const int next = nextOnHole(prev, cur, leaving, edges, points);
                while (chosen->second != next)
                    ++chosen;
            }
            prev = cur;
            cur = chosen->second;
            out.erase(chosen);
        }
        if (!closed)
            continue;
        // Split the closed walk at repeated vertices into simple loops.
        std::vector<int> stack;
        std::unordered_map<int, size_t> pos;
        for (int v : walk) {
            auto p = pos.find(v);
            if (p != pos.end()) {
                std::vector<int> sub(stack.begin() + long(p->second), stack.end());
                for (size_t k = p->second + 1; k < stack.size(); ++k)
                    pos.erase(stack[k]);
                stack.resize(p->second + 1);
                if (sub.size() >= 3)
                    loops.push_back(std::move(sub));
            } else {
                pos.emplace(v, stack.size());
                stack.push_back(v);
            }
        }
        if (stack.size() >= 3)
            loops.push_back(std::move(stack));
    }
    return loops;
}

// Does a candidate face lie on the surface? Where does a new point go (onto the surface)?
using FaceFits = std::function<bool(const Vec &, const Vec &, const Vec &)>;
using PlacePoint = std::function<Vec(const Vec &)>;

// Faces near a point, for rejecting ears that would cut through the mesh.
struct Neighbourhood
{
    const std::vector<Vec> &points;
    const std::vector<SkinFace> &faces;
    std::unique_ptr<PointIndex> ownIndex; // when the caller has none
    const PointIndex &index;
    // The faces of each vertex as a list threaded through the faces' corners (corner 3f + k is
    // corner k of face f): a vector per vertex cost an allocation each.
    std::vector<int> lastCorner; // per vertex, or -1
    std::vector<int> nextCorner; // per corner: the same vertex's previous corner, or -1
    std::vector<std::pair<std::uint32_t, double>> found;

    Neighbourhood(const std::vector<Vec> &p,
                  const std::vector<SkinFace> &f,
                  const PointIndex *sharedIndex)
        : points(p)
        , faces(f)
        , ownIndex(sharedIndex ? nullptr : std::make_unique<PointIndex>(p))
        , index(sharedIndex ? *sharedIndex : *ownIndex)
        , lastCorner(p.size(), -1)
    {
        nextCorner.reserve(3 * f.size() + 64);
        for (size_t i = 0; i < f.size(); ++i)
            added(int(i));
    }
    void added(int face)
    {
        nextCorner.resize(3 * size_t(face) + 3, -1);
        for (int k = 0; k < 3; ++k) {
            const size_t v = size_t(faces[size_t(face)][size_t(k)]);
            if (v >= lastCorner.size())
                lastCorner.resize(v + 1, -1);
            const int corner = 3 * face + k;
            nextCorner[size_t(corner)] = lastCorner[v];
            lastCorner[v] = corner;
        }
    }
    // Calls f(face) for every face of vertex v.
    template<typename F>
    void forFacesOf(std::uint32_t v, F &&f) const
    {
        for (int c = v < lastCorner.size() ? lastCorner[v] : -1; c >= 0; c = nextCorner[size_t(c)])
            f(c / 3);
    }
    // Would face (a, b, c) cross an existing face?
    bool crosses(int a, int b, int c)
    {
        const Vec &pa = points[size_t(a)], &pb = points[size_t(b)], &pc = points[size_t(c)];
        const Vec centre = (pa + pb + pc) / 3;
        const double reach
            = 1.5 * std::max({(pa - centre).norm(), (pb - centre).norm(), (pc - centre).norm()});
        index.radius(centre, reach, found);
        const SkinFace ear{a, b, c};
        bool hit = false;
        for (const auto &[v, d2] : found) {
            forFacesOf(
                v, [&](int f) { hit = hit || trianglesIntersect(points, ear, faces[size_t(f)]); });
            if (hit)
                return true;
        }
        return false;
    }
};

// An ear whose new edge would be longer than this many of the loop's mean edge gets a new point
// instead (see fillLoop)...
constexpr double kLongEar = 2.5;
// ...at most this many per edge of the loop, plus this many times the square of its edge count
// (a round hole of n edges holds about n^2 / 11 points spaced like its boundary).
constexpr double kAddedPerLoopEdge = 2;
constexpr double kAddedPerSquare = 0.1;

// Fills one simple loop by ear clipping (advancing into it with new points from `place`, if
// given); false if it got stuck.
bool fillLoop(std::vector<Vec> &p,
              std::vector<int> &loop,
              std::vector<SkinFace> &faces,
              FaceEdges &edges,
              int *added,
              const std::vector<Vec> *normals,
              const FaceFits &fits,
              Neighbourhood &near,
              const PlacePoint &place)
{
    // Newell normal of the loop: the side the filling faces must face.
    Vec normal = Vec::Zero();
    double perimeter = 0;
    for (size_t i = 0; i < loop.size(); ++i) {
        normal += p[size_t(loop[i])].cross(p[size_t(loop[(i + 1) % loop.size()])]);
        perimeter += (p[size_t(loop[(i + 1) % loop.size()])] - p[size_t(loop[i])]).norm();
    }
    const double meanEdge = perimeter / double(loop.size());
    // Normals of the points added here (beyond `normals`).
    std::vector<Vec> addedNormals;
    const size_t firstAdded = p.size();
    // Points added at most, so the loop surely closes (each ear shortens it by one).
    const double loopEdges = double(loop.size());
    int budget
        = place ? int(kAddedPerLoopEdge * loopEdges + kAddedPerSquare * loopEdges * loopEdges) : 0;
    while (loop.size() > 3) {
        const size_t n = loop.size();
        double bestScore = 1e300;
        size_t best = n;
        for (size_t i = 0; i < n; ++i) {
            const int a = loop[i];
            const int b = loop[(i + 1) % n];
            const int c = loop[(i + 2) % n];
            if (edges.contains(c, a) || edges.contains(a, c))
                continue;
            const Vec &pa = p[size_t(a)];
            const Vec &pb = p[size_t(b)];
            const Vec &pc = p[size_t(c)];
            const Vec tn = (pb - pa).cross(pc - pa);
            const Vec e1 = pa - pb;
            const Vec e2 = pc - pb;
            const double angle = std::atan2(e1.cross(e2).norm(), e1.dot(e2));
            // Prefer ears facing the loop's side, agreeing with the samples' normals, lying on
            // the surface, and with a small opening angle.
            double score = angle + (tn.dot(normal) > 0 ? 0 : 10);
            if (normals) {
                const auto normalOf = [&](int v) -> const Vec & {
                    if (size_t(v) < normals->size())
                        return (*normals)[size_t(v)];
                    if (size_t(v) >= firstAdded && size_t(v) - firstAdded < addedNormals.size())
                        return addedNormals[size_t(v) - firstAdded];
                    return tn; // a point some earlier closing added: the ear agrees with it
                };
                const Vec &na = normalOf(a);
                const Vec &nb = normalOf(b);
                const Vec &nc = normalOf(c);
                if (tn.dot(na) <= 0 || tn.dot(nb) <= 0 || tn.dot(nc) <= 0)
                    score += 20;
            }
            if (fits && score < bestScore && !fits(pa, pb, pc))
                score += 40;
            if (score < bestScore) {
                bestScore = score;
                best = i;
            }
        }
        if (best == n)
            return false;
        // The best ear that does not cut through the mesh (else the best one).
        if (near.crosses(loop[best], loop[(best + 1) % n], loop[(best + 2) % n])) {
            std::vector<std::pair<double, size_t>> ranked;
            for (size_t i = 0; i < n; ++i) {
                const int a = loop[i], b = loop[(i + 1) % n], c = loop[(i + 2) % n];
                if (edges.contains(c, a) || edges.contains(a, c))
                    continue;
                const Vec e1 = p[size_t(a)] - p[size_t(b)], e2 = p[size_t(c)] - p[size_t(b)];
                ranked.emplace_back(std::atan2(e1.cross(e2).norm(), e1.dot(e2)), i);
            }
            std::sort(ranked.begin(), ranked.end());
            for (const auto &[angle, i] : ranked)
                if (!near.crosses(loop[i], loop[(i + 1) % n], loop[(i + 2) % n])) {
                    best = i;
                    break;
                }
        }
        const int a = loop[best];
        const int b = loop[(best + 1) % n];
        const int c = loop[(best + 2) % n];
        // An ear whose new edge would be long for the loop (a wide corner of a big hole) gets a
        // new point of the solid instead, a loop edge's length in from the corner: two faces
        // that advance the loop inwards.
        if (budget > 0 && (p[size_t(c)] - p[size_t(a)]).norm() > kLongEar * meanEdge) {
            const Vec pa = p[size_t(a)], pb = p[size_t(b)], pc = p[size_t(c)];
            const Vec inward = (pa - pb).normalized() + (pc - pb).normalized();
            if (inward.norm() > 1e-6) {
                const Vec target = pb + meanEdge * inward.normalized();
                const int m = int(p.size());
                const Vec pm = place(target);
                const Vec t1 = (pb - pa).cross(pm - pa), t2 = (pb - pm).cross(pc - pm);
                p.push_back(pm);
                addedNormals.push_back((t1 + t2).normalized());
                if (t1.dot(normal) > 0 && t2.dot(normal) > 0 && !near.crosses(a, b, m)
                    && !near.crosses(m, b, c)) {
                    --budget;
                    addFace(faces, edges, a, b, m);
                    near.added(int(faces.size()) - 1);
                    addFace(faces, edges, m, b, c);
                    near.added(int(faces.size()) - 1);
                    *added += 2;
                    loop[(best + 1) % n] = m;
                    continue;
                }
                budget = 0; // the point stays unused: the refiner puts it in (or drops it)
            }
        }
        addFace(faces, edges, a, b, c);
        near.added(int(faces.size()) - 1);
        ++*added;
        loop.erase(loop.begin() + long((best + 1) % n));
    }
    const int a = loop[0], b = loop[1], c = loop[2];
    if (edges.contains(a, b) || edges.contains(b, c) || edges.contains(c, a))
        return false;
    addFace(faces, edges, a, b, c);
    ++*added;
    return true;
}

// The pieces of a mesh: its vertices joined through shared faces.
UnionFind facePieces(const std::vector<SkinFace> &faces, size_t vertexCount)
{
    UnionFind pieces(vertexCount);
    for (const auto &f : faces) {
        pieces.unite(f[0], f[1]);
        pieces.unite(f[0], f[2]);
    }
    return pieces;
}

// How many times the faces wind around p: 1 inside a closed outward surface, 0 outside, -1
// inside one turned inside out (the solid angles of the faces seen from p, over 4 pi; Van
// Oosterom and Strackee's formula).
double windingNumber(const std::vector<Vec> &points, std::span<const SkinFace> faces, const Vec &p)
{
    double total = 0;
    for (const SkinFace &f : faces) {
        const Vec a = points[size_t(f[0])] - p, b = points[size_t(f[1])] - p,
                  c = points[size_t(f[2])] - p;
        const double la = a.norm(), lb = b.norm(), lc = c.norm();
        total += 2
                 * std::atan2(a.dot(b.cross(c)),
                              la * lb * lc + a.dot(b) * lc + a.dot(c) * lb + b.dot(c) * la);
    }
    return total / (4 * std::numbers::pi);
}

} // namespace

int removeTinyPieces(std::vector<SkinFace> &faces, size_t vertexCount, int minFaces)
{
    UnionFind pieces = facePieces(faces, vertexCount);
    std::vector<int> size(vertexCount, 0); // faces per piece, at the piece's root
    for (const auto &f : faces)
        ++size[size_t(pieces.find(f[0]))];
    int removedPieces = 0;
    for (const int n : size)
        if (n > 0 && n < minFaces)
            ++removedPieces;
    if (removedPieces == 0)
        return 0;
    std::erase_if(faces,
                  [&](const SkinFace &f) { return size[size_t(pieces.find(f[0]))] < minFaces; });
    return removedPieces;
}

int removeStrayPieces(const std::vector<Vec> &points,
                      std::vector<SkinFace> &faces,
                      const std::vector<Vec> &ballCentres,
                      std::vector<int> *leftOut)
{
    UnionFind pieces = facePieces(faces, points.size());
    std::vector<int> size(points.size(), 0); // faces per piece, at the piece's root
    for (const auto &f : faces)
        ++size[size_t(pieces.find(f[0]))];
    const int largest = int(std::max_element(size.begin(), size.end()) - size.begin());
    std::unordered_map<int, std::vector<SkinFace>> others; // the other pieces' faces
    for (const auto &f : faces)
        if (const int root = pieces.find(f[0]); root != largest)
            others[root].push_back(f);
    if (others.empty())
        return 0;
    std::vector<char> stray(points.size(), 0); // per root
    std::vector<char> listed(leftOut ? points.size() : 0, 0);
    int removed = 0;
    for (const auto &[root, own] : others) {
        Eigen::AlignedBox3d box;
        for (const SkinFace &f : own)
            for (int v : f)
                box.extend(points[size_t(v)]);
        const bool holdsBall
            = std::any_of(ballCentres.begin(), ballCentres.end(), [&](const Vec &c) {
                  return box.contains(c) && windingNumber(points, own, c) > 0.5;
              });
        if (holdsBall)
            continue;
        stray[size_t(root)] = 1;
        ++removed;
        if (leftOut)
            for (const SkinFace &f : own)
                for (int v : f)
                    if (!std::exchange(listed[size_t(v)], 1))
                        leftOut->push_back(v);
    }
    if (removed > 0)
        std::erase_if(faces, [&](const SkinFace &f) { return stray[size_t(pieces.find(f[0]))]; });
    return removed;
}

HoleStats closeHoles(std::vector<Eigen::Vector3d> &points,
                     std::vector<SkinFace> &faces,
                     int minPieceFaces,
                     const std::vector<Eigen::Vector3d> *normals,
                     const FaceFits &faceFits,
                     const PlacePoint &placeCentre,
                     const PointIndex *index)
{
    HoleStats stats;
    stats.removedPieces = removeTinyPieces(faces, points.size(), minPieceFaces);
    FaceEdges edges(points.size());
    for (const auto &f : faces)
        for (int i = 0; i < 3; ++i)
            edges.insert(f[size_t(i)], f[size_t((i + 1) % 3)], f[size_t((i + 2) % 3)]);
    for (int round = 0; round < 3; ++round) {
        const auto loops = holeLoops(faces, edges, points);
        if (loops.empty())
            break;
        stats.unclosed = 0;
        std::vector<std::vector<int>> stuck;
        {
            Neighbourhood near(points, faces, index);
            for (auto loop : loops) {
                ++stats.loops;
                stats.rims.insert(stats.rims.end(), loop.begin(), loop.end());
                if (!fillLoop(points,
                              loop,
                              faces,
                              edges,
                              &stats.facesAdded,
                              normals,
                              faceFits,
                              near,
                              placeCentre))
                    stuck.push_back(std::move(loop));
            }
        }
        for (const auto &loop : stuck) {
            if (!placeCentre) {
                ++stats.unclosed;
                continue;
            }
            // A fan around a new vertex: its edges are new, so it always closes the loop.
            Vec centre = Vec::Zero();
            for (int v : loop)
                centre += points[size_t(v)];
            centre /= double(loop.size());
            const int c = int(points.size());
            points.push_back(placeCentre(centre));
            for (size_t i = 0; i < loop.size(); ++i) {
                const int a = loop[i], b = loop[(i + 1) % loop.size()];
                addFace(faces, edges, a, b, c);
                ++stats.facesAdded;
            }
            ++stats.fans;
        }
        // Every loop found is closed now (each ear's new edge gets its twin from the rest of
        // the loop, a fan's edges are new): another walk over the whole mesh would find none.
        if (placeCentre || stuck.empty())
            break;
    }
    return stats;
}

std::vector<std::pair<int, int>> crossingsOf(const std::vector<Eigen::Vector3d> &points,
                                             const std::vector<SkinFace> &faces,
                                             size_t firstFace,
                                             const PointIndex *index)
{
    std::vector<int> which;
    for (size_t f = firstFace; f < faces.size(); ++f)
        which.push_back(int(f));
    return crossingsOf(points, faces, which, index);
}

std::vector<std::pair<int, int>> crossingsOf(const std::vector<Eigen::Vector3d> &points,
                                             const std::vector<SkinFace> &faces,
                                             const std::vector<int> &which,
                                             const PointIndex *index)
{
    std::vector<std::pair<int, int>> out;
    if (which.empty())
        return out;
    Neighbourhood near(points, faces, index);
    std::vector<int> seen;
    for (const int fi : which) {
        const size_t f = size_t(fi);
        const SkinFace &t = faces[f];
        const Vec &pa = points[size_t(t[0])], &pb = points[size_t(t[1])],
                  &pc = points[size_t(t[2])];
        const Vec centre = (pa + pb + pc) / 3;
        const double reach
            = 1.5 * std::max({(pa - centre).norm(), (pb - centre).norm(), (pc - centre).norm()});
        near.index.radius(centre, reach, near.found);
        seen.clear();
        for (const auto &[v, d2] : near.found)
            near.forFacesOf(v, [&](int g) {
                if (size_t(g) != f && std::find(seen.begin(), seen.end(), g) == seen.end()) {
                    seen.push_back(g);
                    if (trianglesIntersect(points, t, faces[size_t(g)]))
                        out.emplace_back(int(f), g);
                }
            });
    }
    return out;
}

int splitPinchedVertices(std::vector<Eigen::Vector3d> &points,
                         std::vector<SkinFace> &faces,
                         std::vector<int> *origin,
                         const std::vector<Eigen::Vector3d> *normals)
{
    struct Corner
    {
        int face, slot;
    };
    // Each vertex's corners, in face order, as one array cut by vertex (counting sort).
    std::vector<size_t> firstCorner(points.size() + 1, 0);
    for (const SkinFace &f : faces)
        for (int v : f)
            ++firstCorner[size_t(v) + 1];
    for (size_t v = 0; v < points.size(); ++v)
        firstCorner[v + 1] += firstCorner[v];
    std::vector<Corner> corners(firstCorner.back());
    {
        std::vector<size_t> fill(firstCorner.begin(), firstCorner.end() - 1);
        for (size_t f = 0; f < faces.size(); ++f)
            for (int k = 0; k < 3; ++k)
                corners[fill[size_t(faces[f][size_t(k)])]++] = {int(f), k};
    }
    const size_t original = points.size();
    const auto cornersOf = [&](size_t v) {
        return std::span<const Corner>(corners.data() + firstCorner[v],
                                       firstCorner[v + 1] - firstCorner[v]);
    };
    const auto next
        = [&](const Corner &c) { return faces[size_t(c.face)][size_t((c.slot + 1) % 3)]; };
    const auto prev
        = [&](const Corner &c) { return faces[size_t(c.face)][size_t((c.slot + 2) % 3)]; };
    // Groups v's corners into fans (the faces around v that share an edge at v); `roots` gets
    // one corner of each fan.
    const auto groupFans
        = [&](std::span<const Corner> list, UnionFind &group, std::vector<int> &roots) {
              group.reset(list.size());
              for (size_t i = 0; i < list.size(); ++i)
                  for (size_t j = i + 1; j < list.size(); ++j)
                      if (next(list[i]) == prev(list[j]) || next(list[j]) == prev(list[i]))
                          group.unite(int(j), int(i));
              roots.clear();
              for (size_t i = 0; i < list.size(); ++i)
                  if (group.find(int(i)) == int(i))
                      roots.push_back(int(i));
          };
    // The pinched vertices, looked for on all cores. Splitting one relabels only its own
    // corners, and a neighbour's two faces along their shared edge stay on one copy, so the
    // others keep their fans; but where that edge has more than two faces a neighbour can end
    // up pinched too, so the neighbours of each vertex split are looked at again in turn.
    std::vector<char> pinched(original, 0);
    parallelBlocks(original, kPinchScanBlock, [&](size_t begin, size_t end, size_t) {
        UnionFind group;
        std::vector<int> roots;
        for (size_t v = begin; v < end; ++v)
            if (cornersOf(v).size() >= 2) {
                groupFans(cornersOf(v), group, roots);
                pinched[v] = roots.size() >= 2 ? 1 : 0;
            }
    });
    UnionFind group;
    std::vector<int> roots;
    int added = 0;
    struct Pull
    {
        int vertex;
        Vec from, to;
    };
    std::vector<Pull> pulled;
    for (size_t v = 0; v < original; ++v) {
        if (!pinched[v])
            continue;
        const std::span<const Corner> list = cornersOf(v);
        groupFans(list, group, roots);
        if (roots.size() < 2)
            continue;
        for (const Corner &c : list)
            for (int w : {next(c), prev(c)})
                if (size_t(w) > v && size_t(w) < original)
                    pinched[size_t(w)] = 1;
        const Vec p = points[v];
        for (size_t g = 0; g < roots.size(); ++g) {
            Vec centre = Vec::Zero();
            int n = 0;
            for (size_t i = 0; i < list.size(); ++i)
                if (group.find(int(i)) == roots[g]) {
                    centre += points[size_t(next(list[i]))] + points[size_t(prev(list[i]))];
                    n += 2;
                }
            Vec pull = 0.05 * (centre / n - p);
            // Where the fan's edges are long against the surface's curvature (a coarse cap's
            // round a thin cone's vertex), its centre lies well inside: a straight pull took a
            // copy 0.085 local radii off the solid (creature 1405 of the independent radii).
            if (normals)
                pull -= pull.dot((*normals)[v]) * (*normals)[v];
            const Vec moved = p + pull;
            int target = int(v);
            if (g > 0) {
                target = int(points.size());
                points.push_back(moved);
                if (origin)
                    origin->push_back(int(v));
                ++added;
            } else {
                points[v] = moved;
            }
            pulled.push_back({target, p, moved});
            for (size_t i = 0; i < list.size(); ++i)
                if (group.find(int(i)) == roots[g])
                    faces[size_t(list[i].face)][size_t(list[i].slot)] = target;
        }
    }
    if (pulled.empty())
        return added;
    // A pull can push a fan through a nearby face (a filled hole, the other sheet): then pull
    // those copies less, down to not at all (touching in a point is not crossing). Only the
    // faces of the pulled vertices moved, so only their crossings are looked for.
    std::unordered_map<int, size_t> pullOf;
    for (size_t k = 0; k < pulled.size(); ++k)
        pullOf[pulled[k].vertex] = k;
    std::vector<int> pulledFaces;
    for (size_t f = 0; f < faces.size(); ++f)
        if (std::any_of(faces[f].begin(), faces[f].end(), [&](int v) { return pullOf.count(v); }))
            pulledFaces.push_back(int(f));
    FaceGrid grid(points, faces, FaceGrid::typicalCell(points, faces));
    std::vector<double> share(pulled.size(), 1.0);
    std::vector<int> crossed;
    for (int round = 0; round < 6; ++round) {
        std::vector<size_t> marked;
        for (int f : pulledFaces) {
            crossed.assign(1, f);
            grid.crossingFaces(f, crossed);
            if (crossed.size() == 1)
                continue;
            for (int face : crossed)
                for (int v : faces[size_t(face)]) {
                    auto it = pullOf.find(v);
                    if (it != pullOf.end())
                        marked.push_back(it->second);
                }
        }
        if (marked.empty())
            break;
        std::sort(marked.begin(), marked.end());
        marked.erase(std::unique(marked.begin(), marked.end()), marked.end());
        for (size_t k : marked) {
            share[k] = round < 4 ? 0.5 * share[k] : 0;
            points[size_t(pulled[k].vertex)]
                = pulled[k].from + share[k] * (pulled[k].to - pulled[k].from);
        }
        for (int f : pulledFaces)
            grid.insert(f);
    }
    return added;
}

} // namespace nereid
