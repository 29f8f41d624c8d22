#include "skin/slivercollapse.h"

#include "skin/facegrid.h"
#include "skin/meshchecks.h"
#include "skin/triangleangle.h"
#include "skin/trianglepoint.h"

#include <algorithm>
#include <array>
#include <limits>

namespace nereid {

namespace {

using Vec = Eigen::Vector3d;

constexpr SkinFace kRemoved{-1, -1, -1};

class Collapser
{
public:
    Collapser(const std::vector<Vec> &points,
              std::vector<SkinFace> &faces,
              const std::function<double(int)> &keepWithin)
        : m_p(points)
        , m_f(faces)
        , m_keepWithin(keepWithin)
        , m_facesOf(points.size())
        , m_grid(points, faces, FaceGrid::typicalCell(points, faces))
    {
        for (size_t f = 0; f < faces.size(); ++f)
            for (int v : faces[f])
                m_facesOf[size_t(v)].push_back(int(f));
    }

    int run(double minAngle)
    {
        int removed = 0;
        for (size_t f = 0; f < m_f.size(); ++f) {
            if (m_f[f] == kRemoved || thinnest(m_f[f]) >= minAngle)
                continue;
            // Its edges, shortest first; each collapsed either way.
            const SkinFace t = m_f[f];
            std::array<std::pair<double, int>, 3> edges;
            for (int k = 0; k < 3; ++k)
                edges[size_t(k)] = {
                    (m_p[size_t(t[size_t(k)])] - m_p[size_t(t[size_t((k + 1) % 3)])]).squaredNorm(),
                    k};
            std::sort(edges.begin(), edges.end());
            bool done = false;
            for (const auto &[length, k] : edges) {
                const int a = t[size_t(k)], b = t[size_t((k + 1) % 3)];
                if (collapse(a, b, minAngle) || collapse(b, a, minAngle)) {
                    ++removed;
                    done = true;
                    break;
                }
            }
            // A cap (a corner near 180 degrees) whose edges may not collapse: flip an edge,
            // longest first (which splits the wide corner in two).
            for (size_t e = 3; !done && e-- > 0;)
                if (flip(int(f), edges[e].second)) {
                    ++removed;
                    done = true;
                }
            // A corner with three faces only, in a folded pocket: take it out.
            for (int v : t)
                if (!done && removeCorner(v, minAngle)) {
                    ++removed;
                    done = true;
                }
        }
        m_f.erase(std::remove(m_f.begin(), m_f.end(), kRemoved), m_f.end());
        return removed;
    }

private:
    double thinnest(const SkinFace &t) const
    {
        return smallestAngle(m_p[size_t(t[0])], m_p[size_t(t[1])], m_p[size_t(t[2])]);
    }
    Vec normal(const SkinFace &t) const { return faceNormal(m_p, t); }
    static bool has(const SkinFace &t, int v)
    {
        return std::find(t.begin(), t.end(), v) != t.end();
    }

    // Does vertex u, taken out, lie within keepWithin(u) of `faces` (those taking its place)?
    bool staysNear(int u, const std::vector<SkinFace> &faces) const
    {
        const Vec &p = m_p[size_t(u)];
        double nearest2 = std::numeric_limits<double>::infinity();
        for (const SkinFace &t : faces)
            nearest2 = std::min(
                nearest2,
                (nearestOnTriangle(p, m_p[size_t(t[0])], m_p[size_t(t[1])], m_p[size_t(t[2])]) - p)
                    .squaredNorm());
        const double allowed = m_keepWithin(u);
        return nearest2 <= allowed * allowed;
    }

    // The vertices sharing a face with v.
    std::vector<int> neighbours(int v) const
    {
        std::vector<int> out;
        for (int f : m_facesOf[size_t(v)])
            for (int w : m_f[size_t(f)])
                if (w != v)
                    out.push_back(w);
        std::sort(out.begin(), out.end());
        out.erase(std::unique(out.begin(), out.end()), out.end());
        return out;
    }

