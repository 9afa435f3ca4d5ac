/*---------------------------------------------------------------------------*\
  superIbmFoam: particle-resolved DNS of superquadric particles
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later (as OpenFOAM).

Class
    Foam::fractionForcing

Description
    The volume-fraction direct forcing of Wang et al. (2025, eq. 2.3-2.5):
    a particle forces its covered cells with

        kappa = r eps/(1 - eps),

    eps its share of the cell (particleCoverage::share). With r = A, the
    diagonal of the unforced momentum matrix, this is the paper's blend
    U = eps U_p + (1 - eps) u~ (u~ the unforced velocity) exactly; but A
    holds the time derivative 1/dt, so the converged steady field would
    depend on the time step: a partly covered cell acts as a porous layer
    of permeability nu/kappa, and a smaller dt makes the body look larger.
    The default rate is therefore the viscous one, r = beta nu/h^2 (h the cube
    root of the cell volume): the porous layer is then a fixed fraction of
    a cell thick at any dt and Re. beta = 28 puts the effective no-slip
    surface where the Stokes drag of cubic sphere arrays (Zick and Homsy
    1982) is matched within 2.5 % at D/dx = 8 for phi = 0.027, 0.0626 and
    0.216.

    The pressure equation sees the source through rAU = 1/(A + kappa) and
    HbyA, so the projection keeps U = U_p inside the body and no spurious
    flux crosses it.

Usage
    \verbatim
    forcing
    {
        method          fraction;
        scale           viscous;    // viscous | matrix (the paper's blend)
        penaltyNumber   28;         // beta of the viscous rate
    }
    \endverbatim

SourceFiles
    fractionForcing.C

\*---------------------------------------------------------------------------*/

#ifndef fractionForcing_H
#define fractionForcing_H

#include "ibmForcing.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                       Class fractionForcing Declaration
\*---------------------------------------------------------------------------*/

class fractionForcing
:
    public ibmForcing
{
    // Private data

        //- The rate scale: the viscous rate beta nu/h^2 (true) or the
        //  momentum matrix diagonal (false)
        bool viscous_;

        //- Diagonal of the unforced momentum matrix [1/s] (matrix scale)
        scalarField diagA_;


protected:

    // Protected Member Functions

        //- The covered cells
        virtual void mapCells
        (
            const label i,
            const particleCellMap& cellMap,
            const superDEM::Superquadric& shape,
            const Eigen::Vector3d& X,
            const Eigen::Matrix3d& R
        );


public:

    //- Runtime type information
    TypeName("fraction");


    // Constructors

        fractionForcing
        (
            const dictionary& dict,
            const fvMesh& mesh,
            const wordList& names,
            const superDEM::DemSolver& dem,
            const particleCoverage& coverage,
            const scalar maxFractionGap
        );


    //- Destructor
    virtual ~fractionForcing() = default;


    // Member Functions

        //- r eps/(1 - eps)
        virtual scalar coefficient(const label i, const label k) const;

        //- The matrix scale reads the diagonal
        virtual void prepare(const fvVectorMatrix& UEqn);
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

#endif

// ************************************************************************* //
