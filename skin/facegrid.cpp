#include "skin/facegrid.h"

#include "skin/meshchecks.h"
#include "skin/trianglepoint.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace nereid {

using Vec = Eigen::Vector3d;

FaceGrid::FaceGrid(const std::vector<Vec> &points, const std::vector<SkinFace> &faces, double cell)
    : m_p(points)
    , m_f(faces)
    , m_cell(cell)
    , m_heads(faces.size() * 2)
{
    m_entries.reserve(faces.size() * 3);
    for (size_t i = 0; i < faces.size(); ++i)
        if (isLive(int(i)))
            insert(int(i));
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
    forCells(face, [&](std::uint64_t key) {
        const int entry = int(m_entries.size());
        if (int *head = m_heads.find(key)) {
            m_entries.push_back({face, *head});
            *head = entry;
        } else {
            m_entries.push_back({face, -1});
            m_heads.insert(key, entry);
        }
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
    const auto cell = [&](double v) { return std::int64_t(std::floor(v / m_cell)); };
    const std::int64_t cx = cell(x.x()), cy = cell(x.y()), cz = cell(x.z());
    for (std::int64_t dx = -1; dx <= 1; ++dx)
        for (std::int64_t dy = -1; dy <= 1; ++dy)
            for (std::int64_t dz = -1; dz <= 1; ++dz) {
                const int *head = m_heads.find(packCell(cx + dx, cy + dy, cz + dz));
                for (int entry = head ? *head : -1; entry >= 0;
                     entry = m_entries[size_t(entry)].next) {
                    const int face = m_entries[size_t(entry)].face;
                    if (!isLive(face) || !firstVisit(face))
                        continue;
                    const SkinFace &t = m_f[size_t(face)];
                    const Vec &a = m_p[size_t(t[0])], &b = m_p[size_t(t[1])],
                              &c = m_p[size_t(t[2])];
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

std::uint64_t FaceGrid::packCell(std::int64_t x, std::int64_t y, std::int64_t z)
{
    constexpr std::int64_t mask = (std::int64_t(1) << 21) - 1;
    return std::uint64_t(((x & mask) << 42) | ((y & mask) << 21) | (z & mask));
}

void FaceGrid::startVisit()
{
    ++m_stamp;
    if (m_seen.size() < m_f.size())
        m_seen.resize(m_f.size() * 2, 0);
}

bool FaceGrid::firstVisit(int face)
{
    if (m_seen[size_t(face)] == m_stamp)
        return false;
    m_seen[size_t(face)] = m_stamp;
    return true;
}

bool FaceGrid::isLive(int face) const
{
    return size_t(face) < m_f.size() && m_f[size_t(face)][0] >= 0;
}

template<typename F>
void FaceGrid::forCells(int face, F &&f) const
{
    const SkinFace &t = m_f[size_t(face)];
    const Vec lo = m_p[size_t(t[0])].cwiseMin(m_p[size_t(t[1])]).cwiseMin(m_p[size_t(t[2])]);
    const Vec hi = m_p[size_t(t[0])].cwiseMax(m_p[size_t(t[1])]).cwiseMax(m_p[size_t(t[2])]);
    const auto cell = [&](double x) { return std::int64_t(std::floor(x / m_cell)); };
    for (auto x = cell(lo.x()); x <= cell(hi.x()); ++x)
        for (auto y = cell(lo.y()); y <= cell(hi.y()); ++y)
            for (auto z = cell(lo.z()); z <= cell(hi.z()); ++z)
                f(packCell(x, y, z));
}

template<typename Hit>
void FaceGrid::forCrossings(int face, Hit &&hit)
{
    startVisit();
    bool done = false;
    forCells(face, [&](std::uint64_t key) {
        const int *head = m_heads.find(key);
        for (int entry = head ? *head : -1; entry >= 0 && !done;
             entry = m_entries[size_t(entry)].next) {
            const int other = m_entries[size_t(entry)].face;
            if (other == face || !isLive(other) || !firstVisit(other))
                continue;
            if (trianglesIntersect(m_p, m_f[size_t(face)], m_f[size_t(other)]))
                done = hit(other);
        }
    });
}

} // namespace nereid
