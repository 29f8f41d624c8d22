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

#include <algorithm>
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

// Exact distances from points to a triangle mesh: the faces bucketed by their bounding boxes
// in a uniform grid (cells of about twice the mean edge), searched within a bound. The faces
// around a point's nearest vertices are not enough: next to a patch of tiny faces (a thin arm's
// tip) the nearest vertices may all be theirs while a large face passes much closer.
class MeshDistance
{
public:
    MeshDistance(const std::vector<Eigen::Vector3d> &p, const std::vector<SkinFace> &f)
        : m_p(p)
        , m_f(f)
        , m_seen(f.size(), 0)
    {
        if (f.empty())
            return;
        double edges = 0;
        m_lo = m_hi = p[size_t(f[0][0])];
        for (const auto &t : f)
            for (int k = 0; k < 3; ++k) {
                edges += (p[size_t(t[size_t(k)])] - p[size_t(t[size_t((k + 1) % 3)])]).norm();
                m_lo = m_lo.cwiseMin(p[size_t(t[size_t(k)])]);
                m_hi = m_hi.cwiseMax(p[size_t(t[size_t(k)])]);
            }
        if (!m_lo.allFinite() || !m_hi.allFinite()) {
            // No grid for a broken mesh: one cell, searched whole.
            m_lo = m_hi = Eigen::Vector3d::Zero();
            for (size_t i = 0; i < f.size(); ++i)
                m_cells[0].push_back(int(i));
            return;
        }
        // Coarsened until there are at most a few cells per face.
        m_cell = std::max(2 * edges / double(3 * f.size()), 1e-9);
        for (;;) {
            double cells = 1;
            for (int k = 0; k < 3; ++k)
                cells *= std::floor((m_hi[k] - m_lo[k]) / m_cell) + 1;
            if (cells <= 8.0 * double(f.size()) + 64)
                break;
            m_cell *= 1.5;
        }
        for (int k = 0; k < 3; ++k)
            m_dims[k] = int((m_hi[k] - m_lo[k]) / m_cell) + 1;
        m_cells.resize(size_t(m_dims[0]) * size_t(m_dims[1]) * size_t(m_dims[2]));
        for (size_t i = 0; i < f.size(); ++i) {
            const auto &t = f[i];
            const Eigen::Vector3d a = p[size_t(t[0])], b = p[size_t(t[1])], c = p[size_t(t[2])];
            forCells(a.cwiseMin(b).cwiseMin(c), a.cwiseMax(b).cwiseMax(c), [&](size_t cell) {
                m_cells[cell].push_back(int(i));
            });
        }
    }

    // The distance from q to the nearest face, given that some face lies within `bound`.
    double distance(const Eigen::Vector3d &q, double bound)
    {
        ++m_stamp;
        double best = bound;
        const Eigen::Vector3d reach = Eigen::Vector3d::Constant(bound);
        forCells(q - reach, q + reach, [&](size_t cell) {
            for (int face : m_cells[cell]) {
                if (m_seen[size_t(face)] == m_stamp)
                    continue;
                m_seen[size_t(face)] = m_stamp;
                const auto &t = m_f[size_t(face)];
                best = std::min(
                    best,
                    (closestOnTriangle(q, m_p[size_t(t[0])], m_p[size_t(t[1])], m_p[size_t(t[2])])
                     - q)
                        .norm());
            }
        });
        return best;
    }

private:
    template<typename Visit>
    void forCells(const Eigen::Vector3d &from, const Eigen::Vector3d &to, Visit visit) const
    {
        if (m_dims[0] * m_dims[1] * m_dims[2] == 1) {
            visit(size_t(0));
            return;
        }
        // Clamped as doubles: an unbounded search reaches far past the grid.
        const auto index = [&](double x, int k) {
            return int(std::clamp(std::floor((x - m_lo[k]) / m_cell), 0.0, double(m_dims[k] - 1)));
        };
        int lo[3], hi[3];
        for (int k = 0; k < 3; ++k) {
            lo[k] = index(from[k], k);
            hi[k] = index(to[k], k);
        }
        for (int x = lo[0]; x <= hi[0]; ++x)
            for (int y = lo[1]; y <= hi[1]; ++y)
                for (int z = lo[2]; z <= hi[2]; ++z)
                    visit((size_t(x) * size_t(m_dims[1]) + size_t(y)) * size_t(m_dims[2])
                          + size_t(z));
    }

    const std::vector<Eigen::Vector3d> &m_p;
    const std::vector<SkinFace> &m_f;
    Eigen::Vector3d m_lo = Eigen::Vector3d::Zero(), m_hi = Eigen::Vector3d::Zero();
    double m_cell = 1;
    int m_dims[3] = {1, 1, 1};
    std::vector<std::vector<int>> m_cells = std::vector<std::vector<int>>(1);
    std::vector<unsigned> m_seen;
    unsigned m_stamp = 0;
};

// The worst point of each side and how far it is, in local radii.
struct SkinDistance
{
    double meshToSolid = 0, solidToMesh = 0;
    Eigen::Vector3d worstMeshPoint = Eigen::Vector3d::Zero();
    Eigen::Vector3d worstSolidPoint = Eigen::Vector3d::Zero();
};

// Mesh -> solid over every vertex and face centre; solid -> mesh over the dense sampling, each
// point's distance to the nearest face (bounded first by the faces around its nearest vertex).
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
    if (f.empty())
        return out;

    std::vector<std::vector<int>> vertexFaces(p.size());
    for (size_t i = 0; i < f.size(); ++i)
        for (int k : f[i])
            vertexFaces[size_t(k)].push_back(int(i));
    const PointIndex index(p);
    MeshDistance mesh(p, f);
    for (const Eigen::Vector3d &q : denseSolidSamples(solid)) {
        std::uint32_t idx[1];
        double d2[1];
        double bound = 1e300;
        if (index.nearest(q, 1, idx, d2) == 1)
            for (int face : vertexFaces[idx[0]]) {
                const auto &t = f[size_t(face)];
                bound = std::min(
                    bound,
                    (closestOnTriangle(q, p[size_t(t[0])], p[size_t(t[1])], p[size_t(t[2])]) - q)
                        .norm());
            }
        const double r = mesh.distance(q, bound) / solid.localRadius(q);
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
