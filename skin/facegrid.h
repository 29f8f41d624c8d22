#pragma once

#include "skin/ballpivoting.h"
#include "skin/densegrid.h"
#include "skin/meshchecks.h"

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace nereid {

// A mesh's faces by the cells of a uniform grid their bounding boxes touch, for the passes that
// edit a mesh in place and must know whether a changed face crosses another. Entries are only
// ever added: insert a face again whenever its corners move or its index gets a new triangle,
// and every hit is tested against the face's current corners, so stale entries cost a test and
// nothing else. Faces whose first corner is negative count as removed; indices past the end (of
// faces taken back) are skipped. Each cell is a list threaded through one flat array, headed
// from a dense array over the points' bounding box at construction (a vector per cell made
// building the grid a third of the refinement's time, a hash table of heads still half of its
// set-up); points that move off that box count in its border cells. Once the entries have grown
// several times over, the grid is built again for the faces as they are.
class FaceGrid
{
public:
    // The grid references `points` and `faces` and indexes every face; `cell` is the cells'
    // side (typicalCell() suits the meshes of the skin), made larger where the box would
    // otherwise need more than a few cells per face.
    FaceGrid(const std::vector<Eigen::Vector3d> &points,
             const std::vector<SkinFace> &faces,
             double cell);

    // Twice the median edge length (one edge per face): a few faces per cell.
    static double typicalCell(const std::vector<Eigen::Vector3d> &points,
                              const std::vector<SkinFace> &faces);

    // Lists `face` in the cells of its current box.
    void insert(int face);
    // The cells' side now.
    double cell() const { return m_grid.cell; }

    // Does `face` cross some other face (trianglesIntersect())?
    bool crosses(int face);
    // Appends every face that `face` crosses to `out`.
    void crossingFaces(int face, std::vector<int> &out);

    // The face nearest x among those listed in the cells around x's cell, facing the same way
    // as `normal` (so not one across a narrow gap); -1 if there is none. `distance` is set.
    int nearestFace(const Eigen::Vector3d &x, const Eigen::Vector3d &normal, double *distance);

private:
    // Lists every live face anew in cells of side `cell` (made larger as the constructor says).
    void build(double cell);
    // Marks faces seen in one query: firstVisit() is true once per face after startVisit().
    // (This and isLive() are asked of every entry a query meets: inline.)
    void startVisit();
    bool firstVisit(int face)
    {
        if (m_seen[size_t(face)] == m_stamp)
            return false;
        m_seen[size_t(face)] = m_stamp;
        return true;
    }
    bool isLive(int face) const { return size_t(face) < m_f.size() && m_f[size_t(face)][0] >= 0; }
    // Calls f(cell) for each cell of a face's box.
    template<typename F>
    void forCells(const FaceBox &box, F &&f) const;
    // Calls hit(other) for each other face `face` crosses, until it returns true.
    template<typename Hit>
    void forCrossings(int face, Hit &&hit);

    const std::vector<Eigen::Vector3d> &m_p;
    const std::vector<SkinFace> &m_f;
    struct Entry
    {
        int face;
        int next; ///< the cell's next entry, or -1
    };
    DenseGrid m_grid;         ///< the cells' layout
    std::vector<int> m_heads; ///< per cell: its first entry, or -1
    std::vector<Entry> m_entries;
    std::vector<int> m_seen;
    int m_stamp = 0;
    std::size_t m_rebuildAt = 0; ///< insert() builds the grid again past this many entries
};

} // namespace nereid
