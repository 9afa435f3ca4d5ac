/*---------------------------------------------------------------------------*\
  superIbmFoam: particle-resolved DNS of superquadric particles
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later (as OpenFOAM).
\*---------------------------------------------------------------------------*/

#include "fractionForcing.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(fractionForcing, 0);
    addToRunTimeSelectionTable(ibmForcing, fractionForcing, dictionary);
}


// * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * * * //

void Foam::fractionForcing::mapCells
(
    const label i,
    const particleCellMap&,
    const superDEM::Superquadric&,
    const Eigen::Vector3d&,
    const Eigen::Matrix3d&
)
{
    cells_[i] = coverage_.cells(i);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::fractionForcing::fractionForcing
(
    const dictionary& dict,
    const fvMesh& mesh,
    const wordList& names,
    const superDEM::DemSolver& dem,
    const particleCoverage& coverage,
    const scalar maxFractionGap
)
:
    ibmForcing(dict, mesh, names, dem, coverage, maxFractionGap),
    viscous_(true),
    diagA_()
{
    if (dict.getOrDefault<bool>("sharpFlux", false))
    {
        FatalIOErrorInFunction(dict)
            << "forcing: sharpFlux needs method surface"
            << exit(FatalIOError);
    }
    viscous_ = viscousScale(dict);
    const scalar beta = readViscousRate(dict, viscous_);
    if (viscous_)
    {
        Info<< "immersedBoundary: forcing rate " << beta
            << " nu/h^2 (nu = " << nu_ << " m2/s)" << nl;
    }
    else
    {
        diagA_.setSize(mesh_.nCells(), Zero);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::fractionForcing::coefficient
(
    const label i,
    const label k
) const
{
    const label c = cells_[i][k];
    const scalar gap =
        max
        (
            1 - coverage_.volumeFraction().primitiveField()[c],
            fractionGap(c)
        );
    const scalar rate = viscous_ ? viscousRate_[c] : diagA_[c];
    return rate*coverage_.share(i, k)/gap;
}


void Foam::fractionForcing::prepare(const fvVectorMatrix& UEqn)
{
    if (!viscous_)
    {
        diagA_ = UEqn.A()().primitiveField();
    }
}


// ************************************************************************* //
