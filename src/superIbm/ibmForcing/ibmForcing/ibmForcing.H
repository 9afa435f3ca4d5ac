/*---------------------------------------------------------------------------*\
  superIbmFoam: particle-resolved DNS of superquadric particles
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later (as OpenFOAM).

Class
    Foam::ibmForcing

Description
    The direct forcing of the immersed boundary, selected at run time by
    `forcing { method ...; }` of constant/particleProperties (default
    fraction). In each of its forcing cells a particle drives the fluid
    towards its rigid-body velocity U_p = u_p + omega_p x (x - X_p) (paper
    eq. 2.5) through an implicit source of the momentum matrix
    A U = H + b - grad p:

        (A + kappa) U = H + b - grad p + kappa U_p

    A forcing type says which cells a particle forces and with which rate
    kappa [1/s] (coefficient); the base class adds the source (addSup),
    computes the loads from the final velocity (loads) and writes the
    total forcing as the field ibmForce [m/s2]. The types:

        fraction   covered cells, kappa from the covered fraction
                   (fractionForcing)
        wall       the cells at the surface, kappa from the distance to it;
                   sharpFlux makes the body a wall for the pressure
                   equation as well (surfaceForcing)

    Adding a forcing: derive from ibmForcing, implement mapCells (its
    cells of a particle just mapped) and coefficient, optionally prepare
    (reads the momentum matrix before the source is added) and
    constrainFlux, and register it with addToRunTimeSelectionTable.

    Fully covered cells use 1 - eps = maxFractionGap; covered cells with a
    face on a wall patch at least 0.05 (fractionGap).

SourceFiles
    ibmForcing.C
    ibmForcingNew.C

\*---------------------------------------------------------------------------*/

#ifndef ibmForcing_H
#define ibmForcing_H

#include "fvMatrices.H"
#include "surfaceFields.H"
#include "runTimeSelectionTables.H"
#include "particleCoverage.H"
#include "superDEM/DemSolver.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                         Class ibmForcing Declaration
\*---------------------------------------------------------------------------*/

class ibmForcing
{
    // Private data

        //- Cells with a face on a wall patch: covered, they use at most
        //  eps = 1 - wallPatchGap (see fractionGap)
        boolList onWallPatch_;

        //- The smallest 1 - eps of a covered cell on a wall patch
        static constexpr scalar wallPatchGap = 0.05;

        //- Fully covered cells use eps = 1 - maxFractionGap_
        scalar maxFractionGap_;

        //- Total forcing per cell [m/s2] (output)
        volVectorField force_;


protected:

    // Protected data

        const fvMesh& mesh_;

        //- Particle names, in particle order
        const wordList& names_;

        //- The particles and their motion
        const superDEM::DemSolver& dem_;

        //- Their covered cells and fractions
        const particleCoverage& coverage_;

        //- Cells where each particle forces the fluid (this processor)
        List<DynamicList<label>> cells_;

        //- Kinematic viscosity [m2/s] (0 until readViscousRate)
        scalar nu_;

        //- beta nu/h^2 per cell, h the cube root of the cell volume [1/s]
        scalarField viscousRate_;


    // Protected Member Functions

        //- scale of the forcing dictionary: true for viscous (the default),
        //  false for matrix
        static bool viscousScale(const dictionary& dict);

        //- penaltyNumber (beta, default 28) of the forcing dictionary and
        //  nu of constant/transportProperties: viscousRate_; the rate is
        //  set only if computeRate
        scalar readViscousRate(const dictionary& dict, const bool computeRate);

        //- The forcing cells of particle i just mapped with the pose
        virtual void mapCells
        (
            const label i,
            const particleCellMap& cellMap,
            const superDEM::Superquadric& shape,
            const Eigen::Vector3d& X,
            const Eigen::Matrix3d& R
        ) = 0;

        //- Before the particles `moved` are mapped (every processor calls
        //  it with the same list): what mapCells needs of all of them,
        //  e.g. reduced over the processors at once (default: nothing)
        virtual void startMapping(const labelUList& moved)
        {}

