#pragma once

#include <Eigen/Core>
#include <nanoflann.hpp>

#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

namespace nereid {

// A static kd-tree (nanoflann) over a set of 3D points, for radius and k-nearest queries.
// The points are referenced, not copied: keep them alive and unchanged while the index lives.
class PointIndex
{
public:
    explicit PointIndex(const std::vector<Eigen::Vector3d> &points)
        : m_adaptor{&points}
        , m_tree(3, m_adaptor, nanoflann::KDTreeSingleIndexAdaptorParams(12))
    {}

    // Indices and squared distances of the points within `radius` of p (unsorted).
    void radius(const Eigen::Vector3d &p,
                double radius,
                std::vector<std::pair<std::uint32_t, double>> &out) const
    {
        out.clear();
        m_tree.radiusSearch(p.data(), radius * radius, out, nanoflann::SearchParams(32, 0, false));
    }
    // The k nearest points of p; returns how many were found.
    std::size_t nearest(const Eigen::Vector3d &p,
                        std::size_t k,
                        std::uint32_t *indices,
                        double *sqDists) const
    {
        return m_tree.knnSearch(p.data(), k, indices, sqDists);
    }

private:
    struct Adaptor
    {
        const std::vector<Eigen::Vector3d> *points;
        std::size_t kdtree_get_point_count() const { return points->size(); }
        double kdtree_get_pt(std::size_t i, std::size_t dim) const
        {
            return (*points)[i][long(dim)];
        }
        template<class BBox>
        bool kdtree_get_bbox(BBox &) const
        {
            return false;
        }
    };
    using Tree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, Adaptor>,
                                                     Adaptor,
                                                     3,
                                                     std::uint32_t>;
    Adaptor m_adaptor;
    Tree m_tree;
};

} // namespace nereid
