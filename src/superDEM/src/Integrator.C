// Velocity-Verlet translation and implicit-midpoint free rotation
// (see Integrator.H)

#include "superDEM/Integrator.H"
#include "IntegratorKernels.H"

#include <cmath>

namespace superDEM
{



void Integrator::kick
(
    ParticleState& p,
    std::size_t i,
    const Eigen::Vector3d& F,
    const Eigen::Vector3d& T,
    double h
)
{
    Eigen::Matrix3d R;
    kickWith
    (
        p, i, F, T, h,
        [&]() -> const Eigen::Matrix3d& { R = rotationMatrix(p.orientation[i]); return R; }
    );
}


void Integrator::kick
(
    ParticleState& p,
    std::size_t i,
    const Eigen::Vector3d& F,
    const Eigen::Vector3d& T,
    double h,
    const Eigen::Matrix3d& R
)
{
    kickWithRotation(p, i, F, T, h, R);
}


int Integrator::freeRotation
(
    Eigen::Quaterniond& q,
    Eigen::Vector3d& omegaWorld,
    const Eigen::Vector3d& I,
    double dt
)
{
    if (isotropic(I))
    {
        // omega is constant, the body turns about it
        q = turned(q, dt*omegaWorld);
        return 0;
    }
    Eigen::Matrix3d R = rotationMatrix(q);
    return freeRotation(q, omegaWorld, I, dt, R);
}


int Integrator::freeRotation
(
    Eigen::Quaterniond& q,
    Eigen::Vector3d& omegaWorld,
    const Eigen::Vector3d& I,
    double dt,
    Eigen::Matrix3d& R
)
{
    return freeRotationWith(q, omegaWorld, I, dt, R);
}


void Integrator::drift(ParticleState& p, std::size_t i, double dt)
{
    switch (p.mode[i])
    {
        case MotionMode::Fixed:
            return;
        case MotionMode::Prescribed:
            p.position[i] += dt*p.prescribedVelocity[i];
            p.orientation[i] = turned(p.orientation[i], dt*p.prescribedOmega[i]);
            p.velocity[i] = p.prescribedVelocity[i];
            p.omega[i] = p.prescribedOmega[i];
            return;
        case MotionMode::Free:
            break;
    }
    p.position[i] += dt*p.velocity[i];
    freeRotation(p.orientation[i], p.omega[i], p.inertia[i], dt);
}


void Integrator::drift(ParticleState& p, std::size_t i, double dt, Eigen::Matrix3d& R)
{
    driftWith(p, i, dt, R);
}

} // End namespace superDEM
