#include "model/collisionindex.h"

#include <algorithm>
#include <cmath>

namespace nereid {

namespace {
// Cells per axis a single ball may span before the cell size grows to bound query cost.
constexpr double kLargestSpan = 4.0;
// A ball (or query) covering more cells than this is handled without the grid.
constexpr long long kMaxCells = 4096;

long long cellCount(const Eigen::Vector3i &low, const Eigen::Vector3i &high)
{
    return (static_cast<long long>(high.x()) - low.x() + 1)
           * (static_cast<long long>(high.y()) - low.y() + 1)
           * (static_cast<long long>(high.z()) - low.z() + 1);
}
} // namespace

void CollisionIndex::build(const std::vector<Eigen::Vector3d> &centers,
                           const std::vector<double> &radii)
{
    std::vector<double> present;
    present.reserve(radii.size());
    for (double r : radii) {
        if (r > 0 && std::isfinite(r))
            present.push_back(r);
    }
    m_cellSize = 2.0;
    if (!present.empty()) {
        std::nth_element(present.begin(), present.begin() + present.size() / 2, present.end());
        const double median = present[present.size() / 2];
        const double largest = *std::max_element(present.begin(), present.end());
        m_cellSize = std::max(2.0 * median, 2.0 * largest / kLargestSpan);
    }
    m_cells.clear();
    m_oversized.clear();
    m_cells.reserve(present.size());
    m_entries.assign(centers.size(), Entry());
    for (std::size_t slot = 0; slot < centers.size(); ++slot) {
        if (radii[slot] > 0)
            insert(static_cast<int>(slot), centers[slot], radii[slot]);
    }
}

Eigen::Vector3i CollisionIndex::cellOf(const Eigen::Vector3d &point) const
{
    // Clamp so a far-away (or non-finite) ball cannot overflow the integer cell coordinates.
    auto axis = [this](double v) {
        const double cell = std::floor(v / m_cellSize);
        return static_cast<int>(std::clamp(std::isfinite(cell) ? cell : 0.0, -1e6, 1e6));
    };
    return {axis(point.x()), axis(point.y()), axis(point.z())};
}

CollisionIndex::CellKey CollisionIndex::keyOf(int x, int y, int z)
{
    const auto part = [](int v) { return static_cast<std::uint64_t>(v + (1 << 20)) & 0x1FFFFF; };
    return (part(x) << 42) | (part(y) << 21) | part(z);
}

void CollisionIndex::insert(int slot, const Eigen::Vector3d &center, double radius)
{
    if (slot >= static_cast<int>(m_entries.size()))
        m_entries.resize(slot + 1);
    Entry &entry = m_entries[slot];
    if (entry.present)
        remove(slot);
    const Eigen::Vector3d extent = Eigen::Vector3d::Constant(radius);
    entry.low = cellOf(center - extent);
    entry.high = cellOf(center + extent);
    entry.present = true;
    entry.oversized = cellCount(entry.low, entry.high) > kMaxCells;
    if (entry.oversized) {
        m_oversized.push_back(slot);
        return;
    }
    for (int x = entry.low.x(); x <= entry.high.x(); ++x)
        for (int y = entry.low.y(); y <= entry.high.y(); ++y)
            for (int z = entry.low.z(); z <= entry.high.z(); ++z)
                m_cells[keyOf(x, y, z)].push_back(slot);
}

void CollisionIndex::remove(int slot)
{
    if (slot >= static_cast<int>(m_entries.size()) || !m_entries[slot].present)
        return;
    Entry &entry = m_entries[slot];
    entry.present = false;
    if (entry.oversized) {
        m_oversized.erase(std::find(m_oversized.begin(), m_oversized.end(), slot));
        return;
    }
    for (int x = entry.low.x(); x <= entry.high.x(); ++x) {
        for (int y = entry.low.y(); y <= entry.high.y(); ++y) {
            for (int z = entry.low.z(); z <= entry.high.z(); ++z) {
                const auto it = m_cells.find(keyOf(x, y, z));
                if (it == m_cells.end())
                    continue;
                auto &slotList = it->second;
                const auto found = std::find(slotList.begin(), slotList.end(), slot);
                if (found != slotList.end()) {
                    *found = slotList.back();
                    slotList.pop_back();
                }
                if (slotList.empty())
                    m_cells.erase(it);
            }
        }
    }
}

void CollisionIndex::query(const Eigen::Vector3d &center,
                           double radius,
                           const std::function<void(int slot)> &visit) const
{
    if (m_visitStamp.size() < m_entries.size())
        m_visitStamp.resize(m_entries.size(), 0);
    if (++m_stamp == 0) {
        std::fill(m_visitStamp.begin(), m_visitStamp.end(), 0);
        m_stamp = 1;
    }
    const Eigen::Vector3d extent = Eigen::Vector3d::Constant(radius);
    const Eigen::Vector3i low = cellOf(center - extent);
    const Eigen::Vector3i high = cellOf(center + extent);
    auto visitOnce = [&](int slot) {
        if (m_visitStamp[slot] != m_stamp) {
            m_visitStamp[slot] = m_stamp;
            visit(slot);
        }
    };
    for (int slot : m_oversized)
        visitOnce(slot);
    if (cellCount(low, high) > kMaxCells) {
        for (int slot = 0; slot < static_cast<int>(m_entries.size()); ++slot) {
            if (m_entries[slot].present)
                visitOnce(slot);
        }
        return;
    }
    for (int x = low.x(); x <= high.x(); ++x) {
        for (int y = low.y(); y <= high.y(); ++y) {
            for (int z = low.z(); z <= high.z(); ++z) {
                const auto it = m_cells.find(keyOf(x, y, z));
                if (it == m_cells.end())
                    continue;
                for (int slot : it->second)
                    visitOnce(slot);
            }
        }
    }
}

} // namespace nereid
