/*---------------------------------------------------------------------------*\
Class
    superDEM::NeighbourSearch

Description
    O(N) linked-cell search for candidate pairs. Particles are binned into
    cubic cells of edge >= the largest bounding diameter (+ skin), so every
    pair whose bounding spheres overlap lies in the same or an adjacent cell.
    The result is the list of pairs (i < j, sorted) with
        |x_i - x_j| < r_i + r_j + skin,
    i.e. exactly the brute-force bounding-sphere set. The grid spans the
    bounding box of the particles; when that would need too many cells the
    cell edge is enlarged (still correct, only slower).

Usage
    superDEM::NeighbourSearch ns;
    ns.build(positions, boundingRadii, 0.0);
    for (const auto& pq : ns.pairs()) { ... }

SourceFiles
    NeighbourSearch.C

\*---------------------------------------------------------------------------*/

#ifndef superDEM_NeighbourSearch_H
#define superDEM_NeighbourSearch_H

#include <Eigen/Core>
#include <cstddef>
#include <utility>
#include <vector>

namespace superDEM
{

class NeighbourSearch
{
public:

    typedef std::pair<int, int> Pair;

    //- Build the pair list for positions x with bounding radii r
    void build
    (
        const std::vector<Eigen::Vector3d>& x,
        const std::vector<double>& r,
        double skin = 0.0
    );

    //- Candidate pairs of the last build (i < j, lexicographically sorted)
    const std::vector<Pair>& pairs() const { return pairs_; }

    //- Cell edge used by the last build
    double cellSize() const { return cellSize_; }

    //- O(N^2) reference with the same criterion (for tests)
    static std::vector<Pair> bruteForce
    (
        const std::vector<Eigen::Vector3d>& x,
        const std::vector<double>& r,
        double skin = 0.0
    );

private:

    std::vector<Pair> pairs_;
    std::vector<int> cellHead_;
    std::vector<int> next_;
    double cellSize_ = 0.0;
};

} // End namespace superDEM

#endif
