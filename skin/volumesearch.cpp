#include "skin/volumesearch.h"

#include "skin/meshchecks.h"

#include <algorithm>
#include <cmath>

namespace nereid {

namespace {
// The volume of the balls alone is reached at alpha <= 1 (the hulls only add), and no creature
// needs less than this.
constexpr double kMinAlpha = 0.3;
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
