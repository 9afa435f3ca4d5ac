/*---------------------------------------------------------------------------*\
  superIbmFoam: particle-resolved DNS of superquadric particles
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later (as OpenFOAM).
\*---------------------------------------------------------------------------*/

#include "particleCellMap.H"
#include "treeBoundBox.H"
#include "indexedOctree.H"
#include "treeDataCell.H"
#include "eigenConversion.H"

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

//- Level set of a placed shape: world point -> body frame radial distance
struct placedLevelSet
{
    const superDEM::Superquadric& shape;
    const Eigen::Vector3d& X;
    const Eigen::Matrix3d& R;

    double operator()(const Eigen::Vector3d& x) const
    {
        return shape.radialDistance(R.transpose()*(x - X));
    }
};

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::particleCellMap::particleCellMap
(
    const fvMesh& mesh,
    const dictionary& dict
)
:
    mesh_(mesh),
    search_(mesh),
    controls_()
{
    controls_.maxDepth = dict.lookupOrDefault<label>("maxDepth", 2);
    controls_.refineBand = dict.lookupOrDefault<scalar>("refineBand", 1.0);

    if (controls_.maxDepth < 0 || controls_.maxDepth > 6)
    {
        FatalIOErrorInFunction(dict)
            << "volumeFraction: maxDepth " << controls_.maxDepth
            << " outside [0, 6]" << exit(FatalIOError);
    }
    if (controls_.refineBand < 0)
    {
        FatalIOErrorInFunction(dict)
            << "volumeFraction: refineBand " << controls_.refineBand
            << " must be >= 0" << exit(FatalIOError);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::particleCellMap::cellFraction
(
    const label celli,
    const superDEM::Superquadric& shape,
    const Eigen::Vector3d& X,
    const Eigen::Matrix3d& R
) const
{
    const placedLevelSet phi{shape, X, R};

    const Eigen::Vector3d cc(toEigen(mesh_.cellCentres()[celli]));
    const pointField& points = mesh_.points();
    const faceList& faces = mesh_.faces();

    scalar covered = 0;
    for (const label facei : mesh_.cells()[celli])
    {
        const face& f = faces[facei];
        const Eigen::Vector3d fc(toEigen(mesh_.faceCentres()[facei]));
        forAll(f, pointi)
        {
            covered += superDEM::tetCoveredVolume
            (
                cc,
                fc,
                toEigen(points[f[pointi]]),
                toEigen(points[f.nextLabel(pointi)]),
                phi,
                controls_
            );
        }
    }

    return min(scalar(1), covered/mesh_.cellVolumes()[celli]);
}


void Foam::particleCellMap::covered
(
    const superDEM::Superquadric& shape,
    const Eigen::Vector3d& X,
    const Eigen::Matrix3d& R,
    DynamicList<label>& cells,
    DynamicList<scalar>& fractions
) const
{
    cells.clear();
    fractions.clear();

    const scalar r = shape.boundingRadius();
    const point centre(X(0), X(1), X(2));
    const treeBoundBox bb(centre - vector::uniform(r), centre + vector::uniform(r));

    if (!bb.overlaps(search_.cellTree().bb()))
    {
        return;
    }

    const labelList candidates(search_.cellTree().findBox(bb));

    for (const label celli : candidates)
    {
        const scalar eps = cellFraction(celli, shape, X, R);
        if (eps > SMALL)
        {
            cells.append(celli);
            fractions.append(eps);
        }
    }
}


// ************************************************************************* //
