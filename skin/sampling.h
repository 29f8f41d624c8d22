#pragma once

#include "skin/solid.h"

#include <Eigen/Core>

#include <atomic>
#include <cstdint>
#include <optional>
#include <vector>

namespace nereid {

// Where a sample lies, so it can follow its primitive when alpha changes.
enum class SampleKind : std::uint8_t {
    Ball,   // on ball `prim`, at unit direction `dir` from its centre
    Cone,   // on the side of cone `prim`, at generatrix parameter `t` in [0,1], azimuth `dir`
    Crease, // on the intersection curve of primitives `prim` and `prim2`
    Corner  // where the surfaces of `prim`, `prim2` and `prim3` meet (the end of three creases)
};

// One surface sample: position and outward unit normal in world units, and the local target
// spacing (world units) that ball pivoting uses to choose its ball radius.
struct SkinSample
{
    Eigen::Vector3d position = Eigen::Vector3d::Zero();
    Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
    Eigen::Vector3d dir = Eigen::Vector3d::UnitZ();
    double t = 0;
    double spacing = 0;
    // Outward offset of a ball or cone sample, as a fraction of the primitive's radius there, so
    // the mesh through the samples is not inscribed in the solid: its chords cut inside, the
    // lifted vertices stand outside, and the two balance (volume and distance both stay close).
    double lift = 0;
    int prim = -1;
    int prim2 = -1;
    int prim3 = -1;
    SampleKind kind = SampleKind::Ball;
    bool nearSeam = false; // within a spacing of another primitive (repulsion moves only these)
};

// Relative spacing of the samples: spacing = kSpacingFactor * local radius / resolution.
inline constexpr double kSpacingFactor = 0.3;
// On a cone, spacing is also at most sqrt(kConeChordFactor * rho * r_min) / resolution (rho the
// local radius, r_min the cone's smaller radius), bounding the chord error against r_min.
inline constexpr double kConeChordFactor = 0.1;
// Lift of a sample, relative to the local radius R: kBallLift * (s/R)^2 on a ball (the mean gap
// between a sphere and its triangles of side s is s^2/(8R)), kConeLift * (s/R)^2 on a cone
// side (curved one way only). A little more than balancing, so a lone ball reaches its volume
// at alpha <= 1.
inline constexpr double kBallLift = 0.14;
inline constexpr double kConeLift = 0.095;
// Halvings of the spacing allowed where a primitive meets one sampled at under half its spacing
// (a thin fin or cone leaving a big ball or cone)...
inline constexpr int kMaxRefinement = 1;
// ...within this many of its spacings of the other primitive. The solid's local radius there is
// the thin one's (the property tests' bound is 5% of it), and the faces that bridge the crease
// from the coarse side stood off by 6-8% of it (the fish's fin roots, the manta's wing roots):
// frames of the built-in creatures built from scratch meeting the bounds 157 -> 165 of 197
// (167 once spacingOn() gave a cone's spacing as its lattice has it).
inline constexpr double kRefineReach = 2;

// Samples of the solid's surface at the solid's current alpha (each primitive at `resolution`
// times its detail()): a Fibonacci lattice on each ball and staggered rings on each cone side,
// kept only where no other primitive covers them; points ON every crease (intersection curve of
// two primitives that are not tangent) and at every corner where a crease ends in a third
// primitive; then samples too close to one another across seams are redrawn away (greedy
// thinning: corners, then creases, first).
// Returns an empty vector if *cancel becomes true.
std::vector<SkinSample> sampleSurface(const SkinSolid &solid,
                                      double resolution,
                                      const std::atomic<bool> *cancel = nullptr);

// Each call raises the detail() of the primitives near `misses` (points where a mesh missed the
// bounds: within kDetailReach local radii of them) by `step`, up to kMostDetail (or up to `step`
// itself where that is more), so that a later sampleSurface() samples them more finely there.
// Measured on the built-in creatures' frames and the property tests' creatures, against steps
// of 1.3 and 2 and reaches of 0.3 and 1.
inline constexpr double kDetailStep = 1.5;
inline constexpr double kMostDetail = 2.25;
inline constexpr double kDetailReach = 0.5;
void sampleFinerNear(SkinSolid &solid,
                     const std::vector<Eigen::Vector3d> &misses,
                     double step = kDetailStep);

// Moves a sample onto the solid at the solid's current alpha, keeping its parameters (a ball
// direction, a cone (t, azimuth), or a crease's two primitives: re-projected by Newton steps).
// Returns false if a crease point could not be re-projected (it keeps its old position).
bool placeSample(const SkinSolid &solid, SkinSample &sample);

// True if another primitive than the sample's own covers the point of its primitive it stands
// on (its position less its lift): a lifted point can stand clear of a neighbour whose surface
// has already passed over its own, as past the circle where a thin cone leaves a big ball, and
// there it would sit off the solid by the big ball's lift, which is many of the thin cone's
// local radii.
bool isCovered(const SkinSolid &solid, const SkinSample &sample);

// A sample at point q of the crease of primitives a and b (its normal halfway between theirs).
SkinSample creaseSample(
    const SkinSolid &solid, int a, int b, const Eigen::Vector3d &q, double spacing);
// A sample at point q where the surfaces of primitives a, b and c meet.
SkinSample cornerSample(
    const SkinSolid &solid, int a, int b, int c, const Eigen::Vector3d &q, double spacing);

// Moves a ball or cone sample to the point of its primitive nearest `target` (re-expressing it
// in the primitive's parameters).
void moveOnPrimitive(const SkinSolid &solid, SkinSample &sample, const Eigen::Vector3d &target);

// A sample on ball or cone `prim` at its point nearest `target`, with the spacing there.
SkinSample primitiveSample(const SkinSolid &solid,
                           int prim,
                           const Eigen::Vector3d &target,
                           double resolution);

// Out of the solid from `start`: onto the surface of the primitive covering its point most
// deeply, and on from there, at most four times. The sample reached if it lies on the surface
// (start itself if nothing covers it) within `reach` of p; nothing otherwise.
std::optional<SkinSample> hopOutOfSolid(const SkinSolid &solid,
                                        const SkinSample &start,
                                        const Eigen::Vector3d &p,
                                        double reach,
                                        double resolution);

// The local radius the point of sample s stands for: on a crease or a corner, the smallest of its
// primitives' radii (points beside it on the thinnest have that one's, while the nearest
// primitive at the crease itself may be either), elsewhere the solid's local radius there.
double sampleRadius(const SkinSolid &solid, const SkinSample &s);

// A unit vector perpendicular to unit vector u (the first axis not nearly along it, made square).
Eigen::Vector3d perpendicular(const Eigen::Vector3d &u);

// Target spacing on primitive `prim` near point p (world units): a cone's as its lattice has it,
// kConeChordFactor's bound and the primitive's detail() included.
double spacingOn(const SkinSolid &solid, int prim, const Eigen::Vector3d &p, double resolution);

// Projects p onto the intersection curve of primitives a and b (Newton on both distance
// functions). Returns false if it does not converge within `maxMove` of p.
bool projectToCrease(const SkinSolid &solid, int a, int b, Eigen::Vector3d &p, double maxMove);

// Moves p to the point where the surfaces of primitives a, b and c meet (Newton on the three
// distance functions). Returns false if it does not converge within `maxMove` of p, or if two
// of the surfaces meet there at nearly the same normal (no well-defined corner).
bool projectToCorner(
    const SkinSolid &solid, int a, int b, int c, Eigen::Vector3d &p, double maxMove);

} // namespace nereid
