#include "views/skinsnapshot.h"

#include "views/drawingorigin.h"

#include <limits>

namespace nereid {

std::shared_ptr<SkinGeometry> skinGeometry(const SkinTriMesh &mesh)
{
    auto geometry = std::make_shared<SkinGeometry>();
    const std::size_t vertexCount = mesh.n_vertices();
    std::vector<Eigen::Vector3d> normals(vertexCount, Eigen::Vector3d::Zero());
    geometry->indices.reserve(mesh.n_faces() * 3);
    for (const auto face : mesh.faces()) {
        std::array<int, 3> corner{};
        int k = 0;
        for (const auto vertex : mesh.fv_range(face)) {
            if (k < 3)
                corner[std::size_t(k)] = vertex.idx();
            ++k;
        }
        if (k != 3)
            continue;
        const auto point = [&](int i) {
            const auto &p = mesh.point(SkinTriMesh::VertexHandle(i));
            return Eigen::Vector3d(p[0], p[1], p[2]);
        };
        // The cross product's length is twice the area: an area-weighted sum.
        const Eigen::Vector3d n
            = (point(corner[1]) - point(corner[0])).cross(point(corner[2]) - point(corner[0]));
        for (int i : corner) {
            normals[std::size_t(i)] += n;
            geometry->indices.push_back(quint32(i));
        }
    }
    Eigen::Vector3d low = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
    Eigen::Vector3d high = -low;
    for (std::size_t i = 0; i < vertexCount; ++i) {
        const auto &p = mesh.point(SkinTriMesh::VertexHandle(int(i)));
        low = low.cwiseMin(Eigen::Vector3d(p[0], p[1], p[2]));
        high = high.cwiseMax(Eigen::Vector3d(p[0], p[1], p[2]));
    }
    geometry->origin = drawingOrigin(low, high, Eigen::Vector3d::Zero());
    geometry->vertices.reserve(vertexCount * 6);
    for (std::size_t i = 0; i < vertexCount; ++i) {
        const auto &q = mesh.point(SkinTriMesh::VertexHandle(int(i)));
        const Eigen::Vector3d p = Eigen::Vector3d(q[0], q[1], q[2]) - geometry->origin;
        const Eigen::Vector3d n = normals[i].normalized();
        geometry->vertices.insert(
            geometry->vertices.end(),
            {float(p.x()), float(p.y()), float(p.z()), float(n.x()), float(n.y()), float(n.z())});
    }
    return geometry;
}

} // namespace nereid
