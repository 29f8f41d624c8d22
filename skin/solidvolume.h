#pragma once

#include "skin/skininput.h"

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace nereid {

class SkinSolid;

// The volume of the solid (spec section 6: shrunk balls and the round cones of their links) at
// any alpha, without a mesh: parallel rays on a square lattice, about along the axis in which
// the balls' box is longest, each summing the length of the union of the chords the primitives cut
// from it (analytic for spheres and round cones), times the lattice cell's area. The rays and
// the primitives each may meet are worked out once, at alpha 1, which bounds every smaller alpha.
class SolidVolume
{
public:
    // `spacing` is the lattice's; it is widened as needed to keep at most maxRays rays.
    SolidVolume(const SkinSolid &solid, double spacing, std::size_t maxRays = 200000);

    double at(double alpha) const;
    double spacing() const { return m_spacing; }
    std::size_t rayCount() const { return m_rayStart.empty() ? 0 : m_rayStart.size() - 1; }
    // The (ray, primitive) pairs at() looks at: its cost, and the lists' size.
    std::size_t pairCount() const { return m_rayPrims.size(); }

private:
    struct Primitive
    {
        int a, b; // its balls (the same ball twice for a ball)
    };
    // A primitive at one alpha: its balls' centres and radii and, for a cone with a side, the
    // side's frame (unit axis u from a, length d, sine sb of its slope, 1/cos^2 of it, and the
    // axial places xA, xB of the tangent circles).
    struct Frame
    {
        Eigen::Vector3d a, b, u = Eigen::Vector3d::Zero();
        double ra = 0, rb = 0, d = 0, sb = 0, icb2 = 1, xA = 0, xB = 0;
        bool cone = false;
    };
    std::vector<Frame> frames(double alpha) const;
    // The chord a primitive cuts from the ray through `origin` (z = 0) along z, as z
    // coordinates; false if it misses.
    bool chord(const Frame &f, const Eigen::Vector3d &origin, double *t0, double *t1) const;

    std::vector<SkinBall> m_balls; // in the rays' frame (along z), which is turned off the world's
    std::vector<Primitive> m_prims;
    double m_spacing = 1;
    Eigen::Vector2d m_origin; // centre of the lattice's first cell
    int m_columns = 0;
    // The primitives each ray may meet: ray r's are m_rayPrims[m_rayStart[r] .. m_rayStart[r + 1]).
    std::vector<std::uint32_t> m_rayStart;
    std::vector<std::uint32_t> m_rayPrims;
};

// The alpha at which the solid's volume is `target`, within relative `tolerance`; alpha is kept
// in [1e-3, maxAlpha]. A few secant steps on SolidVolume (two or three on the built-in
// creatures), for a first guess before any mesh exists.
double estimateAlpha(const SolidVolume &volume,
                     double target,
                     double maxAlpha,
                     double tolerance = 1e-3);

// The guess buildSkin makes without a hint: estimateAlpha() with rays a quarter of the balls'
// median radius apart (the volume is then within about 0.2% on the built-in creatures, and the
// octopus takes about 2.5 ms).
double guessAlpha(const SkinSolid &solid, double target, double maxAlpha = 1.0);

} // namespace nereid
