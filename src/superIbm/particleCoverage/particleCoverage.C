/*---------------------------------------------------------------------------*\
  superIbmFoam: particle-resolved DNS of superquadric particles
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later (as OpenFOAM).
\*---------------------------------------------------------------------------*/

#include "particleCoverage.H"
#include "Time.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::particleCoverage::particleCoverage
(
    const fvMesh& mesh,
    const label nParticles
)
:
    cells_(nParticles),
    fractions_(nParticles),
    sum_(mesh.nCells(), Zero),
    volumeFraction_
    (
        IOobject
        (
            "ibmVolumeFraction",
            mesh.time().timeName(),
            mesh,
            IOobject::NO_READ,
            IOobject::AUTO_WRITE
        ),
        mesh,
        dimensionedScalar(dimless, Zero)
    )
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::particleCoverage::map
(
    const label i,
    const particleCellMap& cellMap,
    const superDEM::Superquadric& shape,
    const Eigen::Vector3d& X,
    const Eigen::Matrix3d& R
)
{
    cellMap.covered(i, shape, X, R, cells_[i], fractions_[i]);
}


void Foam::particleCoverage::sum()
{
    sum_ = 0;
    forAll(cells_, i)
    {
        forAll(cells_[i], k)
        {
            sum_[cells_[i][k]] += fractions_[i][k];
        }
    }
    volumeFraction_.primitiveFieldRef() = min(sum_, scalar(1));
    volumeFraction_.correctBoundaryConditions();
}


// ************************************************************************* //
