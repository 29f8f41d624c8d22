#pragma once

#include <cstddef>
#include <numeric>
#include <vector>

namespace nereid {

// Disjoint sets over 0..n-1 with path halving: the connected pieces of a mesh, the fans around
// a vertex.
class UnionFind
{
public:
    explicit UnionFind(std::size_t n = 0) { reset(n); }

    // Starts over with n singletons (keeping the storage, for loops that reuse one).
    void reset(std::size_t n)
    {
        m_parent.resize(n);
        std::iota(m_parent.begin(), m_parent.end(), 0);
    }

    int find(int x)
    {
        while (m_parent[std::size_t(x)] != x) {
            m_parent[std::size_t(x)] = m_parent[std::size_t(m_parent[std::size_t(x)])];
            x = m_parent[std::size_t(x)];
        }
        return x;
    }

    // Puts b's set under a's root.
    void unite(int a, int b) { m_parent[std::size_t(find(b))] = find(a); }

private:
    std::vector<int> m_parent;
};

} // namespace nereid
