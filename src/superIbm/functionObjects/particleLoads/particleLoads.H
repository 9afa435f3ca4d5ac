/*---------------------------------------------------------------------------*\
  superIbmFoam: particle-resolved DNS of superquadric particles
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later (as OpenFOAM).

Class
    Foam::functionObjects::particleLoads

Description
    Time series of the hydrodynamic loads and the motion of named particles
    of superIbmFoam's immersed boundary: one file per particle,
    postProcessing/<name>/<startTime>/<particle>.dat, with a line per step
    of time, force [N] and torque [N m] about the centre, C_D, C_L, C_T,
    position, velocity and angular velocity (a header line names the
    columns).

    With d the volume-equivalent diameter, the unit vectors e_D, e_L of
    coefficients { dragDirection; liftDirection; } in particleProperties
    and q = rho_f Uref^2/2 pi d^2/4 (eq. 2.18-2.20): C_D = F.e_D/q,
    C_L = F.e_L/q, C_T = T.(e_D x e_L)/(q d/2).

    A bed of thousands of particles keeps every particle's state in
    <time>/uniform/particleState instead: without `particles` the
    function object writes every particle only when there are at most 20.

Usage
    In system/controlDict:
    \verbatim
    functions
    {
        particles
        {
            type            particleLoads;
            libs            ("libsuperIbm.so");
            particles       (sphere "rod_1.*");   // names or regular
                                                  // expressions (optional)
        }
    }
    \endverbatim

SourceFiles
    particleLoads.C

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_particleLoads_H
#define functionObjects_particleLoads_H

#include "fvMeshFunctionObject.H"
#include "OFstream.H"
#include "PtrList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class immersedBoundary;

namespace functionObjects
{

/*---------------------------------------------------------------------------*\
                        Class particleLoads Declaration
\*---------------------------------------------------------------------------*/

class particleLoads
:
    public fvMeshFunctionObject
{
    // Private data

        //- The immersed boundary with the particles
        const immersedBoundary& ibm_;

        //- The particles written, in particle order
        labelList selected_;

        //- One file per selected particle (master only)
        PtrList<OFstream> files_;

        //- Time index of the last line written (a run ended by
        //  runTimeControl executes the function objects twice)
        label writtenTimeIndex_;


    // Private Member Functions

        //- The particles `particles` names (all if absent and at most 20)
        labelList select(const dictionary& dict) const;

        //- Open the files of the selected particles
        void openFiles();

        //- Disallow copies
        particleLoads(const particleLoads&) = delete;
        void operator=(const particleLoads&) = delete;


public:

    //- Runtime type information
    TypeName("particleLoads");


    // Constructors

        //- Construct from the function object's dictionary
        particleLoads
        (
            const word& name,
            const Time& runTime,
            const dictionary& dict
        );


    //- Destructor
    virtual ~particleLoads() = default;


    // Member Functions

        //- Nothing to do before the write
        virtual bool execute();

        //- Append this step's line to every file
        virtual bool write();
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace functionObjects
} // End namespace Foam

#endif

// ************************************************************************* //
