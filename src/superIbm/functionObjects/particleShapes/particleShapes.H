/*---------------------------------------------------------------------------*\
  superIbmFoam: particle-resolved DNS of superquadric particles
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later (as OpenFOAM).

Class
    Foam::functionObjects::particleShapes

Description
    The surfaces of superIbmFoam's particles for ParaView: at the start time
    and at every write time a polygon file VTK/particles_<time>.vtp of all
    particles (with their velocity) and the series VTK/particles.vtp.series
    that lists them, which ParaView opens next to case.foam to animate the
    particles. A restart writes the frames from its start time on again,
    so the series lists each time once.

Usage
    In system/controlDict:
    \verbatim
    functions
    {
        shapes
        {
            type            particleShapes;
            libs            ("libsuperIbm.so");
            segments        16;     // surface resolution (>= 4, optional)
        }
    }
    \endverbatim

SourceFiles
    particleShapes.C

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_particleShapes_H
#define functionObjects_particleShapes_H

#include "fvMeshFunctionObject.H"
#include "superDEM/VtkWriter.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class immersedBoundary;

namespace functionObjects
{

/*---------------------------------------------------------------------------*\
                       Class particleShapes Declaration
\*---------------------------------------------------------------------------*/

class particleShapes
:
    public fvMeshFunctionObject
{
    // Private data

        //- The immersed boundary with the particles
        const immersedBoundary& ibm_;

        //- The surface writer (master only)
        autoPtr<superDEM::VtkWriter> vtk_;

        //- The series file (master only)
        autoPtr<superDEM::VtkSeries> series_;

        //- Time index of the last frame (a run ended by runTimeControl
        //  executes the function objects twice)
        label writtenTimeIndex_;


    // Private Member Functions

        //- Write the frame of this time
        void writeFrame();

        //- Disallow copies
        particleShapes(const particleShapes&) = delete;
        void operator=(const particleShapes&) = delete;


public:

    //- Runtime type information
    TypeName("particleShapes");


    // Constructors

        //- Construct from the function object's dictionary; writes the
        //  frame of the start time
        particleShapes
        (
            const word& name,
            const Time& runTime,
            const dictionary& dict
        );


    //- Destructor
    virtual ~particleShapes() = default;


    // Member Functions

        //- Nothing to do before the write
        virtual bool execute();

        //- The frame of a write time
        virtual bool write();
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace functionObjects
} // End namespace Foam

#endif

// ************************************************************************* //
