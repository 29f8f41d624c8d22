#pragma once

// The two-sided distance between a skin and the exact solid it stands for, in local radii (the
// radius of the nearest ball, or the smaller radius of the nearest cone, shrunk): the issue's
// Hausdorff bound is 5%. Computed independently of the pipeline: the solid's analytic signed
// distance for mesh points, and for the other side a dense sampling of the solid's surface
// searched against the mesh's faces.

#include "skin/ballpivoting.h"
#include "skin/pointindex.h"
#include "skin/solid.h"
#include "tests/skin/creatures.h"

#include <Eigen/Geometry>

#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

namespace nereid::testing {

// Closest point on triangle (a, b, c) to p (Ericson, Real-Time Collision Detection 5.1.5).
inline Eigen::Vector3d closestOnTriangle(const Eigen::Vector3d &p,
                                         const Eigen::Vector3d &a,
                                         const Eigen::Vector3d &b,
                                         const Eigen::Vector3d &c)
{
    const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
    const double d1 = ab.dot(ap), d2 = ac.dot(ap);
    if (d1 <= 0 && d2 <= 0)
        return a;
    const Eigen::Vector3d bp = p - b;
    const double d3 = ab.dot(bp), d4 = ac.dot(bp);
    if (d3 >= 0 && d4 <= d3)
        return b;
    const double vc = d1 * d4 - d3 * d2;
    if (vc <= 0 && d1 >= 0 && d3 <= 0)
        return a + d1 / (d1 - d3) * ab;
    const Eigen::Vector3d cp = p - c;
    const double d5 = ab.dot(cp), d6 = ac.dot(cp);
    if (d6 >= 0 && d5 <= d6)
        return c;
    const double vb = d5 * d2 - d1 * d6;
    if (vb <= 0 && d2 >= 0 && d6 <= 0)
        return a + d2 / (d2 - d6) * ac;
    const double va = d3 * d6 - d5 * d4;
    if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
        return b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b);
    const double denom = 1 / (va + vb + vc);
    return a + ab * (vb * denom) + ac * (vc * denom);
}

// A dense sampling of the exact solid's surface: points on every primitive not covered by
// another one (spacing about 4% of the local radius).
inline std::vector<Eigen::Vector3d> denseSolidSamples(const SkinSolid &solid)
{
    std::vector<Eigen::Vector3d> out;
    const int ballPoints = 1200;
    const double golden = std::numbers::pi * (3 - std::sqrt(5.0));
    const auto keep = [&](const Eigen::Vector3d &p, int own) {
        bool covered = false;
        solid.forEachNear(p, [&](int other) {
            if (other != own && solid.primitiveDistance(other, p) < 0)
                covered = true;
        });
        if (!covered)
            out.push_back(p);
    };
    for (int b = 0; b < solid.ballCount(); ++b)
        for (int k = 0; k < ballPoints; ++k) {
            const double z = 1 - (2 * k + 1.0) / ballPoints;
            const double rho = std::sqrt(std::max(0.0, 1 - z * z));
            keep(solid.ballPoint(
                     b, Eigen::Vector3d(rho * std::cos(golden * k), rho * std::sin(golden * k), z)),
                 b);
        }
    for (int c = solid.ballCount(); c < solid.primitiveCount(); ++c) {
        const Eigen::Vector3d u = solid.coneAxis(c);
        const Eigen::Vector3d e1 = perpendicularTo(u);
        const Eigen::Vector3d e2 = u.cross(e1);
        for (int i = 0; i <= 30; ++i)
            for (int k = 0; k < 90; ++k) {
                const double phi = 2 * std::numbers::pi * (k + 0.5 * (i % 2)) / 90;
                keep(solid.conePoint(c, i / 30.0, std::cos(phi) * e1 + std::sin(phi) * e2), c);
            }
    }
    return out;
}

// The worst point of each side and how far it is, in local radii.
struct SkinDistance
{
    double meshToSolid = 0, solidToMesh = 0;
    Eigen::Vector3d worstMeshPoint = Eigen::Vector3d::Zero();
    Eigen::Vector3d worstSolidPoint = Eigen::Vector3d::Zero();
};

