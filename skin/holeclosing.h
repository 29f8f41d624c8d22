#pragma once

#include "skin/ballpivoting.h"

#include <Eigen/Core>

#include <functional>
#include <vector>

namespace nereid {

class PointIndex;

// What closeHoles() did.
struct HoleStats
{
    int loops = 0; // boundary loops found (after splitting at pinched vertices)
    int facesAdded = 0;
    int removedPieces = 0; // tiny disconnected pieces dropped (stray seed triangles)
    int unclosed = 0;      // loops it could not close without breaking manifoldness
    int fans = 0;          // stuck loops closed by a fan around a new centre vertex
    std::vector<int> rims; // the vertices of every loop found, loop after loop
};

// Drops connected pieces (through shared vertices) with fewer than minFaces faces; returns how
// many went.
int removeTinyPieces(std::vector<SkinFace> &faces, size_t vertexCount, int minFaces);

// Drops the pieces (through shared vertices) that hold none of `ballCentres`, the largest
// piece aside: what splitting a pinch or a stray seed of pivoting left, a bubble turned inside
// out in a crease, a blob of a ball's cap, a tent over a crease. Every piece of the solid holds
// a ball, and its skin the ball's centre. (A cavity of the solid would go too: the editor's
// rules leave no closed shell of balls in practice.) Returns how many went; their vertices are
// appended to `leftOut` if given.
int removeStrayPieces(const std::vector<Eigen::Vector3d> &points,
                      std::vector<SkinFace> &faces,
                      const std::vector<Eigen::Vector3d> &ballCentres,
                      std::vector<int> *leftOut = nullptr);

// Closes every hole that ball pivoting left. Boundary loops are walked along the missing
// directed edges, split at repeated (pinched) vertices into simple loops, and each is filled by
// ear clipping: always the ear of smallest angle whose triangle faces the loop's outward side
// and whose new edge does not already exist. With `placeCentre`, an ear whose new edge would be
// long for its loop (the wide corner of a big hole) becomes two faces around a new point instead,
// placed a mean edge in from the corner (by placeCentre, onto the solid), so big holes fill with
// faces of their boundary's size rather than ones spanning the hole; at most two per boundary
// edge. Every ear shortens a loop by one, so the pass terminates in at most (boundary edges)
// steps after that; a loop with no admissible ear is left open and closed by a fan around a new
// vertex at its centre, placed by `placeCentre` too. New points are appended to `points`, in the
// order placeCentre is called (a point whose two faces were refused stays unused). Without
// placeCentre a stuck loop is left open and counted in `unclosed` (the mesh is then reported not
// watertight, never patched over).
// Pieces with fewer than `minPieceFaces` faces are removed first. `points` are world positions.
// With `normals` (outward unit normals per point) and `faceFits` (true when a candidate face
// lies on the surface), ears that agree with both are taken first. `index`, if given, is an
// index of `points` (built before any were appended); without it closeHoles builds its own.
HoleStats closeHoles(
    std::vector<Eigen::Vector3d> &points,
    std::vector<SkinFace> &faces,
    int minPieceFaces = 8,
    const std::vector<Eigen::Vector3d> *normals = nullptr,
    const std::function<
        bool(const Eigen::Vector3d &, const Eigen::Vector3d &, const Eigen::Vector3d &)> &faceFits
    = {},
    const std::function<Eigen::Vector3d(const Eigen::Vector3d &)> &placeCentre = {},
    const PointIndex *index = nullptr);

// Faces at index >= firstFace that cross some other face (each such pair once, as indices).
// `index` as for closeHoles().
std::vector<std::pair<int, int>> crossingsOf(const std::vector<Eigen::Vector3d> &points,
                                             const std::vector<SkinFace> &faces,
                                             size_t firstFace,
                                             const PointIndex *index = nullptr);
// The same for the faces listed in `which`.
std::vector<std::pair<int, int>> crossingsOf(const std::vector<Eigen::Vector3d> &points,
                                             const std::vector<SkinFace> &faces,
                                             const std::vector<int> &which,
                                             const PointIndex *index = nullptr);

// Splits every vertex whose faces form several fans (a pinch, where two sheets of the surface
// touch in one sample) into one vertex per fan, each pulled 5% of the way towards the centre of
// its own fan so the sheets no longer touch (less, or not at all, where that pull would make a
// face cross another). With `normals` (the surface's unit normal at each vertex), a pull keeps to
// the vertex's tangent plane. Appends the new vertices to `points` and their original index to
// `origin` (if given); returns the number of vertices added.
int splitPinchedVertices(std::vector<Eigen::Vector3d> &points,
                         std::vector<SkinFace> &faces,
                         std::vector<int> *origin = nullptr,
                         const std::vector<Eigen::Vector3d> *normals = nullptr);

} // namespace nereid
