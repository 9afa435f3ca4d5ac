// The rotation matrix of rotationMatrix(q) (ParticleSystem.H), for the
// library's own sources only (not installed): always inlined into the
// drift of DemSolver::advance, which makes one per particle and step.

#ifndef superDEM_RotationMatrix_H
#define superDEM_RotationMatrix_H

#include <Eigen/Core>
#include <Eigen/Geometry>

#if defined(__GNUC__)
#define SUPERDEM_ROTATION_INLINE __attribute__((always_inline)) inline
#else
#define SUPERDEM_ROTATION_INLINE inline
#endif

namespace superDEM
{

namespace
{

//- Eq. 2.12 of the normalised qIn. A quaternion of squared norm exactly 1
//  (the drift's, just normalised, often is) is taken as it is: dividing it
//  by sqrt(1) gives the same bits.
SUPERDEM_ROTATION_INLINE Eigen::Matrix3d rotationMatrixOf(const Eigen::Quaterniond& qIn)
{
    const Eigen::Quaterniond q = qIn.coeffs().squaredNorm() == 1.0 ? qIn : qIn.normalized();
    const double q0 = q.w(), q1 = q.x(), q2 = q.y(), q3 = q.z();
    Eigen::Matrix3d Q;
    Q << 1.0 - 2.0*(q2*q2 + q3*q3), 2.0*(q1*q2 - q0*q3), 2.0*(q0*q2 + q1*q3),
         2.0*(q0*q3 + q1*q2), 1.0 - 2.0*(q1*q1 + q3*q3), 2.0*(-q0*q1 + q2*q3),
         2.0*(-q0*q2 + q1*q3), 2.0*(q0*q1 + q2*q3), 1.0 - 2.0*(q1*q1 + q2*q2);
    return Q;
}

} // anonymous namespace

} // End namespace superDEM

#endif
