#pragma once

#include "skin/ballpivoting.h"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace nereid {

// Each vertex's faces, in face order: faces[start[v] .. start[v + 1] - 1].
struct VertexFaces
{
    std::vector<std::uint32_t> start, faces;
};

// VertexFaces of a mesh over vertexCount vertices, by a counting sort; where a face has a corner
// out of range, every vertex gets no faces.
inline VertexFaces vertexFaces(std::size_t vertexCount, const std::vector<SkinFace> &faces)
{
    VertexFaces out;
    out.start.assign(vertexCount + 1, 0);
    for (const SkinFace &t : faces)
        for (int v : t) {
            if (v < 0 || std::size_t(v) >= vertexCount) {
                out.start.assign(vertexCount + 1, 0);
                return out;
            }
            ++out.start[std::size_t(v) + 1];
        }
    for (std::size_t v = 0; v < vertexCount; ++v)
        out.start[v + 1] += out.start[v];
    out.faces.resize(out.start.back());
    std::vector<std::uint32_t> fill(out.start.begin(), out.start.end() - 1);
    for (std::size_t f = 0; f < faces.size(); ++f)
        for (int v : faces[f])
            out.faces[fill[std::size_t(v)]++] = std::uint32_t(f);
    return out;
}

} // namespace nereid
