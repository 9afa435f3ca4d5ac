// Linked-cell neighbour search (see NeighbourSearch.H)

#include "superDEM/NeighbourSearch.H"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace superDEM
{

void NeighbourSearch::build
(
    const std::vector<Eigen::Vector3d>& x,
    const std::vector<double>& r,
    double skin
)
{
    if (x.size() != r.size())
    {
        throw std::invalid_argument("NeighbourSearch: positions and radii differ in size");
    }
    pairs_.clear();
    const int n = static_cast<int>(x.size());
    if (n < 2) return;

    Eigen::Vector3d lo = x[0], hi = x[0];
    double rMax = 0.0;
    for (int i = 0; i < n; ++i)
    {
        lo = lo.cwiseMin(x[i]);
        hi = hi.cwiseMax(x[i]);
        rMax = std::max(rMax, r[i]);
    }
    double h = 2.0*rMax + skin;
    if (!(h > 0.0)) h = 1.0;

    // Limit the number of cells to a few per particle
    const double maxCells = std::max(64.0, 8.0*n);
    const Eigen::Vector3d span = (hi - lo).cwiseMax(Eigen::Vector3d::Constant(1e-300));
    while ((std::floor(span.x()/h) + 1)*(std::floor(span.y()/h) + 1)
          *(std::floor(span.z()/h) + 1) > maxCells)
    {
        h *= 1.5;
    }
    cellSize_ = h;
    const int nx = static_cast<int>(std::floor(span.x()/h)) + 1;
    const int ny = static_cast<int>(std::floor(span.y()/h)) + 1;
    const int nz = static_cast<int>(std::floor(span.z()/h)) + 1;

    cellHead_.assign(static_cast<std::size_t>(nx)*ny*nz, -1);
    next_.assign(n, -1);
    std::vector<int> cx(n), cy(n), cz(n);
    for (int i = n - 1; i >= 0; --i)
    {
        cx[i] = std::min(nx - 1, static_cast<int>((x[i].x() - lo.x())/h));
        cy[i] = std::min(ny - 1, static_cast<int>((x[i].y() - lo.y())/h));
        cz[i] = std::min(nz - 1, static_cast<int>((x[i].z() - lo.z())/h));
        const std::size_t c = (static_cast<std::size_t>(cz[i])*ny + cy[i])*nx + cx[i];
        next_[i] = cellHead_[c];
        cellHead_[c] = i;
    }

    for (int i = 0; i < n; ++i)
    {
        for (int dz = -1; dz <= 1; ++dz)
        {
            const int kz = cz[i] + dz;
            if (kz < 0 || kz >= nz) continue;
            for (int dy = -1; dy <= 1; ++dy)
            {
                const int ky = cy[i] + dy;
                if (ky < 0 || ky >= ny) continue;
                for (int dx = -1; dx <= 1; ++dx)
                {
                    const int kx = cx[i] + dx;
                    if (kx < 0 || kx >= nx) continue;
                    const std::size_t c = (static_cast<std::size_t>(kz)*ny + ky)*nx + kx;
                    for (int j = cellHead_[c]; j >= 0; j = next_[j])
                    {
                        if (j <= i) continue;
                        const double rc = r[i] + r[j] + skin;
                        if ((x[i] - x[j]).squaredNorm() < rc*rc)
                        {
                            pairs_.push_back(Pair(i, j));
                        }
                    }
                }
            }
        }
    }
    std::sort(pairs_.begin(), pairs_.end());
}


std::vector<NeighbourSearch::Pair> NeighbourSearch::bruteForce
(
    const std::vector<Eigen::Vector3d>& x,
    const std::vector<double>& r,
    double skin
)
{
    std::vector<Pair> out;
    const int n = static_cast<int>(x.size());
    for (int i = 0; i < n; ++i)
    {
        for (int j = i + 1; j < n; ++j)
        {
            const double rc = r[i] + r[j] + skin;
            if ((x[i] - x[j]).squaredNorm() < rc*rc) out.push_back(Pair(i, j));
        }
    }
    return out;
}

} // End namespace superDEM
