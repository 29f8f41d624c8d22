#pragma once

#include <Eigen/Core>

#include <cstdint>
#include <functional>
#include <unordered_map>
#include <vector>

namespace nereid {

/// A hashed uniform grid over balls (by slot) for collision queries. A ball is entered in every
/// cell its bounding box overlaps; the cell size is chosen from the radii so that most balls
/// fill one to eight cells. Updating one ball costs only its own cells.
class CollisionIndex
{
public:
    /// Builds the index over the balls with radii[slot] > 0, picking the cell size from them.
    void build(const std::vector<Eigen::Vector3d> &centers, const std::vector<double> &radii);

    void insert(int slot, const Eigen::Vector3d &center, double radius);
    void remove(int slot);
    void update(int slot, const Eigen::Vector3d &center, double radius)
    {
        remove(slot);
        insert(slot, center, radius);
    }

    /// Calls \a visit once for every slot whose ball may touch the sphere (center, radius).
    void query(const Eigen::Vector3d &center,
               double radius,
               const std::function<void(int slot)> &visit) const;

    double cellSize() const { return m_cellSize; }

private:
    using CellKey = std::uint64_t;
    struct Entry
    {
        Eigen::Vector3i low{0, 0, 0}, high{-1, -1, -1};
        bool present = false;
        bool oversized = false;
    };
    Eigen::Vector3i cellOf(const Eigen::Vector3d &point) const;
    static CellKey keyOf(int x, int y, int z);

    double m_cellSize = 1.0;
    std::unordered_map<CellKey, std::vector<int>> m_cells;
    std::vector<Entry> m_entries;
    std::vector<int> m_oversized; ///< balls spanning too many cells, visited by every query
    mutable std::vector<std::uint32_t> m_visitStamp;
    mutable std::uint32_t m_stamp = 0;
};

} // namespace nereid
