#include "skin/neighbourlists.h"

#include "skin/densegrid.h"
#include "skin/parallel.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace nereid {

namespace {

using Vec = Eigen::Vector3d;

// Points per block handed to a thread.
constexpr std::size_t kQueryBlock = 1024;
// Most cells the dense grid may have, per point, beyond which its cells are made larger...
constexpr double kCellsPerPoint = 8;
// ...this many times at a time.
constexpr double kCellGrowth = 1.5;

} // namespace

NeighbourLists neighboursWithin(const std::vector<Vec> &points, const std::vector<double> &radius)
{
    const std::size_t n = points.size();
    NeighbourLists out;
    out.start.assign(n + 1, 0);
    if (n < 2 || radius.size() != n)
        return out;
    Vec lo = Vec::Constant(1e300), hi = Vec::Constant(-1e300);
    for (const Vec &p : points)
        if (p.allFinite()) {
            lo = lo.cwiseMin(p);
            hi = hi.cwiseMax(p);
        }
    // The median of the radii of the points that look (a radius of 0 asks for nothing).
    std::vector<double> asked;
    asked.reserve(n);
    for (const double r : radius)
        if (r > 0 && std::isfinite(r))
            asked.push_back(r);
    if (asked.empty() || !(lo.array() <= hi.array()).all())
        return out;
    std::nth_element(asked.begin(), asked.begin() + long(asked.size() / 2), asked.end());
    // Any cell size finds every neighbour; the median radius keeps most queries to a few
    // cells. The grid is dense, so it is coarsened until it has a few cells per point.
    const DenseGrid grid = DenseGrid::over(
        lo, hi, asked[asked.size() / 2], kCellsPerPoint * double(n) + 64, kCellGrowth);
    const std::size_t cellCount = grid.cellCount();
    std::vector<std::uint32_t> cellStart(cellCount + 1, 0);
    std::vector<std::uint32_t> cellOf(n);
    for (std::size_t i = 0; i < n; ++i) {
        const Vec &p = points[i];
        cellOf[i] = std::uint32_t(grid.cellOf(p));
        ++cellStart[cellOf[i] + 1];
    }
    for (std::size_t c = 0; c < cellCount; ++c)
        cellStart[c + 1] += cellStart[c];
    // The points in cell order (by index within a cell), with their positions beside them so
    // the queries read memory in order.
    std::vector<std::uint32_t> member(n);
    std::vector<Vec> memberPoint(n);
    {
        std::vector<std::uint32_t> fill(cellStart.begin(), cellStart.end() - 1);
        for (std::size_t i = 0; i < n; ++i) {
            const std::uint32_t slot = fill[cellOf[i]]++;
            member[slot] = std::uint32_t(i);
            memberPoint[slot] = points[i];
        }
    }
    std::vector<std::vector<int>> blockLists((n + kQueryBlock - 1) / kQueryBlock);
    parallelBlocks(n, kQueryBlock, [&](std::size_t begin, std::size_t end, std::size_t block) {
        std::vector<int> &list = blockLists[block];
        std::size_t used = 0; // list's entries in use (it is grown ahead of the writes)
        for (std::size_t i = begin; i < end; ++i) {
            const Vec &q = points[i];
            const double r = radius[i];
            if (!q.allFinite() || !(r > 0) || !std::isfinite(r))
                continue;
            const double r2 = r * r;
            std::int64_t from[3], to[3];
            for (int k = 0; k < 3; ++k) {
                from[k] = grid.coordinate(q[k] - r, k);
                to[k] = grid.coordinate(q[k] + r, k);
            }
            const std::size_t before = used;
            for (std::int64_t z = from[2]; z <= to[2]; ++z)
                for (std::int64_t y = from[1]; y <= to[1]; ++y) {
                    // A run of cells along x is one run of members. Each is written and kept
                    // if near enough, without a branch: which candidates pass is unpredictable,
                    // and the mispredictions took a third of the time.
                    const std::size_t row = grid.index(0, y, z);
                    const std::uint32_t first = cellStart[row + std::size_t(from[0])];
                    const std::uint32_t last = cellStart[row + std::size_t(to[0]) + 1];
                    if (list.size() < used + (last - first))
                        list.resize(std::max(2 * list.size(), used + (last - first) + 1024));
                    int *slot = list.data();
                    for (std::uint32_t s = first; s < last; ++s) {
                        const Vec &x = memberPoint[s];
                        const double dx = q.x() - x.x(), dy = q.y() - x.y(), dz = q.z() - x.z();
                        slot[used] = int(member[s]);
                        used += std::size_t((dx * dx + dy * dy + dz * dz < r2) & (member[s] != i));
                    }
                }
            out.start[i + 1] = used - before;
        }
        list.resize(used);
    });
    for (std::size_t i = 0; i < n; ++i)
        out.start[i + 1] += out.start[i];
    out.list.reserve(out.start[n]);
    for (const auto &list : blockLists) // blocks cover [0, n) in order
        out.list.insert(out.list.end(), list.begin(), list.end());
    return out;
}

} // namespace nereid
