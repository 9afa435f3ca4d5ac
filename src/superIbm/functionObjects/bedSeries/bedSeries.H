/*---------------------------------------------------------------------------*\
  superIbmFoam: particle-resolved DNS of superquadric particles
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later (as OpenFOAM).

Class
    Foam::functionObjects::bedSeries

Description
    Bed-level time series of superIbmFoam's free particles, one line per
    write (writeControl timeStep and writeInterval: every writeInterval
    fluid steps) in postProcessing/<name>/<startTime>/bed.dat: time,
    particles, mass, mean, 95th-percentile and largest centre height (along
    -gravity, z without gravity), mean vertical velocity, translational
    kinetic energy, the largest relative overlap, particle and wall
    contacts, the summed hydrodynamic force along -gravity and the bed's
    weight less buoyancy.

    The run's invariants (count, mass, finite state, overlap) are checked
    by bedMonitor at every step whether this function object is there or
    not.

Usage
    In system/controlDict (needs a free particle):
    \verbatim
    functions
    {
        bed
        {
            type            bedSeries;
            libs            ("libsuperIbm.so");
            writeControl    timeStep;   // (default)
            writeInterval   1;          // fluid steps between lines
        }
    }
    \endverbatim

SourceFiles
    bedSeries.C

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_bedSeries_H
#define functionObjects_bedSeries_H

#include "fvMeshFunctionObject.H"
#include "OFstream.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class immersedBoundary;

namespace functionObjects
{

/*---------------------------------------------------------------------------*\
                         Class bedSeries Declaration
\*---------------------------------------------------------------------------*/

class bedSeries
:
    public fvMeshFunctionObject
{
    // Private data

        //- The immersed boundary with the particles
        const immersedBoundary& ibm_;

        //- Upwards unit vector (-gravity, or z without gravity)
        vector up_;

        //- Total particle mass at the start [kg]
        scalar mass_;

        //- The series (master only)
        autoPtr<OFstream> file_;

        //- Time index of the last line (a run ended by runTimeControl
        //  executes the function objects twice)
        label writtenTimeIndex_;


    // Private Member Functions

        //- Disallow copies
        bedSeries(const bedSeries&) = delete;
        void operator=(const bedSeries&) = delete;


public:

    //- Runtime type information
    TypeName("bedSeries");


    // Constructors

        //- Construct from the function object's dictionary
        bedSeries
        (
            const word& name,
            const Time& runTime,
            const dictionary& dict
        );


    //- Destructor
    virtual ~bedSeries() = default;


    // Member Functions

        //- Nothing to do before the write
        virtual bool execute();

        //- Append the bed's line of this step
        virtual bool write();
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace functionObjects
} // End namespace Foam

#endif

// ************************************************************************* //