// Mesh -> solid over every vertex and face centre; solid -> mesh over the dense sampling, each
// point searched among the faces around its eight nearest vertices.
inline SkinDistance skinDistance(const SkinSolid &solid,
                                 const std::vector<Eigen::Vector3d> &p,
                                 const std::vector<SkinFace> &f)
{
    SkinDistance out;
    const auto noteMesh = [&](const Eigen::Vector3d &q) {
        const double r = std::abs(solid.distance(q)) / solid.localRadius(q);
        if (r > out.meshToSolid) {
            out.meshToSolid = r;
            out.worstMeshPoint = q;
        }
    };
    for (const Eigen::Vector3d &q : p)
        noteMesh(q);
    for (const auto &face : f)
        noteMesh((p[size_t(face[0])] + p[size_t(face[1])] + p[size_t(face[2])]) / 3);

    std::vector<std::vector<int>> vertexFaces(p.size());
    for (size_t i = 0; i < f.size(); ++i)
        for (int k : f[i])
            vertexFaces[size_t(k)].push_back(int(i));
    const PointIndex index(p);
    for (const Eigen::Vector3d &q : denseSolidSamples(solid)) {
        std::uint32_t idx[8];
        double d2[8];
        const size_t n = index.nearest(q, 8, idx, d2);
        double best = 1e300;
        for (size_t k = 0; k < n; ++k)
            for (int face : vertexFaces[idx[k]]) {
                const auto &t = f[size_t(face)];
                best = std::min(
                    best,
                    (closestOnTriangle(q, p[size_t(t[0])], p[size_t(t[1])], p[size_t(t[2])]) - q)
                        .norm());
            }
        const double r = best / solid.localRadius(q);
        if (r > out.solidToMesh) {
            out.solidToMesh = r;
            out.worstSolidPoint = q;
        }
    }
    return out;
}

// Where a point lies, for reports: its nearest primitive (a ball's radius, or a cone's two radii),
// its signed distance and the gaps to the second and third nearest primitives, in local radii (a
// small gap means a crease or a seam; two, a corner).
inline std::string describePoint(const SkinSolid &solid,
                                 const SkinInput &in,
                                 const Eigen::Vector3d &q)
{
    const double alpha = solid.alpha();
    double d1 = 1e300, d2 = 1e300, d3 = 1e300;
    int p1 = -1, p2 = -1;
    solid.forEachNear(q, [&](int prim) {
        const double d = solid.primitiveDistance(prim, q);
        if (std::abs(d) < std::abs(d1)) {
            d3 = d2;
            d2 = d1;
            p2 = p1;
            d1 = d;
            p1 = prim;
        } else if (std::abs(d) < std::abs(d2)) {
            d3 = d2;
            d2 = d;
            p2 = prim;
        } else if (std::abs(d) < std::abs(d3)) {
            d3 = d;
        }
    });
    if (p1 < 0)
        return "far";
    const auto number = [](double x) {
        char text[32];
        std::snprintf(text, sizeof text, "%.3f", x);
        return std::string(text);
    };
    const auto name = [&](int prim) {
        if (prim < 0)
            return std::string("none");
        const auto [a, b] = solid.coneBalls(prim);
        return solid.isCone(prim) ? number(alpha * in.balls[size_t(a)].radius) + "~"
                                        + number(alpha * in.balls[size_t(b)].radius)
                                  : "ball " + number(alpha * in.balls[size_t(a)].radius);
    };
    const double lr = solid.primitiveRadius(p1);
    char where[96];
    std::snprintf(where, sizeof where, "(%.4f %.4f %.4f) ", q.x(), q.y(), q.z());
    return where + name(p1) + " d " + number(d1 / lr) + " | 2nd " + name(p2)
           + (p2 >= 0 && solid.isSmoothNeighbour(p1, p2) ? " (smooth)" : "") + " gap "
           + number(p2 >= 0 ? std::abs(d2) / lr : -1) + ", 3rd gap "
           + number(d3 < 1e300 ? std::abs(d3) / lr : -1);
}

} // namespace nereid::testing
