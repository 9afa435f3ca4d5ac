/*---------------------------------------------------------------------------*\
  superIbmFoam: particle-resolved DNS of superquadric particles
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later (as OpenFOAM).

Class
    Foam::bedMonitor

Description
    The invariants of a run with free particles (the bed-level series are
    the function object bedSeries).

    After every fluid step it checks that the particle count and the total
    particle mass are those of the start, that no position, velocity,
    angular velocity or orientation is NaN or infinite, that every particle
    centre lies inside the mesh's bounding box and that no contact overlaps
    by more than maxOverlap of the smaller body's smallest half-length; a
    violation stops the run with a FatalError (naming the particle, except
    for the overlap, which the DEM reports as the largest over all
    contacts) before the state is written. The default bound 0.25 leaves
    room for the soft table-2 material (E = 1e7 Pa), whose contacts reach
    about 0.1 when a slug of beads lands on the distributor, and still stops
    a contact that is about to tunnel.

Usage
    In constant/particleProperties (optional):
    \verbatim
    bedMonitor
    {
        maxOverlap      0.25;   // stop above this relative overlap
    }
    \endverbatim

SourceFiles
    bedMonitor.C

\*---------------------------------------------------------------------------*/

#ifndef bedMonitor_H
#define bedMonitor_H

#include "fvMesh.H"
#include "superDEM/DemSolver.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                         Class bedMonitor Declaration
\*---------------------------------------------------------------------------*/

class bedMonitor
{
    // Private data

        //- The mesh
        const fvMesh& mesh_;

        //- Particle names, in particle order
        const wordList& names_;

        //- Particle count and total mass at the start
        label count_;
        scalar mass_;

        //- Largest allowed overlap / smallest half-length
        scalar maxOverlap_;


    // Private Member Functions

        //- Stop with a message naming particle i
        void fail(const label i, const string& what) const;


public:

    // Static Member Functions

        //- Upwards unit vector: -gravity, or z without gravity
        static vector upwards(const superDEM::DemSolver& dem);

        //- Height of each particle centre along up
        static scalarList heights
        (
            const superDEM::ParticleState& ps,
            const vector& up
        );

        //- Total particle mass [kg]
        static scalar totalMass(const superDEM::ParticleState& ps);


    // Constructors

        //- Construct from the bedMonitor dictionary (may be empty)
        bedMonitor
        (
            const fvMesh& mesh,
            const dictionary& dict,
            const wordList& names,
            const superDEM::DemSolver& dem
        );


    // Member Functions

        //- Largest accepted relative overlap (maxOverlap)
        scalar maxOverlap() const
        {
            return maxOverlap_;
        }

        //- Stop the run if an invariant is violated; hydroForce: the fluid
        //  load of the step on each particle (named when a particle went
        //  through a DEM wall)
        void check
        (
            const superDEM::DemSolver& dem,
            const UList<vector>& hydroForce
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

#endif

// ************************************************************************* //
