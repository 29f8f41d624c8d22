#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace nereid {

// A hash table from directed edges (a, b) of vertex indices (or any 64-bit key but all ones) to
// ints, for the hot loops of the skin: open addressing with linear probing in two flat arrays,
// backward-shift deletion, grown at half load, so no allocation per entry (std::unordered_map's
// node per entry dominated ball pivoting's profile).
class EdgeTable
{
public:
    explicit EdgeTable(std::size_t expected = 16) { rehash(capacityFor(expected)); }

    static std::uint64_t key(int a, int b)
    {
        return (std::uint64_t(std::uint32_t(a)) << 32) | std::uint32_t(b);
    }

    std::size_t size() const { return m_size; }
    bool contains(std::uint64_t k) const { return m_keys[slotOf(k)] == k; }
    // The value stored for k, or nullptr.
    int *find(std::uint64_t k)
    {
        const std::size_t s = slotOf(k);
        return m_keys[s] == k ? &m_values[s] : nullptr;
    }
    const int *find(std::uint64_t k) const
    {
        const std::size_t s = slotOf(k);
        return m_keys[s] == k ? &m_values[s] : nullptr;
    }
    // Adds k -> value; false (and nothing changed) if k is present.
    bool insert(std::uint64_t k, int value)
    {
        if (2 * (m_size + 1) > m_keys.size())
            rehash(2 * m_keys.size());
        const std::size_t s = slotOf(k);
        if (m_keys[s] == k)
            return false;
        m_keys[s] = k;
        m_values[s] = value;
        ++m_size;
        return true;
    }
    // Removes k; false if it was absent.
    bool erase(std::uint64_t k)
    {
        std::size_t hole = slotOf(k);
        if (m_keys[hole] != k)
            return false;
        // Backward shift: move later entries of the probe run into the hole when their home
        // slot does not lie between the hole and them.
        for (std::size_t s = (hole + 1) & m_mask; m_keys[s] != kEmpty; s = (s + 1) & m_mask) {
            const std::size_t home = homeOf(m_keys[s]);
            if (((s - home) & m_mask) >= ((s - hole) & m_mask)) {
                m_keys[hole] = m_keys[s];
                m_values[hole] = m_values[s];
                hole = s;
            }
        }
        m_keys[hole] = kEmpty;
        --m_size;
        return true;
    }

private:
    static constexpr std::uint64_t kEmpty = ~std::uint64_t(0); // key(-1, -1): never an edge

    static std::size_t capacityFor(std::size_t expected)
    {
        std::size_t c = 16;
        while (c < 2 * expected)
            c *= 2;
        return c;
    }
    std::size_t homeOf(std::uint64_t k) const
    {
        return std::size_t((k * 0x9E3779B97F4A7C15ull) >> m_shift);
    }
    // The slot holding k, or the empty slot where it would go.
    std::size_t slotOf(std::uint64_t k) const
    {
        std::size_t s = homeOf(k);
        while (m_keys[s] != k && m_keys[s] != kEmpty)
            s = (s + 1) & m_mask;
        return s;
    }
    void rehash(std::size_t capacity)
    {
        std::vector<std::uint64_t> keys(capacity, kEmpty);
        std::vector<int> values(capacity, 0);
        keys.swap(m_keys);
        values.swap(m_values);
        m_mask = capacity - 1;
        m_shift = 64;
        for (std::size_t c = capacity; c > 1; c /= 2)
            --m_shift;
        m_size = 0;
        for (std::size_t i = 0; i < keys.size(); ++i)
            if (keys[i] != kEmpty) {
                const std::size_t s = slotOf(keys[i]);
                m_keys[s] = keys[i];
                m_values[s] = values[i];
                ++m_size;
            }
    }

    std::vector<std::uint64_t> m_keys;
    std::vector<int> m_values;
    std::size_t m_mask = 0;
    int m_shift = 64;
    std::size_t m_size = 0;
};

} // namespace nereid
