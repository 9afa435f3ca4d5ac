/*---------------------------------------------------------------------------*\
Class
    superDEM::Integrator

Description
    Time integration kernels: force -> motion, one particle index at a time.
    A step is kick(dt/2) - drift(dt) - [new forces] - kick(dt/2)
    (velocity Verlet), which is exact for constant acceleration.

    Translation: v += h F/m, x += dt v.
    Rotation: the kick adds h*torque to the angular momentum (world frame).
    The drift solves the torque-free Euler equations in the body frame,
        dPi/dt = Pi x (I^-1 Pi),  Pi = body angular momentum,
    including the gyroscopic term, with the implicit midpoint rule. That
    rule conserves every quadratic invariant, so the rotational energy
    Pi.I^-1.Pi/2 and |Pi| = |L| are conserved to round-off for any step;
    the orientation is advanced by the exact exponential of the midpoint
    body angular velocity, so the quaternion stays normalised.

    Fixed particles never move and have zero velocity; Prescribed particles
    move with their prescribed velocity and (world) angular velocity and
    ignore forces.

Usage
    superDEM::Integrator::kick(state, i, F, T, 0.5*dt);
    superDEM::Integrator::drift(state, i, dt);
    // ... recompute forces ...
    superDEM::Integrator::kick(state, i, F, T, 0.5*dt);

SourceFiles
    Integrator.C

\*---------------------------------------------------------------------------*/

#ifndef superDEM_Integrator_H
#define superDEM_Integrator_H

#include "superDEM/ParticleSystem.H"

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>

namespace superDEM
{

class Integrator
{
public:

    //- Velocity update with total force F and torque T (world) over time h
    static void kick
    (
        ParticleState& p,
        std::size_t i,
        const Eigen::Vector3d& F,
        const Eigen::Vector3d& T,
        double h
    );

    //- kick with R = rotationMatrix(p.orientation[i]) already at hand
    //  (the same result, without recomputing it)
    static void kick
    (
        ParticleState& p,
        std::size_t i,
        const Eigen::Vector3d& F,
        const Eigen::Vector3d& T,
        double h,
        const Eigen::Matrix3d& R
    );

    //- Position and orientation update over dt (torque-free rotation)
    static void drift(ParticleState& p, std::size_t i, double dt);

    //- drift with R = rotationMatrix(p.orientation[i]) given, returned as
    //  the rotation of the new orientation (the same result)
    static void drift(ParticleState& p, std::size_t i, double dt, Eigen::Matrix3d& R);

    //- Torque-free rigid-body rotation over dt by the implicit midpoint rule
    //  in the body frame. q: body -> world; omegaWorld updated in place;
    //  I: principal moments. Returns the number of fixed-point iterations.
    static int freeRotation
    (
        Eigen::Quaterniond& q,
        Eigen::Vector3d& omegaWorld,
        const Eigen::Vector3d& I,
        double dt
    );

    //- freeRotation with R = rotationMatrix(q) given, returned as the
    //  rotation of the new q (the same result)
    static int freeRotation
    (
        Eigen::Quaterniond& q,
        Eigen::Vector3d& omegaWorld,
        const Eigen::Vector3d& I,
        double dt,
        Eigen::Matrix3d& R
    );

    //- Quaternion of the rotation by the vector theta (axis * angle).
    //  Inline: driftIsotropic calls it once per sphere and step, and an
    //  out-of-line call there also made the loop around it reload every
    //  array of the particle state
    static Eigen::Quaterniond rotationQuaternion(const Eigen::Vector3d& theta)
    {
        const double angle = theta.norm();
        if (angle < 1e-300) return Eigen::Quaterniond::Identity();
        const double half = 0.5*angle;
        // sin(x)/x and cos(x) by their series near zero: full accuracy (the
        // next terms are below 1e-26), and the turn of a time step needs no
        // libm call
        double c, s;
        if (half < 1e-4)
        {
            const double h2 = half*half;
            s = 0.5*(1.0 - h2/6.0);
            c = 1.0 - 0.5*h2*(1.0 - h2/12.0);
        }
        else
        {
            s = std::sin(half)/angle;
            c = std::cos(half);
        }
        return Eigen::Quaterniond(c, s*theta.x(), s*theta.y(), s*theta.z());
    }

    //- q turned by theta (axis * angle) in the world frame, normalised
    static Eigen::Quaterniond turned
    (
        const Eigen::Quaterniond& q,
        const Eigen::Vector3d& theta
    )
    {
        return (rotationQuaternion(theta)*q).normalized();
    }

    //- True for equal principal moments: omega is then constant in a
    //  torque-free rotation
    static bool isotropic(const Eigen::Vector3d& I)
    {
        return I(0) == I(1) && I(1) == I(2);
    }

    //- True for a Free body with isotropic inertia (a sphere): it takes
    //  kickIsotropic and driftIsotropic
    static bool freeIsotropic(const ParticleState& p, std::size_t i)
    {
        return p.mode[i] == MotionMode::Free && isotropic(p.inertia[i]);
    }

    //- kick of a freeIsotropic body (the same bits, inline: no frames)
    static void kickIsotropic
    (
        ParticleState& p,
        std::size_t i,
        const Eigen::Vector3d& F,
        const Eigen::Vector3d& T,
        double h
    )
    {
        p.velocity[i] += (h/p.mass[i])*F;
        p.omega[i] += (h/p.inertia[i](0))*T;
    }

    //- drift of a freeIsotropic body (the same bits): omega is constant
    //  and the body turns about it
    static void driftIsotropic(ParticleState& p, std::size_t i, double dt)
    {
        p.position[i] += dt*p.velocity[i];
        p.orientation[i] = turned(p.orientation[i], dt*p.omega[i]);
    }
};

} // End namespace superDEM

#endif
