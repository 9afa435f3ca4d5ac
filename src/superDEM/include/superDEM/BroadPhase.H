/*---------------------------------------------------------------------------*\
Class
    superDEM::OrientedBox, superDEM::BroadPhase

Description
    Cheap guards in front of the narrow phase: bounding-sphere test, then
    the 15-axis separating-axis test for two oriented bounding boxes
    (3 + 3 face normals, 9 edge cross products). BroadPhase remembers, per
    pair, which axis separated the boxes last time and tries it first; the
    cache holds only pairs queried in the current step.

    Axis numbering: 0-2 faces of A, 3-5 faces of B, 6 + 3i + j for A_i x B_j.

Usage
    superDEM::BroadPhase bp;
    bp.beginStep();
    if (bp.mayTouch(key, boxA, boxB)) { narrow phase ... }

SourceFiles
    BroadPhase.C

\*---------------------------------------------------------------------------*/

#ifndef superDEM_BroadPhase_H
#define superDEM_BroadPhase_H

#include <Eigen/Core>
#include <cstdint>
#include <unordered_map>

namespace superDEM
{

//- Oriented box: centre, axes (columns, world frame), half-extents
struct OrientedBox
{
    Eigen::Vector3d centre;
    Eigen::Matrix3d axes;
    Eigen::Vector3d halfExtents;
};

//- True if the spheres (xa, ra) and (xb, rb) overlap
inline bool boundingSpheresOverlap
(
    const Eigen::Vector3d& xa, double ra,
    const Eigen::Vector3d& xb, double rb
)
{
    return (xa - xb).squaredNorm() < (ra + rb)*(ra + rb);
}

//- Index (0..14) of an axis separating the boxes, trying `hint` first;
//  -1 if the boxes overlap
int separatingAxis(const OrientedBox& A, const OrientedBox& B, int hint = -1);


class BroadPhase
{
public:

    //- Start a step: pairs not queried in this step are forgotten
    void beginStep();

    //- OBB test with the cached separating axis of pair `key`
    bool mayTouch(std::uint64_t key, const OrientedBox& A, const OrientedBox& B);

    //- The two halves of mayTouch for a parallel loop: the axis that
    //  separated the pair last step (-1: none; const, so several threads
    //  may ask at once) ...
    int lastAxis(std::uint64_t key) const;

    //- ... and, serially, the result axis = separatingAxis(A, B, hint)
    void remember(std::uint64_t key, int hint, int axis);

    //- Number of tests decided by the cached axis (statistics)
    long cacheHits() const { return hits_; }

private:

    std::unordered_map<std::uint64_t, int> last_, current_;
    long hits_ = 0;
};

} // End namespace superDEM

#endif
