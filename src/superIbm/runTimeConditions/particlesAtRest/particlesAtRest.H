/*---------------------------------------------------------------------------*\
  superIbmFoam: particle-resolved DNS of superquadric particles
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later (as OpenFOAM).

Class
    Foam::functionObjects::runTimeControls::particlesAtRest

Description
    A runTimeCondition of OpenFOAM's runTimeControl function object that is
    satisfied once the free particles have come to rest: it takes the
    largest speed of the free particles at the end of each step, counting
    for each both its translational speed |u| and its rotation's surface
    speed |omega| R (R the bounding radius), and once that has stayed below
    speed for window seconds of simulated time runTimeControl writes the
    step and ends the run.

    The window is measured from the last step that had a particle at or
    above the speed; the run's start counts as such a step, so a particle
    released from rest is not taken for one that has come to rest, and a
    restart watches a full window again. The largest speed is reduced over
    the processors, so every rank ends at the same step.

Usage
    In system/controlDict (needs a free particle):
    \verbatim
    functions
    {
        restStop
        {
            type            runTimeControl;
            libs            ("libutilityFunctionObjects.so");
            conditions
            {
                rest
                {
                    type        particlesAtRest;
                    speed       1e-3;   // [m/s] every free particle slower
                    window      0.05;   // [s] for this long
                }
            }
        }
    }
    \endverbatim

SourceFiles
    particlesAtRest.C

\*---------------------------------------------------------------------------*/

#ifndef particlesAtRest_H
#define particlesAtRest_H

#include "runTimeCondition.H"
#include "superDEM/ParticleSystem.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class immersedBoundary;

namespace functionObjects
{
namespace runTimeControls
{

/*---------------------------------------------------------------------------*\
                       Class particlesAtRest Declaration
\*---------------------------------------------------------------------------*/

class particlesAtRest
:
    public runTimeCondition
{
    // Private data

        //- The immersed boundary with the particles
        const immersedBoundary& ibm_;

        //- Speed below which a particle counts as at rest [m/s]
        scalar speed_;

        //- Time every free particle must stay below speed_ [s]
        scalar window_;

        //- Time of the last step with a free particle at or above speed_
        scalar movingAt_;


public:

    //- Runtime type information
    TypeName("particlesAtRest");


    // Static Member Functions

        //- Largest of |u| and |omega| R over the free particles [m/s]
        static scalar largestSpeed(const superDEM::ParticleSystem& system);


    // Constructors

        //- Construct from the condition dictionary at the run's start time
        particlesAtRest
        (
            const word& name,
            const objectRegistry& obr,
            const dictionary& dict,
            stateFunctionObject& state
        );


    //- Destructor
    virtual ~particlesAtRest() = default;


    // Member Functions

        //- Record the particle speeds at the end of the step; true (with a
        //  line in the log) once the particles have been at rest for the
        //  window
        virtual bool apply();

        //- Nothing to write
        virtual void write();
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace runTimeControls
} // End namespace functionObjects
} // End namespace Foam

#endif

// ************************************************************************* //
