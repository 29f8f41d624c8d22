#pragma once

// Small meshes whose shape is known, for the tests of the skin's mesh passes.

#include "skin/ballpivoting.h"

#include <Eigen/Core>

#include <cmath>
#include <numbers>
#include <utility>
#include <vector>

namespace nereid::testing {

struct TestMesh
{
    std::vector<Eigen::Vector3d> points;
    std::vector<SkinFace> faces;

    // The index of point p, added if no point lies within 1e-12 of it.
    int pointAt(const Eigen::Vector3d &p)
    {
        for (size_t i = 0; i < points.size(); ++i)
            if ((points[i] - p).norm() < 1e-12)
                return int(i);
        points.push_back(p);
        return int(points.size()) - 1;
    }
};

// A unit sphere of `rings` latitude bands and `segments` meridians, faces counter-clockwise seen
// from outside; the north pole is point 0, the south pole the last.
inline TestMesh uvSphere(int rings, int segments)
{
    TestMesh m;
    m.points.push_back({0, 0, 1});
    for (int r = 1; r < rings; ++r) {
        const double theta = std::numbers::pi * r / rings;
        for (int s = 0; s < segments; ++s) {
            const double phi = 2 * std::numbers::pi * s / segments;
            m.points.push_back({std::sin(theta) * std::cos(phi),
                                std::sin(theta) * std::sin(phi),
                                std::cos(theta)});
        }
    }
    m.points.push_back({0, 0, -1});
    const int south = int(m.points.size()) - 1;
    const auto at = [&](int r, int s) { return 1 + (r - 1) * segments + (s % segments); };
    for (int s = 0; s < segments; ++s) {
        m.faces.push_back({0, at(1, s), at(1, s + 1)});
        for (int r = 1; r + 1 < rings; ++r) {
            m.faces.push_back({at(r, s), at(r + 1, s), at(r + 1, s + 1)});
            m.faces.push_back({at(r, s), at(r + 1, s + 1), at(r, s + 1)});
        }
        m.faces.push_back({at(rings - 1, s), south, at(rings - 1, s + 1)});
    }
    return m;
}

// Appends `piece` to `m`, each of its points p at shift + scale * p, turned inside out if
// `inverted`; returns the index of its first point.
inline int appendMesh(TestMesh &m,
                      const TestMesh &piece,
                      const Eigen::Vector3d &shift,
                      double scale = 1,
                      bool inverted = false)
{
    const int offset = int(m.points.size());
    for (const Eigen::Vector3d &p : piece.points)
        m.points.push_back(shift + scale * p);
    for (SkinFace f : piece.faces) {
        for (int &v : f)
            v += offset;
        if (inverted)
            std::swap(f[1], f[2]);
        m.faces.push_back(f);
    }
    return offset;
}

} // namespace nereid::testing
