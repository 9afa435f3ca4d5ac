/*---------------------------------------------------------------------------*\
  superIbmFoam: particle-resolved DNS of superquadric particles
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later (as OpenFOAM).

Class
    Foam::particleCoupling

Description
    The particles' side of the coupling: the fluid step's loads advance the
    free particles in DEM sub-steps of the contact time scale, with the
    virtual-mass terms (Schwarz, Kempe and Froehlich 2015) that keep light
    particles stable, and moving particles limit the fluid step.

    A free particle is advanced with

        (m + C_v rho_f V) du/dt = F + C_v rho_f V a_old + G (+ contacts)
        (1 + C_i rho_f/rho_p) I dw/dt = T + C_i (rho_f/rho_p) I alpha_old

    with F, T the fluid load of the step, G the weight less buoyancy and
    a_old, alpha_old the accelerations of the last step without contacts
    (a contact's deceleration must not act again in the next step, where
    no contact balances it). The sub-step is the DEM's recommended step at
    the fastest particle's speed (at least impactSpeed); a fluid step that
    needs more than maxSubSteps of them, a speed at which a dry head-on
    Hertz impact would overlap by more than bedMonitor's maxOverlap, and a
    free non-sphere lighter than 1.5 rho_f at less than virtualMass 4 and
    virtualInertia 8 stop the run with a message.

    The load of a step answers the velocity of the step before, so a load
    that resists the motion with a coefficient k (force per velocity) is
    explicit damping: stable for deltaT < 2 m'/k, m' = (1 + c) m, and
    oscillating at the fluid step above (a flat face sliding or rocking on
    a wall meets a resistance many times its free drag). Each free
    particle's k is measured from the change of its load against the
    change of its velocity over the step before, once that change moves it
    visibly. Once two steps in a row were longer than m'/k, adjustTimeStep
    holds the fluid step to maxResponseCo m'/k (the same for rotation with
    I'), a quarter of the last step at the least; the limit relaxes by 1 %
    a step. A cut that did not lower the step's gain deltaT/tau by half is
    not repeated: a load that answers the velocity change over the step,
    the inertia of the forced fluid, scales as 1/deltaT, and a shorter
    step would not cure it (the virtual mass does).

Usage
    In constant/particleProperties (all optional):
    \verbatim
    virtualMass     2;      // C_v in [0, 4]
    virtualInertia  4;      // C_i in [0, 10]
    maxParticleCo   0.5;    // cells a surface point moves per fluid step
    maxSubSteps     1000;   // DEM sub-steps per fluid step at most
    impactSpeed     0.1;    // [m/s] lowest speed a contact is resolved at
    maxResponseCo   1;      // fluid step over the measured response time
    \endverbatim

SourceFiles
    particleCoupling.C

\*---------------------------------------------------------------------------*/

#ifndef particleCoupling_H
#define particleCoupling_H

#include "fvMesh.H"
#include "particleInput.H"
#include "particleCoverage.H"
#include "bedMonitor.H"
#include "superDEM/DemSolver.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                       Class particleCoupling Declaration
\*---------------------------------------------------------------------------*/

class particleCoupling
{
    // Private data

        const fvMesh& mesh_;

        //- Particle names, in particle order
        const wordList& names_;

        //- The DEM with the particles
        superDEM::DemSolver& dem_;

        //- The particle description (DEM time scales)
        const particleInput& input_;

        //- Fluid density [kg/m3]
        scalar rhoFluid_;

        //- Virtual mass coefficient C_v
        scalar virtualMass_;

        //- The same for rotation, C_i: a body with a small inertia about one
        //  axis (a slender or pointed body lying on a wall) spins up with
        //  the torque of the last step unless C_i is about 4
        scalar virtualInertia_;

        //- Time-step limits for moving particles: the fastest surface point
        //  moves at most maxParticleCo cells per step, and a step needs at
        //  most maxSubSteps DEM sub-steps
        scalar maxParticleCo_;
        label maxSubSteps_;

        //- Lowest speed the DEM sub-step resolves a contact at [m/s]
        scalar impactSpeed_;

        //- Largest fluid step over a particle's measured response time
        //  m'/k (explicit damping is stable below 2)
        scalar maxResponseCo_;

        //- Any particle moves, any is free
        bool anyMoving_;
        bool anyFree_;

