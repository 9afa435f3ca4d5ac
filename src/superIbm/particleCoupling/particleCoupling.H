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

Usage
    In constant/particleProperties (all optional):
    \verbatim
    virtualMass     2;      // C_v in [0, 4]
    virtualInertia  4;      // C_i in [0, 10]
    maxParticleCo   0.5;    // cells a surface point moves per fluid step
    maxSubSteps     1000;   // DEM sub-steps per fluid step at most
    impactSpeed     0.1;    // [m/s] lowest speed a contact is resolved at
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


    // Private Member Functions

        //- DEM time scales at the speed of the fastest particle (fastest;
        //  -1 if none is faster than impactSpeed). FatalError if a speed
        //  or the step is not finite (particleInput::timeScales)
        superDEM::TimeStepReport demTimeScales(label& fastest) const;

        //- The entries and their ranges, and the light non-spheres
        void read(const dictionary& dict);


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

        //- The accelerations of the last step (restart state)
        const List<vector>& lastAcceleration() const
        {
            return lastAcceleration_;
        }
        const List<vector>& lastAngularAcceleration() const
        {
            return lastAngularAcceleration_;
        }

        //- Set them from a restart state
        void setAccelerations
        (
            const List<vector>& acceleration,
            const List<vector>& angularAcceleration
        );
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

#endif

// ************************************************************************* //
