#pragma once

#include "skin/ballpivoting.h"
#include "skin/facegrid.h"
#include "skin/sampling.h"
#include "skin/solid.h"
#include "skin/vertexfaces.h"

#include <Eigen/Core>

#include <cstdint>
#include <mutex>
#include <optional>
#include <utility>
#include <vector>

namespace nereid {

// Where a measure below found the mesh and the solid further apart than `bound` local radii: the
// points it asked there (where another pass samples the solid more finely).
struct OffBound
{
    double bound = 0;
    std::vector<Eigen::Vector3d> points;
};

// How far the mesh stands off the solid at worst: the largest distance of a vertex or a face's
// centre from the solid's surface, in local radii (the bound on this side is 0.05).
// Points where the solid has no primitive near count as infinitely far.
// With `off`, the vertices and centres further off than its bound go into it.
double worstStandOff(const SkinSolid &solid,
                     const std::vector<Eigen::Vector3d> &points,
                     const std::vector<SkinFace> &faces,
                     OffBound *off = nullptr);

// How far the mesh passes from samples of the solid's surface that it does not use, at worst, in
// local radii (sampleRadius(); the other side of the bound, where the mesh may cut a
// crease or miss a pit): each is placed on the solid at its current alpha, and one that a
// neighbour covers there is skipped. Of many, those whose nearest vertex is furthest are asked
// first, 64 at a time and at most 256, until no other can be further than the worst so far (or,
// with `off`, than its bound). With `off`, those further off than its bound go into it.
double worstMissedSample(const SkinSolid &solid,
                         std::vector<SkinSample> missed,
                         const std::vector<Eigen::Vector3d> &points,
                         const std::vector<SkinFace> &faces,
                         OffBound *off = nullptr);

// How far the mesh passes from the solid beside its creases, at worst, in local radii (on a
// crease, the thinner primitive's radius, as beside it on that primitive): the solid -> mesh side
// where misses cluster (within a third of a spacing of a crease between two primitives, where the
// mesh cuts across the valley or past a pit). Asked at points of the solid along the crease from
// each crease vertex the faces use, a fifth of a spacing apart, two fifths of a spacing either
// way and on until they are nearer another crease vertex of the same two primitives (at most
// three spacings); and at each of those points and the vertex, across the crease on both
// primitives' surfaces, a fifth and two fifths of a spacing away. The walk ends where another
// primitive covers the crease, and the corner where the three meet is asked too (as are the
// points across the crease there). Returns `floor` where no point is further off than that
// (points the crease vertex's own faces pass within it of are not searched further). With `off`,
// the points further off than its bound go into it. `grid`: the faces' grid, built here if empty,
// for the next measure to share.
double worstCreaseGap(const SkinSolid &solid,
                      const std::vector<SkinSample> &samples,
                      const std::vector<Eigen::Vector3d> &points,
                      const std::vector<SkinFace> &faces,
                      double floor = 0,
                      OffBound *off = nullptr,
                      std::optional<FaceGrid> *grid = nullptr);

// worstCreaseGap() in parts of a few hundred crease vertices each, which may be measured side by
// side on several threads (the faces' grid is built and asked under a lock). The parts' worst
// is worstCreaseGap()'s, and their off points, in part order, are its.
class CreaseGapMeasure
{
public:
    // References its arguments; `grid` as above.
    CreaseGapMeasure(const SkinSolid &solid,
                     const std::vector<SkinSample> &samples,
                     const std::vector<Eigen::Vector3d> &points,
                     const std::vector<SkinFace> &faces,
                     std::optional<FaceGrid> *grid = nullptr);
    std::size_t partCount() const;
    // worstCreaseGap() over part `part`'s crease vertices.
    double measure(std::size_t part, double floor, OffBound *off);

private:
    // Distance from q to the nearest face facing along n, through the shared grid.
    bool nearestFace(const Eigen::Vector3d &q, const Eigen::Vector3d &n, double *distance);

    const SkinSolid &m_solid;
    const std::vector<SkinSample> &m_samples;
    const std::vector<Eigen::Vector3d> &m_points;
    const std::vector<SkinFace> &m_faces;
    std::optional<FaceGrid> m_ownGrid;
    std::optional<FaceGrid> &m_grid;
    std::mutex m_gridLock;
    VertexFaces m_fans; // each vertex's faces
    // The crease vertices the faces use, sorted by their two primitives (packed in 64 bits).
    std::vector<std::pair<std::uint64_t, std::uint32_t>> m_creaseVertices;
};

// How far the mesh passes from the sides of the solid's flaring cones, at worst, in local radii:
// the solid -> mesh side on a cone whose radii are 2 or more times apart, where the local radius
// (the smaller one) is small against the surface near the wide end, and a mesh that cuts a
// corner where thin cones leave a big ball together misses by many of it. Asked at a lattice of
// points over the part of each such cone's side at least twice its smaller radius across, and on
// rings close to its wide end (where it meets its ball), those no other primitive covers.
// Returns `floor` where none is further off. With `off`, the points further off than its bound go
// into it; `grid` as above.
double worstFlaringConeGap(const SkinSolid &solid,
                           const std::vector<Eigen::Vector3d> &points,
                           const std::vector<SkinFace> &faces,
                           double floor = 0,
                           OffBound *off = nullptr,
                           std::optional<FaceGrid> *grid = nullptr);

} // namespace nereid
