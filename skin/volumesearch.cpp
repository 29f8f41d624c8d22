#include "skin/volumesearch.h"

#include "skin/meshchecks.h"

#include <algorithm>
#include <cmath>

namespace nereid {

namespace {
// The volume of the balls alone is reached at alpha <= 1 (the hulls only add), and no creature
// needs less than this.
constexpr double kMinAlpha = 0.3;
// searchLift() raises the lift at most this many times over.
constexpr double kMostLiftScale = 16;

// Where the mesh encloses too little even at the largest alpha (a lone ball at resolution 0.5,
// 41 vertices: its chords cut off more than the samples' lift gives back, and the mesh came out
// 0.34% short at alpha 1), the lifted samples are lifted further, all by one factor, found by
// bisection: the volume grows with it. `eval(alpha)` places the samples and measures.
template<typename Eval>
AlphaSearch searchLift(std::vector<SkinSample> &samples,
                       double target,
                       double tolerance,
                       double alpha,
                       Eval &&eval,
                       AlphaSearch r)
{
    std::vector<double> base(samples.size());
    for (size_t i = 0; i < samples.size(); ++i)
        base[i] = samples[i].lift;
    const auto at = [&](double scale) {
        for (size_t i = 0; i < samples.size(); ++i)
            samples[i].lift = base[i] * scale;
        return eval(alpha);
    };
    double lo = 1, hi = 2;
    double v = at(hi);
    while (v < target && hi < kMostLiftScale) {
        lo = hi;
        hi *= 2;
        v = at(hi);
    }
    r.alpha = alpha;
    if (v < target) { // nothing lifted (or far too little): the largest lift tried
        r.volume = v;
        return r;
    }
    for (int it = 0; it < 60 && std::abs(v - target) > tolerance * target; ++it) {
        const double mid = 0.5 * (lo + hi);
        v = at(mid);
        (v < target ? lo : hi) = mid;
    }
    r.volume = v;
    r.converged = std::abs(v - target) <= tolerance * target;
    return r;
}
} // namespace

double meshVolumeAt(SkinSolid &solid,
                    std::vector<SkinSample> &samples,
                    const std::vector<SkinFace> &faces,
                    double alpha,
                    std::vector<Eigen::Vector3d> &points)
{
    solid.setAlpha(alpha);
    points.resize(samples.size());
    for (size_t i = 0; i < samples.size(); ++i) {
        placeSample(solid, samples[i]);
        points[i] = samples[i].position;
    }
    return enclosedVolume(points, faces);
}

AlphaSearch searchAlpha(SkinSolid &solid,
                        std::vector<SkinSample> &samples,
                        const std::vector<SkinFace> &faces,
                        double target,
                        std::vector<Eigen::Vector3d> &points,
                        double tolerance,
                        double maxAlpha,
                        const std::atomic<bool> *cancel)
{
    AlphaSearch r;
    maxAlpha = std::min(maxAlpha, 1.0);
    const auto eval = [&](double a) {
        ++r.steps;
        return meshVolumeAt(solid, samples, faces, a, points);
    };
    const auto done = [&](double v) { return std::abs(v - target) <= tolerance * target; };
    double a0 = std::min(solid.alpha(), maxAlpha);
    double v0 = eval(a0);
    if (done(v0) || v0 <= 0) {
        r = {a0, v0, r.steps, v0 > 0};
        return r;
    }
    // Volume grows about as alpha^3: start from that guess and bracket it.
    double guess = std::clamp(a0 * std::cbrt(target / v0), kMinAlpha, maxAlpha);
    double lo = 0, hi = 0, vlo = 0, vhi = 0;
    if (v0 < target) {
        lo = a0;
        vlo = v0;
        hi = std::min(maxAlpha, guess * 1.01);
        vhi = eval(hi);
        while (vhi < target && hi < maxAlpha) {
            lo = hi;
            vlo = vhi;
            hi = std::min(maxAlpha, hi * 1.05);
            vhi = eval(hi);
        }
    } else {
        hi = a0;
        vhi = v0;
        lo = std::max(kMinAlpha, guess * 0.99);
        vlo = eval(lo);
        while (vlo > target && lo > kMinAlpha) {
            hi = lo;
            vhi = vlo;
            lo = std::max(kMinAlpha, lo * 0.95);
            vlo = eval(lo);
        }
    }
    if (vhi < target && hi >= maxAlpha) // short even at the largest alpha
        return searchLift(samples, target, tolerance, maxAlpha, eval, r);
    if (vlo > target || vhi < target) { // cannot be reached in (0, maxAlpha]
        const bool useHi = std::abs(vhi - target) < std::abs(vlo - target);
        const double a = useHi ? hi : lo;
        r.alpha = a;
        r.volume = eval(a);
        return r;
    }
    for (int it = 0; it < 60; ++it) {
        if (cancel && cancel->load(std::memory_order_relaxed))
            break;
        const double mid = 0.5 * (lo + hi);
        const double v = eval(mid);
        if (done(v)) {
            r.alpha = mid;
            r.volume = v;
            r.converged = true;
            return r;
        }
        (v < target ? lo : hi) = mid;
        (v < target ? vlo : vhi) = v;
    }
    r.alpha = 0.5 * (lo + hi);
    r.volume = eval(r.alpha);
    r.converged = done(r.volume);
    return r;
}

} // namespace nereid
