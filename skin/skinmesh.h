#pragma once

#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>

#include <algorithm>
#include <limits>

namespace nereid {

// Vertex positions and normals in double precision; the skin is exported from this type.
struct SkinMeshTraits : public OpenMesh::DefaultTraits
{
    using Point = OpenMesh::Vec3d;
    using Normal = OpenMesh::Vec3d;
    VertexAttributes(OpenMesh::Attributes::Normal);
    FaceAttributes(OpenMesh::Attributes::Normal);
};

using SkinTriMesh = OpenMesh::TriMesh_ArrayKernelT<SkinMeshTraits>;

// The bounds on a skin: how far it may stray from the solid, in local radii, and the
// smallest angle of a triangle, in degrees.
inline constexpr double kStandOffBound = 0.05;
inline constexpr double kAngleBound = 5;
// The stand-off a mesh built at `resolution` is held to: the bound at the default
// resolution and finer. Coarser, the chords between samples sag as the spacing squared, and so
// does the bound (as refinement's does): held to 0.05, a mesh asked for at resolution 0.5 missed
// on every pass, and the octopus took six times as long as at resolution 1 for as many faces.
inline double standOffBoundAt(double resolution)
{
    return kStandOffBound / std::min(1.0, resolution * resolution);
}
// How far a mesh misses the bounds at its resolution, as a fraction of them: at most 1 where it
// meets both.
inline double boundsMiss(double standOff, double minAngle, double resolution = 1)
{
    return std::max(standOff / standOffBoundAt(resolution), kAngleBound / std::max(minAngle, 1e-9));
}

// Wall-clock time of each stage of buildSkin, in milliseconds.
struct SkinTimings
{
    double estimate = 0;   // the first guess of alpha from the solid's volume (no alphaHint)
    double sampling = 0;   // candidates, coverage, crease points, thinning
    double repulsion = 0;  // relaxation of the samples near seams
    double pivoting = 0;   // ball pivoting
    double closing = 0;    // hole closing
    double refinement = 0; // bringing the closed mesh onto the solid (meshrefine.h)
    double volume = 0;     // alpha search (moving the vertices with their primitives)
    double checks = 0;     // verification (closed, manifold, oriented, self-intersections)
    double output = 0;     // building the OpenMesh mesh
};

// The result of buildSkin. `watertight` is the verdict of the checks in meshchecks.h on the
// final mesh (closed, 2-manifold, consistently oriented outward, no self-intersections); it is
// never assumed.
struct SkinMesh
{
    SkinTriMesh mesh;
    double volume = 0;       // enclosed volume of the mesh
    double targetVolume = 0; // sum of 4/3 pi r^3 (full radii)
    double alpha = 1;        // shrink factor of the solid the mesh approximates
    bool watertight = false;
    bool cancelled = false; // the build was cancelled; the mesh is empty
    int holesClosed = 0;    // boundary loops the hole-closing pass had to fill
    // Extra sampling and pivoting passes: alpha moved too far, the checks failed, or the mesh
    // strayed from the solid by more than the bound below.
    int remeshes = 0;
    // Mends of the last mesh where it still missed the bounds after them (refineWhereOff()).
    int mends = 0;
    // How far a verified mesh strays from the solid by the pipeline's own measure, in local
    // radii: the largest distance of a vertex or a face's centre from the solid, or from the
    // mesh of a sample of the solid no face uses or of a point beside a crease (standoff.h);
    // infinite when the mesh was not verified. With SkinOptions::retryForBounds the pipeline
    // samples again while it exceeds standOffBoundAt(resolution), 0.05 at resolution 1 (or a
    // triangle is thinner than 5 degrees).
    double standOff = std::numeric_limits<double>::infinity();
    double minAngle = 0; // its triangles' smallest angle, in degrees (0: not verified)
    // Sent to buildSkin's `provisional` callback: a verified mesh that a further pass will try
    // to better, shown while the build goes on.
    bool provisional = false;
    double resolution = 1; // the resolution it was built at (kCoarsestResolution at least)
    double ms = 0;         // total wall-clock time
    SkinTimings timings;
    int sampleCount = 0;
};

} // namespace nereid
