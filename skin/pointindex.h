#pragma once

#include <Eigen/Core>
#include <nanoflann.hpp>

#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

namespace nereid {

// Offers candidate `index` at squared distance d2 to a list of at most k nearest points
// (indices and sqDists, nearest first, `found` long); returns the list's new length.
inline std::size_t keepNearest(std::uint32_t index,
                               double d2,
                               std::size_t k,
                               std::size_t found,
                               std::uint32_t *indices,
                               double *sqDists)
{
    if (k == 0 || (found == k && d2 >= sqDists[k - 1]))
        return found;
    std::size_t slot = found < k ? found++ : k - 1;
    for (; slot > 0 && sqDists[slot - 1] > d2; --slot) {
        sqDists[slot] = sqDists[slot - 1];
        indices[slot] = indices[slot - 1];
    }
    sqDists[slot] = d2;
    indices[slot] = index;
    return found;
}

// A static kd-tree (nanoflann) over a set of 3D points, for radius and k-nearest queries.
// The points are referenced, not copied: keep them alive and the ones present at construction
// unchanged while the index lives. Points appended to the vector later are searched one by one
// (so a pass that adds a few points can keep one index instead of building another).
class PointIndex
{
public:
    explicit PointIndex(const std::vector<Eigen::Vector3d> &points)
        : m_points(points)
        , m_indexed(points.size())
        , m_adaptor{&points}
        , m_tree(3, m_adaptor, nanoflann::KDTreeSingleIndexAdaptorParams(12))
    {}

    // Indices and squared distances of the points within `radius` of p (unsorted).
    void radius(const Eigen::Vector3d &p,
                double radius,
                std::vector<std::pair<std::uint32_t, double>> &out) const
    {
        out.clear();
        const double r2 = radius * radius;
        m_tree.radiusSearch(p.data(), r2, out, nanoflann::SearchParams(32, 0, false));
        for (std::size_t i = m_indexed; i < m_points.size(); ++i) {
            const double d2 = (m_points[i] - p).squaredNorm();
            if (d2 < r2) // as the tree counts them
                out.emplace_back(std::uint32_t(i), d2);
        }
    }
    // The k nearest points of p, nearest first; returns how many were found.
    std::size_t nearest(const Eigen::Vector3d &p,
                        std::size_t k,
                        std::uint32_t *indices,
                        double *sqDists) const
    {
        std::size_t found = m_tree.knnSearch(p.data(), k, indices, sqDists);
        for (std::size_t i = m_indexed; i < m_points.size(); ++i)
            found = keepNearest(
                std::uint32_t(i), (m_points[i] - p).squaredNorm(), k, found, indices, sqDists);
        return found;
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
    const std::vector<Eigen::Vector3d> &m_points;
    std::size_t m_indexed; // points in the tree: the first ones
    Adaptor m_adaptor;
    Tree m_tree;
};

} // namespace nereid