        //- Acceleration and angular acceleration of the last fluid step by
        //  the fluid load, gravity and buoyancy (free particles: contacts
        //  left out; others: the change of their velocity)
        List<vector> lastAcceleration_;
        List<vector> lastAngularAcceleration_;

        //- DEM sub-steps of the last fluid step
        label subSteps_;

        //- Per particle: the change of velocity and angular velocity over
        //  the last step and the step's length, which the next step's load
        //  change is measured against
        List<vector> velocityChange_;
        List<vector> omegaChange_;
        scalar lastDeltaT_;

        //- Per particle: the load of the last step
        List<vector> lastForce_;
        List<vector> lastTorque_;

        //- Per particle: the response time the step is held to [s]
        //  (GREAT: none)
        scalarField responseLimit_;

        //- Per particle: the steps in a row that were longer than the
        //  response time measured over them
        labelList tooLong_;

        //- Per particle: the step over the response time when the limit
        //  last cut the step (0: no cut since the step was last stable)
        scalarField cutGain_;


    // Private Member Functions

        //- DEM time scales at the speed of the fastest particle (fastest;
        //  -1 if none is faster than impactSpeed). FatalError if a speed
        //  or the step is not finite (particleInput::timeScales)
        superDEM::TimeStepReport demTimeScales(label& fastest) const;

        //- The entries and their ranges, and the light non-spheres
        void read(const dictionary& dict);

        //- The virtual mass (or inertia) of particle i over its own for a
        //  coefficient C_v (C_i): c = C rho_f V/m, m' = (1 + c) m, which
        //  the update and the response time share
        scalar virtualShare(const scalar coefficient, const label i) const;

        //- The response time of free particle i, m'/k or I'/k, from its
        //  load of the step against its velocity change over the last step
        //  (GREAT: that change too small to tell or the load not resisting)
        scalar responseTime
        (
            const label i,
            const vector& force,
            const vector& torque
        ) const;

        //- Update each free particle's response-time limit from the step's load
        //  (F, T without the virtual-mass terms) against the last step's
        //  velocity change
        void measureResponse
        (
            const UList<vector>& hydroForce,
            const UList<vector>& hydroTorque
        );


public:

    // Constructors

        //- Construct from constant/particleProperties for the particles
        //  read (FatalIOError for an entry out of range or a light
        //  non-sphere the coefficients cannot hold)
        particleCoupling
        (
            const dictionary& dict,
            const fvMesh& mesh,
            const wordList& names,
            superDEM::DemSolver& dem,
            const particleInput& input,
            const scalar rhoFluid
        );


    // Member Functions

        //- DEM sub-step for the fastest particle (contact time scale)
        scalar demTimeStep() const;

        //- adjustTimeStep of controlDict (the solver reads it each step)
        bool adjustableTimeStep() const;

        //- DEM sub-steps of a fluid step deltaT. FatalError naming the
        //  particle that sets the DEM step if they are more than
        //  maxSubSteps (twice that with adjustTimeStep: Time may stretch
        //  the step maxDeltaT limits to meet a write time), or if an
        //  impact at the fastest speed would overlap more than the bed
        //  monitor accepts (bed: none without free particles)
        label subStepCount(const scalar deltaT, const bedMonitor* bed) const;

        //- Advance the particles over the fluid step with its loads
        void move
        (
            const scalar deltaT,
            const UList<vector>& hydroForce,
            const UList<vector>& hydroTorque,
            const bedMonitor* bed
        );

        //- Largest fluid time step the moving particles allow (GREAT if
        //  none): particle Courant number on the smallest cell each covers
        //  and DEM sub-step count
        scalar maxDeltaT(const particleCoverage& coverage) const;

        //- Any particle moves (prescribed or free), any is free
        bool anyMoving() const
        {
            return anyMoving_;
        }
        bool anyFree() const
        {
            return anyFree_;
        }

        //- DEM sub-steps of the last fluid step
        label subSteps() const
        {
            return subSteps_;
        }

        //- Add the accelerations, velocity changes and response limits of
        //  the last step to a restart state (the loads of the step are the
        //  immersed boundary's entries)
        void writeState(dictionary& state) const;

        //- Set them from a restart state (entries an older state lacks
        //  start afresh)
        void readState(const dictionary& state);
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

#endif

// ************************************************************************* //