        //- After the particles `moved` were mapped (default: nothing)
        virtual void finishMapping(const labelUList& moved)
        {}

        //- Smallest 1 - eps of cell c: maxFractionGap, or at least
        //  wallPatchGap in a cell on a wall patch. A body touching the
        //  wall with a flat face covers such cells fully and its rigid
        //  motion there points into the wall, which no fluid velocity can
        //  follow: at the fully covered rate the load grew to 10^4 times
        //  the body's weight in one step (a cylinder landing on its end)
        scalar fractionGap(const label c) const
        {
            return onWallPatch_[c]
              ? max(wallPatchGap, maxFractionGap_)
              : maxFractionGap_;
        }

        //- Rigid-body velocity of particle i at the point x
        vector particleVelocity(const label i, const point& x) const;


public:

    // Static Member Functions

        //- nu of constant/transportProperties [m2/s]
        static scalar kinematicViscosity(const fvMesh& mesh);


    //- Runtime type information
    TypeName("ibmForcing");


    // Declare run-time constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            ibmForcing,
            dictionary,
            (
                const dictionary& dict,
                const fvMesh& mesh,
                const wordList& names,
                const superDEM::DemSolver& dem,
                const particleCoverage& coverage,
                const scalar maxFractionGap
            ),
            (dict, mesh, names, dem, coverage, maxFractionGap)
        );


    // Constructors

        //- Construct from the forcing dictionary and what it forces
        ibmForcing
        (
            const dictionary& dict,
            const fvMesh& mesh,
            const wordList& names,
            const superDEM::DemSolver& dem,
            const particleCoverage& coverage,
            const scalar maxFractionGap
        );

        //- Disallow copies
        ibmForcing(const ibmForcing&) = delete;
        void operator=(const ibmForcing&) = delete;


    // Selectors

        //- The forcing of `forcing { method ...; }` in dict (the
        //  particleProperties; no forcing entry: fraction)
        static autoPtr<ibmForcing> New
        (
            const dictionary& dict,
            const fvMesh& mesh,
            const wordList& names,
            const superDEM::DemSolver& dem,
            const particleCoverage& coverage,
            const scalar maxFractionGap
        );


    //- Destructor
    virtual ~ibmForcing() = default;


    // Member Functions

        //- The particles `moved` were mapped again at the poses
        //  (positions, orientations) and coverage_ holds their new cells:
        //  their forcing cells afresh, their old forcing removed from
        //  ibmForce. Every processor passes the same list.
        void map
        (
            const labelUList& moved,
            const particleCellMap& cellMap,
            const superDEM::Vector3dList& positions,
            const superDEM::QuaternionList& orientations
        );

        //- Forcing coefficient kappa of particle i in its k-th forcing
        //  cell [1/s]
        virtual scalar coefficient(const label i, const label k) const = 0;

        //- Read what the rate needs of the momentum matrix, before addSup
        virtual void prepare(const fvVectorMatrix& UEqn)
        {}

        //- Add the forcing to the momentum equation (after relax())
        void addSup(fvVectorMatrix& UEqn) const;

        //- True if constrainFlux changes the pressure equation's fluxes
        virtual bool constrainsFlux() const
        {
            return false;
        }

        //- Constrain the predicted flux and face coefficient of the
        //  pressure equation (default: nothing)
        virtual void constrainFlux
        (
            surfaceScalarField& phiHbyA,
            surfaceScalarField& rAUf,
            const volScalarField& rAU
        ) const
        {}

        //- Loads from the forcing with the final velocity U (eq. 2.1,
        //  2.6): the fluid received f = kappa (U_p - U), the particle
        //  receives -rho_f f V; summed over the processors [N], [N m]
        void loads
        (
            const volVectorField& U,
            const scalar rhoFluid,
            List<vector>& force,
            List<vector>& torque
        );

        //- Forcing cells of particle i (this processor)
        const DynamicList<label>& cells(const label i) const
        {
            return cells_[i];
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

#endif

// ************************************************************************* //
