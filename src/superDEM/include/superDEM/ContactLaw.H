/*---------------------------------------------------------------------------*\
Class
    superDEM::HertzMindlin

Description
    Hertz-Mindlin contact law with viscous damping from the restitution
    coefficient (paper eq. 2.13-2.15). It consumes exactly what detection
    produces (unit normal from A to B, overlap delta > 0) plus the relative
    velocity of B with respect to A at the contact point, and returns the
    force on B (A receives minus it); torques L x F follow from the contact
    point (torques()).

        S_n = 2 E* sqrt(R* delta),  S_t = 8 G* sqrt(R* delta)
        F_n = 4/3 E* sqrt(R*) delta^(3/2) - eta_n u_n
        eta_n = -2 sqrt(5/6) beta sqrt(S_n m*),  eta_t likewise with S_t
        beta  = ln e / sqrt(ln^2 e + pi^2)
        F_t = -S_t xi - eta_t u_t,  |F_t| <= mu max(F_n, 0)

    xi is the tangential spring (per-pair history): rotated into the
    current tangent plane each step (length kept), incremented by u_t dt,
    and truncated to xi = -(F_t + eta_t u_t)/S_t when the Coulomb cap is
    active, so history and force stay consistent. With these coefficients
    the Hertz-dashpot oscillator rebounds with exactly e when the normal
    force may become slightly attractive at the end of the contact (the
    default, as in LIGGGHTS); clamping F_n >= 0 (limitAttraction) raises
    the effective restitution (0.5 -> ~0.55).

    Optional rolling resistance (rollingTorque, coefficient mu_r per pair,
    zero by default): without it, rolling and rocking motions (an
    ellipsoid rocking about its long axis, a disc wobbling on its rim) are
    almost undamped in Hertz-Mindlin, because the contact point does not
    slip and has no normal velocity.

    The effective radius R* for non-spherical bodies is chosen by the
    caller (DemSolver uses the volume-equivalent radius, see README).

Usage
    superDEM::HertzMindlinParameters prm =
        superDEM::HertzMindlin::parameters(matA, matB, pairAB);
    superDEM::ContactForce f =
        superDEM::HertzMindlin::force(prm, normal, overlap, uRel, rEff, mEff,
                                      dt, history);

SourceFiles
    ContactLaw.C

\*---------------------------------------------------------------------------*/

#ifndef superDEM_ContactLaw_H
#define superDEM_ContactLaw_H

#include "superDEM/Material.H"

#include <Eigen/Core>

namespace superDEM
{

//- Derived per-pair constants of the law
struct HertzMindlinParameters
{
    //- Effective Young's modulus E*
    double youngsModulus;
    //- Effective shear modulus G*
    double shearModulus;
    //- beta from the restitution coefficient (<= 0)
    double beta;
    //- Coulomb friction coefficient
    double friction;
    //- Rolling-resistance coefficient
    double rollingFriction;
    //- Clamp the normal force at zero (no attraction)
    bool limitAttraction;

    // Derived from the above by parameters(), so that a contact needs
    // only sqrt(R* delta) and sqrt(m* sqrt(R* delta)):

    //- S_n / sqrt(R* delta) = 2 E*
    double normalStiffness;
    //- S_t / sqrt(R* delta) = 8 G*
    double tangentialStiffness;
    //- eta_n / sqrt(m* sqrt(R* delta)) = -2 sqrt(5/6) beta sqrt(2 E*)
    double normalDamping;
    //- eta_t / eta_n = sqrt(S_t/S_n) = sqrt(4 G*/E*)
    double dampingRatio;
};

//- Output of the law
struct ContactForce
{
    //- Total force on body B (body A gets -force)
    Eigen::Vector3d force;
    //- Signed normal force magnitude (positive = repulsive)
    double normalForce;
    //- Tangential force vector on B
    Eigen::Vector3d tangentialForce;
    //- True when the Coulomb cap was active
    bool sliding;
};

class HertzMindlin
{
public:

    //- Derived constants for a material pair
    static HertzMindlinParameters parameters
    (
        const Material& a,
        const Material& b,
        const PairProperties& pair,
        bool limitAttraction = false
    );

    //- Evaluate the law. n: unit normal A -> B; delta: overlap > 0;
    //  uRel: velocity of B minus velocity of A at the contact point;
    //  rEff, mEff: effective radius and mass; xi: tangential history
    //  (updated in place)
    static ContactForce force
    (
        const HertzMindlinParameters& prm,
        const Eigen::Vector3d& n,
        double delta,
        const Eigen::Vector3d& uRel,
        double rEff,
        double mEff,
        double dt,
        Eigen::Vector3d& xi
    );

    //- Rolling resistance (constant directional torque): torque on body A
    //      M_A = -mu_r R* max(F_n, 0) w/|w|,  w = omega_A - omega_B,
    //  its magnitude capped at iEff |w|/dt so that it can only slow the
    //  relative rotation within a step, never reverse it (no chatter).
    static Eigen::Vector3d rollingTorque
    (
        double muR,
        double rEff,
        double normalForce,
        const Eigen::Vector3d& omegaRel,
        double iEff,
        double dt
    );

    //- Normal elastic force 4/3 E* sqrt(R*) delta^(3/2)
    static double hertzForce(double eEff, double rEff, double delta);

    //- Normal damping coefficient eta_n
    static double normalDamping(double beta, double eEff, double rEff, double mEff, double delta);
};

} // End namespace superDEM

#endif
