// Small helpers of DemSolver shared by its source files (internal, not
// installed)

#ifndef superDEM_DemSolverDetail_H
#define superDEM_DemSolverDetail_H

#include "superDEM/ParticleSystem.H"
#include "superDEM/Superquadric.H"

#include <Eigen/Dense>
#include <algorithm>

namespace superDEM
{
namespace detail
{

inline double minHalfLength(const Superquadric& s)
{
    return std::min(s.a(), std::min(s.b(), s.c()));
}

inline double massForContact(const ParticleState& p, std::size_t i)
{
    return p.mode[i] == MotionMode::Free ? p.mass[i] : -1.0;   // -1: infinite
}

//- Normal of a sphere pair from the centre difference d = x_j - x_i and
//  dist = |d| (coincident centres: z, as sphereSphere)
inline Eigen::Vector3d centreLineNormal(const Eigen::Vector3d& d, double dist)
{
    return dist > 0.0 ? Eigen::Vector3d(d/dist) : Eigen::Vector3d::UnitZ();
}

} // namespace detail
} // namespace superDEM

#endif
