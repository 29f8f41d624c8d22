#pragma once

#include "skin/edgetable.h"

#include <cstddef>
#include <vector>

namespace nereid {

// A map from directed edges a -> b of a mesh being grown to ints, kept by start vertex: up to
// `Inline` edges of each vertex in a small block of its own, any further ones in an EdgeTable.
// Vertices beyond the count it was made for (points added later) make it grow.
// A lookup reads the block of a vertex the growing front has just touched, where one large
// hash table sends every lookup to a random slot (those cache misses were a sixth of ball
// pivoting's time).
template<int Inline>
class VertexEdgeMap
{
public:
    explicit VertexEdgeMap(std::size_t vertexCount)
        : m_blocks(vertexCount)
    {}

    std::size_t size() const { return m_size; }
    bool contains(int a, int b) const { return find(a, b) != nullptr; }

    // The value stored for a -> b, or nullptr.
    const int *find(int a, int b) const
    {
        if (std::size_t(a) >= m_blocks.size())
            return nullptr;
        const Block &block = m_blocks[std::size_t(a)];
        for (int i = 0; i < block.inlined; ++i)
            if (block.ends[i] == b)
                return &block.values[i];
        return block.overflowed > 0 ? m_overflow.find(EdgeTable::key(a, b)) : nullptr;
    }
    int *find(int a, int b)
    {
        return const_cast<int *>(static_cast<const VertexEdgeMap *>(this)->find(a, b));
    }

    // Adds a -> value; false (and nothing changed) if a -> b is present.
    bool insert(int a, int b, int value = 0)
    {
        if (contains(a, b))
            return false;
        if (std::size_t(a) >= m_blocks.size())
            m_blocks.resize(std::size_t(a) + 1);
        Block &block = m_blocks[std::size_t(a)];
        if (block.inlined < Inline) {
            block.ends[block.inlined] = b;
            block.values[block.inlined] = value;
            ++block.inlined;
        } else {
            m_overflow.insert(EdgeTable::key(a, b), value);
            ++block.overflowed;
        }
        ++m_size;
        return true;
    }

    // Removes a -> b; false if it was absent.
    bool erase(int a, int b)
    {
        if (std::size_t(a) >= m_blocks.size())
            return false;
        Block &block = m_blocks[std::size_t(a)];
        for (int i = 0; i < block.inlined; ++i)
            if (block.ends[i] == b) {
                --block.inlined;
                block.ends[i] = block.ends[block.inlined];
                block.values[i] = block.values[block.inlined];
                --m_size;
                return true;
            }
        if (block.overflowed == 0 || !m_overflow.erase(EdgeTable::key(a, b)))
            return false;
        --block.overflowed;
        --m_size;
        return true;
    }

private:
    struct Block
    {
        int ends[Inline];
        int values[Inline];
        int inlined = 0;    // edges in ends/values
        int overflowed = 0; // edges in m_overflow
    };
    std::vector<Block> m_blocks;
    EdgeTable m_overflow;
    std::size_t m_size = 0;
};

} // namespace nereid
