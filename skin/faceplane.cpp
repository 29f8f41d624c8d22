#include "skin/faceplane.h"

#include <Eigen/Geometry>

#include <algorithm>

namespace nereid {

namespace {

using Vec = Eigen::Vector3d;

// The separating-plane test is only trusted where the exact predicate is itself well
// conditioned: both faces no thinner than kMinSine (sine of their smallest angle, roughly) and
// not tiny against their distance from the origin (kMaxCoordinateRatio), so its rounding stays
// below about 1e-10 of a barycentric coordinate; slivers, such as the two sheets of a split
// pinch, always go to the exact predicate. A vertex must then clear the other face's plane by
// kPlaneMargin of its distance, far above that rounding.
constexpr double kMinSine = 1e-3;
constexpr double kMaxCoordinateRatio = 1e4;
constexpr double kPlaneMargin = 1e-6;

// Is every vertex of g that f does not share strictly on one side of f's plane (normal n, through
// f's first vertex), clear of it by far more than rounding?
bool clearOfPlane(const std::vector<Vec> &p, const SkinFace &f, const Vec &n, const SkinFace &g)
{
    const Vec &a = p[size_t(f[0])];
    double reach2 = 0;
    double s[3];
    int count = 0;
    for (int v : g) {
        if (v == f[0] || v == f[1] || v == f[2])
            continue;
        const Vec d = p[size_t(v)] - a;
        s[count++] = n.dot(d);
        reach2 = std::max(reach2, d.squaredNorm());
    }
    const double tol2 = kPlaneMargin * kPlaneMargin * n.squaredNorm() * reach2;
    bool above = true, below = true;
    for (int k = 0; k < count; ++k) {
        const bool clear = s[k] * s[k] > tol2;
        above = above && clear && s[k] > 0;
        below = below && clear && s[k] < 0;
    }
    return above || below;
}

} // namespace

FacePlane::FacePlane(const std::vector<Vec> &points, const SkinFace &f)
{
    const Vec &a = points[size_t(f[0])];
    const Vec &b = points[size_t(f[1])];
    const Vec &c = points[size_t(f[2])];
    normal = (b - a).cross(c - a);
    const double longest2
        = std::max({(b - a).squaredNorm(), (c - b).squaredNorm(), (a - c).squaredNorm()});
    const double reach = std::max(
        {a.lpNorm<Eigen::Infinity>(), b.lpNorm<Eigen::Infinity>(), c.lpNorm<Eigen::Infinity>()});
    wellShaped = normal.squaredNorm() >= kMinSine * kMinSine * longest2 * longest2
                 && reach * reach <= kMaxCoordinateRatio * kMaxCoordinateRatio * longest2;
}

int sharedVertices(const SkinFace &f, const SkinFace &g, int *first)
{
    int shared = 0;
    for (int a : f)
        for (int b : g)
            if (a == b && shared++ == 0 && first)
                *first = a;
    return shared;
}

bool apartByPlanes(const std::vector<Vec> &points,
                   const SkinFace &f,
                   const FacePlane &pf,
                   const SkinFace &g,
                   const FacePlane &pg,
                   int shared)
{
    if (shared > 2)
        return true; // the same triangle twice: trianglesIntersect() does not count it
    // Faces across an edge count only where they fold flat onto each other (their normals, the
    // exact test's too, nearly opposite): not where they turn less than a right angle.
    if (shared == 2)
        return pf.normal.dot(pg.normal) >= 0;
    return pf.wellShaped && pg.wellShaped
           && (clearOfPlane(points, f, pf.normal, g) || clearOfPlane(points, g, pg.normal, f));
}

} // namespace nereid
