#pragma once

#include "skin/ballpivoting.h"
#include "skin/skinmesh.h"

#include <Eigen/Core>

#include <array>
#include <vector>

namespace nereid {

// Combinatorial state of a triangle mesh (faces over vertex indices).
struct TopologyReport
{
    int boundaryEdges = 0;       // directed edges whose twin is missing
    int nonManifoldEdges = 0;    // directed edges used by more than one face
    int nonManifoldVertices = 0; // used vertices whose faces do not form one single fan
    int degenerateFaces = 0;     // faces repeating a vertex
    int twoFaceVertices = 0;     // used vertices in fewer than three faces (a doubled triangle)
    int components = 0;          // connected pieces (through edges)
    int isolatedVertices = 0;    // vertices no face uses (not counted as a fault of a manifold)
    bool isClosed() const { return boundaryEdges == 0; }
    // Each edge in exactly two faces with opposite directions (so orientation is consistent),
    // each vertex a single fan of at least three faces.
    bool isClosedManifold() const
    {
        return boundaryEdges == 0 && nonManifoldEdges == 0 && nonManifoldVertices == 0
               && degenerateFaces == 0 && twoFaceVertices == 0;
    }
};

TopologyReport checkTopology(size_t vertexCount, const std::vector<SkinFace> &faces);

// Face f's normal by its counter-clockwise corners, not normalised (twice the face's area long).
inline Eigen::Vector3d faceNormal(const std::vector<Eigen::Vector3d> &points, const SkinFace &f)
{
    const Eigen::Vector3d &a = points[size_t(f[0])];
    return (points[size_t(f[1])] - a).cross(points[size_t(f[2])] - a);
}

// Face f's bounding box.
struct FaceBox
{
    Eigen::Vector3d lo, hi;
    FaceBox(const std::vector<Eigen::Vector3d> &points, const SkinFace &f)
        : lo(points[size_t(f[0])].cwiseMin(points[size_t(f[1])]).cwiseMin(points[size_t(f[2])]))
        , hi(points[size_t(f[0])].cwiseMax(points[size_t(f[1])]).cwiseMax(points[size_t(f[2])]))
    {}
    // Could face g cross the face of this box? Not if their boxes are apart: a test that spares
    // trianglesIntersect() (up to six segment-triangle tests) most of the faces near a face.
    bool mayMeet(const std::vector<Eigen::Vector3d> &points, const SkinFace &g) const
    {
        const FaceBox other(points, g);
        return !((other.hi.array() < lo.array()).any() || (other.lo.array() > hi.array()).any());
    }
};

// Does the box [lo, hi] lie farther from the origin than its own size? There sums of products
// of coordinates lose digits that they keep near it: enclosedVolume() and buildSkin() then work
// about a point of the box.
inline bool liesFarFromOrigin(const Eigen::Vector3d &lo, const Eigen::Vector3d &hi)
{
    return ((lo + hi) / 2).norm() > (hi - lo).norm();
}

// Enclosed (signed) volume, world units cubed; positive for an outward-oriented closed mesh.
// As precise far from the origin as near it.
double enclosedVolume(const std::vector<Eigen::Vector3d> &points,
                      const std::vector<SkinFace> &faces);

// Number of pairs of faces that intersect other than in their shared vertices or edge
// (non-coplanar cases, and two faces folded flat onto each other across their edge; found with a
// hashed grid, not all pairs). Stops after maxCount.
int countSelfIntersections(const std::vector<Eigen::Vector3d> &points,
                           const std::vector<SkinFace> &faces,
                           int maxCount = 1000000,
                           std::vector<std::pair<int, int>> *pairs = nullptr);

// Do faces f and g cross other than in shared vertices or a shared edge (non-coplanar cases)?
// Two faces across an edge that fold flat onto each other (normals within 2.6 degrees of
// opposite) overlap, and count.
bool trianglesIntersect(const std::vector<Eigen::Vector3d> &points,
                        const SkinFace &f,
                        const SkinFace &g);

// Distribution of the triangles' smallest angles, in degrees.
struct AngleStats
{
    double minAngle = 180;
    double meanMinAngle = 0;
    std::array<int, 7>
        histogram{}; // smallest angle in [0,5) [5,10) [10,15) [15,20) [20,30) [30,45) [45,60]
    int below(double degrees, const std::vector<double> &angles) const;
};
AngleStats angleStats(const std::vector<Eigen::Vector3d> &points,
                      const std::vector<SkinFace> &faces,
                      std::vector<double> *minAngles = nullptr);

// The whole verdict: closed 2-manifold, outward (positive volume), and, if asked, free of
// self-intersections.
bool isWatertight(const std::vector<Eigen::Vector3d> &points,
                  const std::vector<SkinFace> &faces,
                  bool checkIntersections = true);

// The same checks on an OpenMesh mesh (its vertices and faces are copied out).
void meshArrays(const SkinTriMesh &mesh,
                std::vector<Eigen::Vector3d> *points,
                std::vector<SkinFace> *faces);
bool isWatertight(const SkinTriMesh &mesh, bool checkIntersections = true);
double enclosedVolume(const SkinTriMesh &mesh);

} // namespace nereid
