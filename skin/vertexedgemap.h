#pragma once

#include "skin/edgetable.h"

#include <cstddef>
#include <vector>

namespace nereid {

// A map from directed edges a -> b of a mesh being grown to ints, kept by start vertex: up to
// `Inline` edges of each vertex in a small block of its own, any further ones in an EdgeTable.
// A lookup reads the block of a vertex the growing front has just touched, where one large
// hash table sends every lookup to a random slot (those cache misses were a sixth of ball
// pivoting's time). Blocks are made in the order vertices get their first edge, behind a
// compact index, so a map that holds only some vertices' edges (a pivoting region's) stays
// small; vertices beyond the count it was made for (points added later) make the index grow.
template<int Inline>
class VertexEdgeMap
{
public:
    explicit VertexEdgeMap(std::size_t vertexCount)
        : m_blockOf(vertexCount, -1)
    {}

    std::size_t size() const { return m_size; }
    bool contains(int a, int b) const { return find(a, b) != nullptr; }

    // The value stored for a -> b, or nullptr.
    const int *find(int a, int b) const
    {
        const Block *block = blockOf(a);
        if (!block)
            return nullptr;
        for (int i = 0; i < block->inlined; ++i)
            if (block->ends[i] == b)
                return &block->values[i];
        return block->overflowed > 0 ? m_overflow.find(EdgeTable::key(a, b)) : nullptr;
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
        if (std::size_t(a) >= m_blockOf.size())
            m_blockOf.resize(std::size_t(a) + 1, -1);
        int &id = m_blockOf[std::size_t(a)];
        if (id < 0) {
            id = int(m_blocks.size());
            m_blocks.emplace_back();
        }
        Block &block = m_blocks[std::size_t(id)];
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
        Block *block = blockOf(a);
        if (!block)
            return false;
        for (int i = 0; i < block->inlined; ++i)
            if (block->ends[i] == b) {
                --block->inlined;
                block->ends[i] = block->ends[block->inlined];
                block->values[i] = block->values[block->inlined];
                --m_size;
                return true;
            }
        if (block->overflowed == 0 || !m_overflow.erase(EdgeTable::key(a, b)))
            return false;
        --block->overflowed;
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
    const Block *blockOf(int a) const
    {
        if (std::size_t(a) >= m_blockOf.size() || m_blockOf[std::size_t(a)] < 0)
            return nullptr;
        return &m_blocks[std::size_t(m_blockOf[std::size_t(a)])];
    }
    Block *blockOf(int a)
    {
        return const_cast<Block *>(static_cast<const VertexEdgeMap *>(this)->blockOf(a));
    }

    std::vector<int> m_blockOf; // per vertex: its block, or -1
    std::vector<Block> m_blocks;
    EdgeTable m_overflow;
    std::size_t m_size = 0;
};

} // namespace nereid