    // Collapses u into v (see collapseSlivers()); false, and nothing changed, where it may not.
    bool collapse(int u, int v, double minAngle)
    {
        std::vector<int> gone, moved;
        for (int f : m_facesOf[size_t(u)])
            (has(m_f[size_t(f)], v) ? gone : moved).push_back(f);
        if (gone.size() != 2 || moved.empty())
            return false;
        // The link condition: u and v share exactly the two vertices across their edge.
        std::vector<int> across;
        for (int f : gone)
            for (int w : m_f[size_t(f)])
                if (w != u && w != v)
                    across.push_back(w);
        std::sort(across.begin(), across.end());
        const std::vector<int> nu = neighbours(u), nv = neighbours(v);
        std::vector<int> common;
        std::set_intersection(
            nu.begin(), nu.end(), nv.begin(), nv.end(), std::back_inserter(common));
        if (across.size() != 2 || across[0] == across[1] || common != across)
            return false;
        // Every vertex keeps at least three faces (the two across lose one each; on a
        // tetrahedron this is what refuses every collapse).
        for (int w : across)
            if (m_facesOf[size_t(w)].size() < 4)
                return false;
        if (m_facesOf[size_t(v)].size() - 2 + moved.size() < 3)
            return false;
        // The moved faces with v for u: none turned over, none thinner than allowed (unless it
        // already was), crossing nothing, and passing within keepWithin(u) of u's point.
        double before = minAngle;
        for (int f : moved)
            before = std::min(before, thinnest(m_f[size_t(f)]));
        std::vector<SkinFace> old, replaced;
        for (int f : moved) {
            SkinFace t = m_f[size_t(f)];
            old.push_back(t);
            std::replace(t.begin(), t.end(), u, v);
            const Vec n = normal(t);
            if (!(n.dot(normal(old.back())) > 0) || thinnest(t) < before)
                return false;
            replaced.push_back(t);
        }
        if (m_keepWithin && !staysNear(u, replaced))
            return false;
        std::vector<SkinFace> goneFaces;
        for (int f : gone) {
            goneFaces.push_back(m_f[size_t(f)]);
            m_f[size_t(f)] = kRemoved;
        }
        for (int f : moved) {
            std::replace(m_f[size_t(f)].begin(), m_f[size_t(f)].end(), u, v);
            m_grid.insert(f);
        }
        bool crossing = false;
        for (int f : moved)
            crossing = crossing || m_grid.crosses(f);
        if (crossing) {
            for (size_t i = 0; i < moved.size(); ++i)
                m_f[size_t(moved[i])] = old[i];
            for (size_t i = 0; i < gone.size(); ++i)
                m_f[size_t(gone[i])] = goneFaces[i];
            return false;
        }
        // The faces each vertex lies in.
        for (int w : across)
            std::erase_if(m_facesOf[size_t(w)], [&](int f) { return m_f[size_t(f)] == kRemoved; });
        std::erase_if(m_facesOf[size_t(v)], [&](int f) { return m_f[size_t(f)] == kRemoved; });
        m_facesOf[size_t(v)].insert(m_facesOf[size_t(v)].end(), moved.begin(), moved.end());
        m_facesOf[size_t(u)].clear();
        return true;
    }

    // The face across edge (a, b) of a face holding it as a->b; -1 if there is none.
    int faceAcross(int a, int b) const
    {
        for (int g : m_facesOf[size_t(b)]) {
            const SkinFace &t = m_f[size_t(g)];
            for (int k = 0; k < 3; ++k)
                if (t[size_t(k)] == b && t[size_t((k + 1) % 3)] == a)
                    return g;
        }
        return -1;
    }

    // Flips edge k of face f (from corner k to corner k + 1): faces (a, b, w) and (b, a, x)
    // become (a, x, w) and (x, b, w). Only where edge w-x is new, neither face turns over, the
    // thinner of the two gets wider and neither crosses another face; false, and nothing
    // changed, otherwise.
    bool flip(int f, int k)
    {
        const SkinFace t = m_f[size_t(f)];
        const int a = t[size_t(k)], b = t[size_t((k + 1) % 3)], w = t[size_t((k + 2) % 3)];
        const int g = faceAcross(a, b);
        if (g < 0)
            return false;
        const SkinFace u = m_f[size_t(g)];
        int x = -1;
        for (int v : u)
            if (v != a && v != b)
                x = v;
        if (x < 0 || x == w)
            return false;
        for (int h : m_facesOf[size_t(w)])
            if (has(m_f[size_t(h)], x))
                return false; // w-x is an edge already
        const SkinFace nf{a, x, w}, ng{x, b, w};
        const double before = std::min(thinnest(t), thinnest(u));
        if (std::min(thinnest(nf), thinnest(ng)) <= before)
            return false;
        const Vec n = normal(t) + normal(u);
        if (!(normal(nf).dot(n) > 0) || !(normal(ng).dot(n) > 0))
            return false;
        m_f[size_t(f)] = nf;
        m_f[size_t(g)] = ng;
        m_grid.insert(f);
        m_grid.insert(g);
        if (m_grid.crosses(f) || m_grid.crosses(g)) {
            m_f[size_t(f)] = t;
            m_f[size_t(g)] = u;
            return false;
        }
        std::erase(m_facesOf[size_t(a)], g);
        std::erase(m_facesOf[size_t(b)], f);
        m_facesOf[size_t(w)].push_back(g);
        m_facesOf[size_t(x)].push_back(f);
        return true;
    }

