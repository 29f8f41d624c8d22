#pragma once

#include <Eigen/Core>

#include <cstddef>
#include <cstdint>

namespace nereid {

// The layout of a dense grid of cubic cells over a box, shared by the skin's grids (the
// neighbour lists, the self-intersection search and the face grid), which keep their own
// contents per cell. Cells are numbered x fastest, so a run of cells along x is a run of
// indices.
struct DenseGrid
{
    Eigen::Vector3d lo = Eigen::Vector3d::Zero(); // the low corner
    double cell = 1;                              // the cells' side
    std::int64_t dim[3] = {1, 1, 1};              // cells along each axis

    // Cells of side `cell` over the box [lo, hi], made `growth` times larger as often as it
    // takes to have at most `maxCells` of them (a skin fills few of its box's cells).
    static DenseGrid over(const Eigen::Vector3d &lo,
                          const Eigen::Vector3d &hi,
                          double cell,
                          double maxCells,
                          double growth);

    std::size_t cellCount() const { return std::size_t(dim[0] * dim[1] * dim[2]); }
    // The cell coordinate of x along axis k, clamped to the grid: a point off the box, or not
    // finite, counts in a border cell.
    std::int64_t coordinate(double x, int k) const
    {
        const double t = (x - lo[k]) / cell;
        return t > 0 ? (t < double(dim[k] - 1) ? std::int64_t(t) : dim[k] - 1) : std::int64_t(0);
    }
    std::size_t index(std::int64_t x, std::int64_t y, std::int64_t z) const
    {
        return std::size_t((z * dim[1] + y) * dim[0] + x);
    }
    std::size_t cellOf(const Eigen::Vector3d &p) const
    {
        return index(coordinate(p.x(), 0), coordinate(p.y(), 1), coordinate(p.z(), 2));
    }
};

} // namespace nereid
