#include "skin/facegrid.h"

#include "skin/faceplane.h"
#include "skin/meshchecks.h"
#include "skin/trianglepoint.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace nereid {

using Vec = Eigen::Vector3d;

namespace {
// Most cells the dense grid may have, per face, beyond which the cells are made larger. A skin
// fills few of the cells of its box (the octopus at the typical cell: 38 k faces, 870 k cells,
// as much memory as the hash table of heads took), and cells half as large again made the
// crossing tests of the refinement 60% slower.
constexpr double kCellsPerFace = 24;
// How much larger, at a time.
constexpr double kCellGrowth = 1.2;
// The grid is built again, for the faces as they are then, once its entries have grown this many
// times over (plus the floor) since it was built: a refinement that grades a mesh from large
// faces down to small ones (a big ball beside small ones) crowded thousands of new faces into
// the few cells chosen for the first ones. The skins of the examples stay far below it.
constexpr std::size_t kRebuildGrowth = 4;
constexpr std::size_t kRebuildFloor = 4096;
} // namespace

FaceGrid::FaceGrid(const std::vector<Vec> &points, const std::vector<SkinFace> &faces, double cell)
    : m_p(points)
    , m_f(faces)
{
    build(cell);
}

void FaceGrid::build(double cell)
{
    Vec lo = Vec::Constant(std::numeric_limits<double>::max());
    Vec hi = Vec::Constant(std::numeric_limits<double>::lowest());
    for (const Vec &p : m_p)
        if (p.allFinite()) {
            lo = lo.cwiseMin(p);
            hi = hi.cwiseMax(p);
        }
    if (!(lo.array() <= hi.array()).all())
        lo = hi = Vec::Zero();
    m_grid = DenseGrid::over(lo, hi, cell, kCellsPerFace * double(m_f.size()) + 64, kCellGrowth);
    m_heads.assign(m_grid.cellCount(), -1);
    m_entries.clear();
    m_entries.reserve(m_f.size() * 3);
    m_rebuildAt = std::numeric_limits<std::size_t>::max(); // not while the faces go in
    for (size_t i = 0; i < m_f.size(); ++i)
        if (isLive(int(i)))
            insert(int(i));
    m_rebuildAt = kRebuildGrowth * m_entries.size() + kRebuildFloor;
}

double FaceGrid::typicalCell(const std::vector<Vec> &points, const std::vector<SkinFace> &faces)
{
    std::vector<double> lengths;
    lengths.reserve(faces.size());
    for (const auto &t : faces)
        if (t[0] >= 0)
            lengths.push_back((points[size_t(t[0])] - points[size_t(t[1])]).norm());
    if (lengths.empty())
        return 1;
    std::nth_element(lengths.begin(), lengths.begin() + long(lengths.size() / 2), lengths.end());
    return std::max(2 * lengths[lengths.size() / 2], 1e-12);
}

void FaceGrid::insert(int face)
{
    if (m_entries.size() > m_rebuildAt) {
        // The faces have changed so much (many new, small ones crowding the cells chosen for
        // the first ones, and stale entries of every edit): start again from the faces as they
        // are, with the cell that suits them now. This also lists `face`.
        build(typicalCell(m_p, m_f));
        return;
    }
    forCells(FaceBox(m_p, m_f[size_t(face)]), [&](std::size_t cell) {
        m_entries.push_back({face, m_heads[cell]});
        m_heads[cell] = int(m_entries.size()) - 1;
    });
}

bool FaceGrid::crosses(int face)
{
    bool hit = false;
    forCrossings(face, [&](int) { return hit = true; });
    return hit;
}

void FaceGrid::crossingFaces(int face, std::vector<int> &out)
{
    forCrossings(face, [&](int other) {
        out.push_back(other);
        return false;
    });
}

