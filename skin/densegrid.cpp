#include "skin/densegrid.h"

#include <algorithm>
#include <cmath>

namespace nereid {

DenseGrid DenseGrid::over(const Eigen::Vector3d &lo,
                          const Eigen::Vector3d &hi,
                          double cell,
                          double maxCells,
                          double growth)
{
    DenseGrid g;
    g.lo = lo;
    g.cell = std::isfinite(cell) && cell > 0 ? cell : 1;
    Eigen::Vector3d size = (hi - lo).cwiseMax(Eigen::Vector3d::Zero());
    if (!size.allFinite())
        size.setZero();
    for (;;) {
        double total = 1;
        for (int k = 0; k < 3; ++k) {
            g.dim[k] = std::int64_t(std::min(size[k] / g.cell, 1e12)) + 1;
            total *= double(g.dim[k]);
        }
        if (total <= maxCells)
            return g;
        g.cell *= growth;
    }
}

} // namespace nereid
