#pragma once

#include <array>
#include <cmath>

namespace nereid {

// The arithmetic of one curve segment, shared by Channel::evaluate and the packed pose program
// (model/poseprogram.h) so that both give bit-identical values.

// a / b, or 0 for an empty interval (equal-frame keys are invalid but must not divide by zero).
inline double safeRatio(double a, double b)
{
    return b > 0 ? a / b : 0.0;
}

// The Catmull-Rom tangent (d value / d frame) at a key from its neighbours (the key itself on
// a side without one).
inline double catmullRomTangent(double prevFrame,
                                double prevValue,
                                double nextFrame,
                                double nextValue)
{
    return safeRatio(nextValue - prevValue, nextFrame - prevFrame);
}

// The cubic Hermite basis h00, h10, h01, h11 at t in [0, 1].
inline std::array<double, 4> hermiteBasis(double t)
{
    const double t2 = t * t;
    const double t3 = t2 * t;
    return {2 * t3 - 3 * t2 + 1, t3 - 2 * t2 + t, -2 * t3 + 3 * t2, t3 - t2};
}

// Cubic Hermite from a basis with end values p0, p1 and end derivatives d0, d1 (per unit t).
inline double hermiteCombine(
    const std::array<double, 4> &h, double p0, double p1, double d0, double d1)
{
    return h[0] * p0 + h[1] * d0 + h[2] * p1 + h[3] * d1;
}

// One cubic Bézier coordinate from control values c0..c3 at parameter t.
inline double bezierValue(double t, double c0, double c1, double c2, double c3)
{
    const double s = 1 - t;
    return s * s * s * c0 + 3 * s * s * t * c1 + 3 * s * t * t * c2 + t * t * t * c3;
}

// d/dt of bezierValue().
inline double bezierDerivative(double t, double c0, double c1, double c2, double c3)
{
    const double s = 1 - t;
    return 3 * (s * s * (c1 - c0) + 2 * s * t * (c2 - c1) + t * t * (c3 - c2));
}

// The parameter t in [0, 1] where the Bézier frame coordinate (controls 0, x1, x2, gap with
// 0 <= x1 <= x2 <= gap, hence monotone) reaches u. Newton steps guarded by a bisection bracket.
inline double solveBezierParameter(double u, double x1, double x2, double gap)
{
    double lo = 0;
    double hi = 1;
    double t = u / gap;
    const double tolerance = 1e-12 * gap;
    for (int iteration = 0; iteration < 64; ++iteration) {
        const double error = bezierValue(t, 0, x1, x2, gap) - u;
        if (std::abs(error) <= tolerance)
            break;
        if (error < 0)
            lo = t;
        else
            hi = t;
        if (hi - lo <= 1e-15)
            break;
        const double derivative = bezierDerivative(t, 0, x1, x2, gap);
        const double next = derivative > 0 ? t - error / derivative : -1;
        t = (next > lo && next < hi) ? next : 0.5 * (lo + hi);
    }
    return t;
}

} // namespace nereid
