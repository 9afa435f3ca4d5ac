/*---------------------------------------------------------------------------*\
  superIbmFoam: particle-resolved DNS of superquadric particles
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later (as OpenFOAM).

Class
    Foam::surfaceForcing

Description
    A forcing without a calibrated constant (particleCellMap::surfaceCells):
    cells whose centre lies inside the body hold U_p (the fully covered
    rate), and a cell outside next to them gets kappa = nu w_c, which makes
    the viscous stencil exact for a velocity that grows linearly with the
    distance d from the surface (d from Superquadric::surfaceDistance). The
    covered fractions still give ibmVolumeFraction and the inner terms of
    the coupling.

    sharpFlux yes also makes the body a wall for the pressure equation
    (constrainFlux, called from pEqn.H): the partly covered cells of the
    fraction forcing let some fluid through the body; with sharpFlux no
    flux crosses the faces of the cells whose centre is inside. Free
    bodies use it as they are (a cell whose centre leaves the body starts
    from U_p). tests/test_ibm.py checks each forcing against the Stokes
    drag of cubic sphere arrays (Zick and Homsy 1982).

Usage
    \verbatim
    forcing
    {
        method          surface;
        sharpFlux       no;         // the inside cells' faces are walls
        penaltyNumber   28;         // beta of the inside cells' rate
    }
    \endverbatim

SourceFiles
    surfaceForcing.C

\*---------------------------------------------------------------------------*/

#ifndef surfaceForcing_H
#define surfaceForcing_H

#include "ibmForcing.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                         Class surfaceForcing Declaration
\*---------------------------------------------------------------------------*/

class surfaceForcing
:
    public ibmForcing
{
    // Private data

        //- Rate kappa of each particle in each of its forcing cells [1/s]
        List<DynamicList<scalar>> rates_;

        //- sharpFlux: the inside cells' faces are walls for the pressure
        bool sharpFlux_;

        //- Cells whose centre lies inside each particle
        List<DynamicList<label>> insideCells_;

        //- Particle whose inside holds each cell's centre, or -1
        //  (sharpFlux only)
        labelList insideOf_;

        //- Width searched beyond each particle's bounding sphere [m]
        scalarList margin_;


protected:

    // Protected Member Functions

        //- The cells inside and the next ones outside
        virtual void mapCells
        (
            const label i,
            const particleCellMap& cellMap,
            const superDEM::Superquadric& shape,
            const Eigen::Vector3d& X,
            const Eigen::Matrix3d& R
        );

        //- The margins of the particles `moved`, in one reduction
        virtual void startMapping(const labelUList& moved);

        //- Warn of a particle that holds no cell centre on any
        //  processor, in one reduction
        virtual void finishMapping(const labelUList& moved);


public:

    //- Runtime type information
    TypeName("surface");


    // Constructors

        surfaceForcing
        (
            const dictionary& dict,
            const fvMesh& mesh,
            const wordList& names,
            const superDEM::DemSolver& dem,
            const particleCoverage& coverage,
            const scalar maxFractionGap
        );


    //- Destructor
    virtual ~surfaceForcing() = default;


    // Member Functions

        //- The fully covered rate inside, nu w outside
        virtual scalar coefficient(const label i, const label k) const
        {
            return rates_[i][k];
        }

        //- With sharpFlux
        virtual bool constrainsFlux() const
        {
            return sharpFlux_;
        }

        //- The body as a wall for the pressure equation: on every face
        //  between a cell whose centre lies inside a particle and any other
        //  cell the predicted flux is the particle's rigid-body flux U_p.S
        //  and the face coefficient is the smaller rAU of its two cells (the
        //  inside cell's, ~1/kappa), so no flux crosses the inside cells'
        //  boundary and the fluid sees it as a wall
        virtual void constrainFlux
        (
            surfaceScalarField& phiHbyA,
            surfaceScalarField& rAUf,
            const volScalarField& rAU
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

#endif

// ************************************************************************* //
