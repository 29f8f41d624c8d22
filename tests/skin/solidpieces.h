#pragma once

// How many separate pieces the solid of a pose has at shrink factor alpha: balls joined by a
// link (whose cone joins them at any alpha) or overlapping are one piece. A skin is one closed
// surface per piece; a mesh with more has cut a part off (a tentacle capped across), one with
// fewer has bridged a gap.

#include "skin/skininput.h"
#include "skin/unionfind.h"

#include <set>

namespace nereid::testing {

inline int solidPieces(const SkinInput &in, double alpha)
{
    UnionFind pieces(in.balls.size());
    for (const auto &[a, b] : in.links)
        pieces.unite(a, b);
    for (size_t i = 0; i < in.balls.size(); ++i)
        for (size_t j = i + 1; j < in.balls.size(); ++j) {
            const double reach = alpha * (in.balls[i].radius + in.balls[j].radius);
            if ((in.balls[i].center - in.balls[j].center).squaredNorm() < reach * reach)
                pieces.unite(int(i), int(j));
        }
    std::set<int> roots;
    for (size_t i = 0; i < in.balls.size(); ++i)
        roots.insert(pieces.find(int(i)));
    return int(roots.size());
}

} // namespace nereid::testing
