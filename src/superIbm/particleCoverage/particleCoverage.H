/*---------------------------------------------------------------------------*\
  superIbmFoam: particle-resolved DNS of superquadric particles
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later (as OpenFOAM).

Class
    Foam::particleCoverage

Description
    The covered cells of every particle on this processor: for particle i
    its cells and their covered volume fractions (particleCellMap::covered),
    the sum of all particles' fractions in each cell and the field
    ibmVolumeFraction = min(sum, 1) written with the fields.

    Cells shared by two bodies (a contact, a gap narrower than a cell): the
    fractions are summed; where the sum exceeds 1 (the bodies overlap by a
    contact's small overlap) each particle's share of the cell is its
    fraction over the sum (share), so a cell is covered at most once and
    its load is split between the particles in proportion to their
    fractions. The forcing and the inner momenta of the coupling both use
    these shares.

SourceFiles
    particleCoverage.C

\*---------------------------------------------------------------------------*/

#ifndef particleCoverage_H
#define particleCoverage_H

#include "volFields.H"
#include "DynamicList.H"
#include "particleCellMap.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                      Class particleCoverage Declaration
\*---------------------------------------------------------------------------*/

class particleCoverage
{
    // Private data

        //- Covered cells and fractions of each particle (this processor)
        List<DynamicList<label>> cells_;
        List<DynamicList<scalar>> fractions_;

        //- Sum over the particles of their covered fractions per cell
        //  (above 1 where two bodies overlap at a contact)
        scalarField sum_;

        //- min(sum_, 1), written with the fields
        volScalarField volumeFraction_;


public:

    // Constructors

        //- Construct for nParticles particles on the mesh; the field
        //  ibmVolumeFraction is created at the current time, zero
        particleCoverage(const fvMesh& mesh, const label nParticles);

        //- Disallow copies
        particleCoverage(const particleCoverage&) = delete;
        void operator=(const particleCoverage&) = delete;


    // Member Functions

        //- Map particle i with the given pose; sum() makes the cells' sums
        //  and the field follow
        void map
        (
            const label i,
            const particleCellMap& cellMap,
            const superDEM::Superquadric& shape,
            const Eigen::Vector3d& X,
            const Eigen::Matrix3d& R
        );

        //- The sums and the field afresh from every particle's fractions,
        //  not by removing old footprints and adding new ones: their bits
        //  then depend on the poses only, and a restart continues exactly
        void sum();

        //- Covered cells of particle i (this processor)
        const DynamicList<label>& cells(const label i) const
        {
            return cells_[i];
        }

        //- Covered fractions of particle i, one per cell
        const DynamicList<scalar>& fractions(const label i) const
        {
            return fractions_[i];
        }

        //- Share of particle i in its k-th covered cell: its fraction,
        //  scaled where the bodies' fractions add up above 1
        scalar share(const label i, const label k) const
        {
            return fractions_[i][k]/max(sum_[cells_[i][k]], scalar(1));
        }

        //- The covered volume fraction of each cell, at most 1
        const volScalarField& volumeFraction() const
        {
            return volumeFraction_;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

#endif

// ************************************************************************* //
