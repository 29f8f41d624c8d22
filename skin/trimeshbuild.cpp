#include "skin/trimeshbuild.h"

#include "skin/edgetable.h"

#include <algorithm>

namespace nereid {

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
    size_t added = 0;
    if (!closedManifold) {
        for (const auto &f : faces)
            if (mesh.add_face(VertexHandle(f[0]), VertexHandle(f[1]), VertexHandle(f[2]))
                    .is_valid())
                ++added;
        mesh.update_face_normals();
        return added;
    }
    // Each edge is made when its first face comes, as that face's halfedge; the second face
    // takes the opposite one.
    EdgeTable edges(faces.size() * 3 / 2);
    for (const auto &f : faces) {
        const SkinTriMesh::FaceHandle face = mesh.new_face();
        HalfedgeHandle h[3];
        for (int k = 0; k < 3; ++k) {
            const int from = f[size_t(k)], to = f[size_t((k + 1) % 3)];
            const auto key = EdgeTable::key(std::min(from, to), std::max(from, to));
            if (const int *first = edges.find(key)) {
                h[k] = mesh.opposite_halfedge_handle(HalfedgeHandle(*first));
            } else {
                h[k] = mesh.new_edge(VertexHandle(from), VertexHandle(to));
                edges.insert(key, h[k].idx());
            }
            mesh.set_face_handle(h[k], face);
            // Any outgoing halfedge will do: a closed mesh has no boundary to start from.
            mesh.set_halfedge_handle(VertexHandle(from), h[k]);
        }
        for (int k = 0; k < 3; ++k)
            mesh.set_next_halfedge_handle(h[k], h[(k + 1) % 3]);
        // As add_face() does: the face's halfedge ends at its first corner, so its vertices
        // circulate in the order given.
        mesh.set_halfedge_handle(face, h[2]);
        ++added;
    }
    mesh.update_face_normals();
    return added;
}

} // namespace nereid