int FaceGrid::nearestFace(const Vec &x, const Vec &normal, double *distance)
{
    startVisit();
    int nearest = -1;
    double best = std::numeric_limits<double>::max();
    const std::int64_t cx = m_grid.coordinate(x.x(), 0), cy = m_grid.coordinate(x.y(), 1),
                       cz = m_grid.coordinate(x.z(), 2);
    for (std::int64_t dx = -1; dx <= 1; ++dx)
        for (std::int64_t dy = -1; dy <= 1; ++dy)
            for (std::int64_t dz = -1; dz <= 1; ++dz) {
                const std::int64_t gx = cx + dx, gy = cy + dy, gz = cz + dz;
                if (gx < 0 || gy < 0 || gz < 0 || gx >= m_grid.dim[0] || gy >= m_grid.dim[1]
                    || gz >= m_grid.dim[2])
                    continue;
                for (int entry = m_heads[m_grid.index(gx, gy, gz)]; entry >= 0;
                     entry = m_entries[size_t(entry)].next) {
                    const int face = m_entries[size_t(entry)].face;
                    if (!isLive(face) || !firstVisit(face))
                        continue;
                    const SkinFace &t = m_f[size_t(face)];
                    const Vec &a = m_p[size_t(t[0])], &b = m_p[size_t(t[1])],
                              &c = m_p[size_t(t[2])];
                    // The distance to the face's box bounds the distance to the face: a face
                    // whose box lies further than the nearest so far cannot be nearer (with a
                    // margin far above rounding, so no near tie is decided by the bound).
                    const Vec off = (a.cwiseMin(b).cwiseMin(c) - x)
                                        .cwiseMax(x - a.cwiseMax(b).cwiseMax(c))
                                        .cwiseMax(Vec::Zero());
                    if (off.squaredNorm() > best * (1 + 1e-9))
                        continue;
                    if ((b - a).cross(c - a).dot(normal) <= 0)
                        continue;
                    const double d = (nearestOnTriangle(x, a, b, c) - x).squaredNorm();
                    if (d < best) {
                        best = d;
                        nearest = face;
                    }
                }
            }
    *distance = std::sqrt(best);
    return nearest;
}

void FaceGrid::startVisit()
{
    ++m_stamp;
    if (m_seen.size() < m_f.size())
        m_seen.resize(m_f.size() * 2, 0);
}

template<typename F>
void FaceGrid::forCells(const FaceBox &box, F &&f) const
{
    const Vec &lo = box.lo, &hi = box.hi;
    const std::int64_t x0 = m_grid.coordinate(lo.x(), 0), x1 = m_grid.coordinate(hi.x(), 0);
    const std::int64_t y0 = m_grid.coordinate(lo.y(), 1), y1 = m_grid.coordinate(hi.y(), 1);
    const std::int64_t z0 = m_grid.coordinate(lo.z(), 2), z1 = m_grid.coordinate(hi.z(), 2);
    for (auto x = x0; x <= x1; ++x)
        for (auto y = y0; y <= y1; ++y)
            for (auto z = z0; z <= z1; ++z)
                f(m_grid.index(x, y, z));
}

template<typename Hit>
void FaceGrid::forCrossings(int face, Hit &&hit)
{
    startVisit();
    bool done = false;
    const SkinFace &t = m_f[size_t(face)];
    const FaceBox box(m_p, t);
    const FacePlane plane(m_p, t);
    forCells(box, [&](std::size_t cell) {
        for (int entry = m_heads[cell]; entry >= 0 && !done;
             entry = m_entries[size_t(entry)].next) {
            const int other = m_entries[size_t(entry)].face;
            if (other == face || !isLive(other) || !firstVisit(other))
                continue;
            const SkinFace &u = m_f[size_t(other)];
            if (!box.mayMeet(m_p, u))
                continue;
            if (!apartByPlanes(m_p, t, plane, u, FacePlane(m_p, u), sharedVertices(t, u))
                && trianglesIntersect(m_p, t, u))
                done = hit(other);
        }
    });
}

} // namespace nereid