    // Takes out vertex w where it has three faces: they become the one triangle of its
    // neighbours, in the order they run round w. In the folded pockets this is for, w sticks
    // out of three nearly collinear neighbours and that triangle is itself a needle, so its
    // shortest edge is collapsed at once; the removal stands only with that collapse, or where
    // the triangle is fat, faces the old faces' way and crosses nothing. False, and nothing
    // changed, otherwise.
    bool removeCorner(int w, double minAngle)
    {
        const std::vector<int> fan = m_facesOf[size_t(w)];
        if (fan.size() != 3)
            return false;
        // Each face (w, a, b), turned so that w comes first, gives the link's step a -> b.
        std::array<int, 3> from{}, to{};
        for (size_t i = 0; i < 3; ++i) {
            SkinFace t = m_f[size_t(fan[i])];
            while (t[0] != w)
                std::rotate(t.begin(), t.begin() + 1, t.end());
            from[i] = t[1];
            to[i] = t[2];
        }
        const auto after = [&](int a) {
            for (size_t i = 0; i < 3; ++i)
                if (from[i] == a)
                    return to[i];
            return -1;
        };
        const int x = from[0], y = to[0], z = after(y);
        if (z < 0 || z == x || after(z) != x)
            return false;
        for (int g : m_facesOf[size_t(x)])
            if (has(m_f[size_t(g)], y) && has(m_f[size_t(g)], z)
                && std::find(fan.begin(), fan.end(), g) == fan.end())
                return false; // the triangle is there already: a tetrahedron
        const SkinFace triangle{x, y, z};
        if (m_keepWithin && !staysNear(w, {triangle}))
            return false;
        Vec n = Vec::Zero();
        std::array<SkinFace, 3> old;
        for (size_t i = 0; i < 3; ++i) {
            old[i] = m_f[size_t(fan[i])];
            n += normal(old[i]);
        }
        const std::array<int, 4> touched{x, y, z, w};
        std::array<std::vector<int>, 4> lists;
        for (size_t i = 0; i < 4; ++i)
            lists[i] = m_facesOf[size_t(touched[i])];
        m_f[size_t(fan[0])] = triangle;
        m_f[size_t(fan[1])] = m_f[size_t(fan[2])] = kRemoved;
        for (int v : {x, y, z}) {
            std::vector<int> &of = m_facesOf[size_t(v)];
            std::erase_if(of, [&](int g) { return g == fan[1] || g == fan[2]; });
            if (std::find(of.begin(), of.end(), fan[0]) == of.end())
                of.push_back(fan[0]);
        }
        m_facesOf[size_t(w)].clear();
        m_grid.insert(fan[0]);
        bool kept = false;
        if (thinnest(triangle) >= minAngle) {
            kept = normal(triangle).dot(n) > 0 && !m_grid.crosses(fan[0]);
        } else {
            int a = x, b = y;
            double shortest = (m_p[size_t(x)] - m_p[size_t(y)]).squaredNorm();
            for (const auto &[p, q] : {std::pair{y, z}, std::pair{z, x}})
                if ((m_p[size_t(p)] - m_p[size_t(q)]).squaredNorm() < shortest) {
                    shortest = (m_p[size_t(p)] - m_p[size_t(q)]).squaredNorm();
                    a = p;
                    b = q;
                }
            kept = collapse(a, b, minAngle) || collapse(b, a, minAngle);
        }
        if (!kept) {
            for (size_t i = 0; i < 3; ++i)
                m_f[size_t(fan[i])] = old[i];
            for (size_t i = 0; i < 4; ++i)
                m_facesOf[size_t(touched[i])] = lists[i];
        }
        return kept;
    }

    const std::vector<Vec> &m_p;
    std::vector<SkinFace> &m_f;
    const std::function<double(int)> &m_keepWithin;
    std::vector<std::vector<int>> m_facesOf; ///< per vertex, the faces it lies in
    FaceGrid m_grid;                         ///< every face, for the crossing test of a collapse
};

} // namespace

int collapseSlivers(const std::vector<Eigen::Vector3d> &points,
                    std::vector<SkinFace> &faces,
                    double minAngle,
                    const std::function<double(int)> &keepWithin)
{
    if (faces.empty())
        return 0;
    // Most meshes have no sliver at all: look before building anything.
    const bool any = std::any_of(faces.begin(), faces.end(), [&](const SkinFace &t) {
        return smallestAngle(points[size_t(t[0])], points[size_t(t[1])], points[size_t(t[2])])
               < minAngle;
    });
    if (!any)
        return 0;
    return Collapser(points, faces, keepWithin).run(minAngle);
}

} // namespace nereid
