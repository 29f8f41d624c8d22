#include "skin/trimeshbuild.h"

#include <algorithm>
#include <cstdint>

namespace nereid {

namespace {

// Corner c = 3 f + k of the faces stands for the directed edge from faces[f][k] to the next
// corner of face f.
int cornerFrom(const std::vector<SkinFace> &faces, size_t c)
{
    return faces[c / 3][c % 3];
}
int cornerTo(const std::vector<SkinFace> &faces, size_t c)
{
    return faces[c / 3][(c % 3 + 1) % 3];
}

// The corner of the opposite direction for every corner (directed edge) of a closed 2-manifold:
// the corners are sorted into buckets by their edge's lower vertex (counting sort), and each
// is paired inside its bucket. False if some edge has not exactly two corners, one each way.
bool pairCorners(const std::vector<SkinFace> &faces,
                 size_t vertexCount,
                 std::vector<std::uint32_t> &twin)
{
    const size_t corners = 3 * faces.size();
    const auto from = [&](size_t c) { return cornerFrom(faces, c); };
    const auto to = [&](size_t c) { return cornerTo(faces, c); };
    const auto lower = [&](size_t c) { return size_t(std::min(from(c), to(c))); };
    std::vector<std::uint32_t> start(vertexCount + 1, 0);
    for (size_t c = 0; c < corners; ++c) {
        if (from(c) < 0 || to(c) < 0 || size_t(std::max(from(c), to(c))) >= vertexCount)
            return false;
        ++start[lower(c) + 1];
    }
    for (size_t v = 0; v < vertexCount; ++v)
        start[v + 1] += start[v];
    std::vector<std::uint32_t> bucket(corners);
    {
        std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
        for (size_t c = 0; c < corners; ++c)
            bucket[fill[lower(c)]++] = std::uint32_t(c);
    }
    constexpr std::uint32_t kNone = ~std::uint32_t(0);
    twin.assign(corners, kNone);
    for (size_t v = 0; v < vertexCount; ++v)
        for (std::uint32_t i = start[v]; i < start[v + 1]; ++i) {
            const std::uint32_t c = bucket[i];
            if (twin[c] != kNone)
                continue;
            for (std::uint32_t j = i + 1; j < start[v + 1] && twin[c] == kNone; ++j) {
                const std::uint32_t d = bucket[j];
                if (twin[d] == kNone && from(d) == to(c) && to(d) == from(c)) {
                    twin[c] = d;
                    twin[d] = c;
                }
            }
            if (twin[c] == kNone)
                return false;
        }
    return true;
}

} // namespace

size_t fillTriMesh(SkinTriMesh &mesh,
                   const std::vector<Eigen::Vector3d> &points,
                   const std::vector<Eigen::Vector3d> &normals,
                   const std::vector<SkinFace> &faces,
                   bool closedManifold)
{
    using VertexHandle = SkinTriMesh::VertexHandle;
    using HalfedgeHandle = SkinTriMesh::HalfedgeHandle;
    mesh.reserve(points.size(), faces.size() * 3 / 2, faces.size());
    for (size_t i = 0; i < points.size(); ++i) {
        const VertexHandle v
            = mesh.add_vertex(SkinTriMesh::Point(points[i].x(), points[i].y(), points[i].z()));
        const Eigen::Vector3d &n = normals[i];
        mesh.set_normal(v, SkinTriMesh::Normal(n.x(), n.y(), n.z()));
    }
    std::vector<std::uint32_t> twin;
    if (closedManifold && !pairCorners(faces, points.size(), twin))
        closedManifold = false;
    size_t added = 0;
    if (!closedManifold) {
        for (const auto &f : faces)
            if (mesh.add_face(VertexHandle(f[0]), VertexHandle(f[1]), VertexHandle(f[2]))
                    .is_valid())
                ++added;
        mesh.update_face_normals();
        return added;
    }
    // Each edge is made at its first corner; the twin corner takes the opposite halfedge.
    std::vector<HalfedgeHandle> halfedge(twin.size());
    for (size_t c = 0; c < twin.size(); ++c)
        if (c < twin[c]) {
            halfedge[c] = mesh.new_edge(VertexHandle(cornerFrom(faces, c)),
                                        VertexHandle(cornerTo(faces, c)));
            halfedge[twin[c]] = mesh.opposite_halfedge_handle(halfedge[c]);
        }
    for (size_t f = 0; f < faces.size(); ++f) {
        const SkinTriMesh::FaceHandle face = mesh.new_face();
        const HalfedgeHandle *h = &halfedge[3 * f];
        for (int k = 0; k < 3; ++k) {
            mesh.set_face_handle(h[k], face);
            mesh.set_next_halfedge_handle(h[k], h[(k + 1) % 3]);
            // Any outgoing halfedge will do: a closed mesh has no boundary to start from.
            mesh.set_halfedge_handle(VertexHandle(faces[f][size_t(k)]), h[k]);
        }
        // As add_face() does: the face's halfedge ends at its first corner, so its vertices
        // circulate in the order given.
        mesh.set_halfedge_handle(face, h[2]);
        ++added;
    }
    mesh.update_face_normals();
    return added;
}

} // namespace nereid
