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
#include "Random.H"
#include "eigenConversion.H"
#include "Map.H"
#include "volFields.H"
#include "surfaceFields.H"

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

//- A level set of a placed shape: world point -> body frame value of one
//  of Superquadric's level sets
template<double (superDEM::Superquadric::*bodyLevelSet)(const Eigen::Vector3d&) const>
struct placedLevelSet
{
    const superDEM::Superquadric& shape;
    const Eigen::Vector3d& X;
    const Eigen::Matrix3d& R;

    double operator()(const Eigen::Vector3d& x) const
    {
        return (shape.*bodyLevelSet)(R.transpose()*(x - X));
    }
};

using placedRadialLevelSet = placedLevelSet<&superDEM::Superquadric::radialDistance>;
using placedHarmonicLevelSet = placedLevelSet<&superDEM::Superquadric::harmonicLevelSet>;

} // End anonymous namespace


const Foam::Enum<Foam::particleCellMap::levelSetType>
Foam::particleCellMap::levelSetTypeNames_
({
    { levelSetType::radial, "radial" },
    { levelSetType::harmonic, "harmonic" },
});


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::treeBoundBox Foam::particleCellMap::searchBox(const fvMesh& mesh)
{
    Random rndGen(261782);
    treeBoundBox bb(mesh.points());
    bb = bb.extend(rndGen, 1e-4);
    bb.min() -= point::uniform(ROOTVSMALL);
    bb.max() += point::uniform(ROOTVSMALL);
    return bb;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::particleCellMap::particleCellMap
(
    const fvMesh& mesh,
    const dictionary& dict
)
:
    mesh_(mesh),
    cellTree_
    (
        treeDataCell(true, mesh, polyMesh::FACE_DIAG_TRIS),
        searchBox(mesh),
        8,      // maxLevel
        10,     // leafsize
        6.0     // duplicity
    ),
    controls_(),
    levelSet_
    (
        levelSetTypeNames_.getOrDefault("levelSet", dict, levelSetType::radial)
    ),
    cellRadius_(mesh.nCells(), Zero),
    pointStamp_(mesh.nPoints(), 0),
    pointValue_(mesh.nPoints(), 0),
    faceStamp_(mesh.nFaces(), 0),
    faceValue_(mesh.nFaces(), 0),
    stamp_(0)
{
    const pointField& points = mesh.points();
    const vectorField& C = mesh.cellCentres();
    forAll(cellRadius_, celli)
    {
        scalar r2 = 0;
        for (const label pointi : mesh.cellPoints(celli))
        {
            r2 = max(r2, magSqr(points[pointi] - C[celli]));
        }
        cellRadius_[celli] = std::sqrt(r2);
    }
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

template<class TetVolume>
Foam::scalar Foam::particleCellMap::sumOverTets
(
    const label celli,
    const TetVolume& tetVolume
) const
{
    const pointField& points = mesh_.points();
    const faceList& faces = mesh_.faces();

    Eigen::Vector3d x[4];
    x[0] = toEigen(mesh_.cellCentres()[celli]);
    scalar sum = 0;
    for (const label facei : mesh_.cells()[celli])
    {
        const face& f = faces[facei];
        x[1] = toEigen(mesh_.faceCentres()[facei]);
        forAll(f, pointi)
        {
            const label a = f[pointi];
            const label b = f.nextLabel(pointi);
            x[2] = toEigen(points[a]);
            x[3] = toEigen(points[b]);
            sum += tetVolume(x, facei, a, b);
        }
    }
    return min(scalar(1), sum/mesh_.cellVolumes()[celli]);
}


template<class LevelSet>
Foam::scalar Foam::particleCellMap::cellFraction
(
    const label celli,
    const LevelSet& phi
) const
{
    const pointField& points = mesh_.points();
    const vectorField& faceCentres = mesh_.faceCentres();

    // The level set once per point and face centre of this mapping: the
    // tetrahedra of a cell and the cells round a point share them
    const auto pointPhi = [&](const label pointi)
    {
        if (pointStamp_[pointi] != stamp_)
        {
            pointStamp_[pointi] = stamp_;
            pointValue_[pointi] = phi(toEigen(points[pointi]));
        }
        return pointValue_[pointi];
    };
    const auto facePhi = [&](const label facei)
    {
        if (faceStamp_[facei] != stamp_)
        {
            faceStamp_[facei] = stamp_;
            faceValue_[facei] = phi(toEigen(faceCentres[facei]));
        }
        return faceValue_[facei];
    };

    const scalar centrePhi = phi(toEigen(mesh_.cellCentres()[celli]));
    return sumOverTets
    (
        celli,
        [&](const Eigen::Vector3d x[4], label facei, label a, label b)
        {
            const scalar v[4] = {centrePhi, facePhi(facei), pointPhi(a), pointPhi(b)};
            return superDEM::tetCoveredVolume(x, v, phi, controls_);
        }
    );
}


Foam::scalar Foam::particleCellMap::coveredCellFraction(const label celli) const
{
    // What cellFraction gives a cell all of whose tetrahedra are inside: the
    // sum of their volumes, in the same order to the last bit
    return sumOverTets
    (
        celli,
        [](const Eigen::Vector3d x[4], label, label, label)
        {
            return superDEM::detail::tetVolume(x[0], x[1], x[2], x[3]);
        }
    );
}


void Foam::particleCellMap::nextStamp() const
{
    if (stamp_ == labelMax)
    {
        // Start the count again (a long bed run maps billions of poses):
        // no cached value may look current
        pointStamp_ = 0;
        faceStamp_ = 0;
        stamp_ = 0;
    }
    ++stamp_;
}


Foam::labelList Foam::particleCellMap::cellsNear
(
    const Eigen::Vector3d& X,
    const scalar r
) const
{
    const point centre(X(0), X(1), X(2));
    const treeBoundBox bb(centre - vector::uniform(r), centre + vector::uniform(r));
    if (!bb.overlaps(cellTree_.bb()))
    {
        return labelList();
    }
    return cellTree_.findBox(bb);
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
    nextStamp();
    if (levelSet_ == levelSetType::harmonic)
    {
        coveredBy(shape, X, R, placedHarmonicLevelSet{shape, X, R}, cells, fractions);
    }
    else
    {
        coveredBy(shape, X, R, placedRadialLevelSet{shape, X, R}, cells, fractions);
    }
}


template<class LevelSet>
void Foam::particleCellMap::coveredBy
(
    const superDEM::Superquadric& shape,
    const Eigen::Vector3d& X,
    const Eigen::Matrix3d& R,
    const LevelSet& phi,
    DynamicList<label>& cells,
    DynamicList<scalar>& fractions
) const
{
    cells.clear();
    fractions.clear();

    // A cell lies within its circumradius rc of its centre: one wholly
    // beyond the bounding sphere is empty, one wholly inside the inscribed
    // ball is covered, and only the others are cut into tetrahedra.
    // Between the two spheres (a non-sphere's shell) the scaled function
    // rho at the centre decides most cells: the body is convex and holds
    // the ball of radius rIn, so a point is at least rIn (1 - rho) inside
    // its surface, or at least rIn (rho - 1) outside (the tangent plane at
    // the surface point on its ray cannot cut that ball)
    const vectorField& C = mesh_.cellCentres();
    const scalar rOut = shape.boundingRadius();
    const scalar rIn = shape.inscribedRadius();
    const bool shell = !shape.isSphere() && rIn > 0;
    const point centre(X(0), X(1), X(2));
    for (const label celli : cellsNear(X, rOut))
    {
        const scalar dc = mag(C[celli] - centre);
        const scalar rc = cellRadius_[celli];
        if (dc - rc >= rOut)
        {
            continue;
        }
        scalar eps = -1;
        if (dc + rc <= rIn)
        {
            eps = 1;
        }
        else if (shell)
        {
            const scalar rho = shape.scaledInsideOutside
            (
                R.transpose()*(toEigen(C[celli]) - X)
            );
            if (rIn*(rho - 1) >= rc)
            {
                continue;
            }
            if (rIn*(1 - rho) >= rc)
            {
                eps = coveredCellFraction(celli);
            }
        }
        if (eps < 0)
        {
            eps = cellFraction(celli, phi);
        }
        if (eps > SMALL)
        {
            cells.append(celli);
            fractions.append(eps);
        }
    }
}


void Foam::particleCellMap::surfaceCells
(
    const superDEM::Superquadric& shape,
    const Eigen::Vector3d& X,
    const Eigen::Matrix3d& R,
    const scalar margin,
    DynamicList<label>& cells,
    DynamicList<scalar>& weights
) const
{
    cells.clear();
    weights.clear();

    const vectorField& C = mesh_.cellCentres();
    const auto distance = [&](const point& x)
    {
        return shape.surfaceDistance(R.transpose()*(toEigen(x) - X));
    };

    const labelList candidates(cellsNear(X, shape.boundingRadius() + margin));

    // Signed distances of the candidates' centres; cells outside the box
    // are farther than margin from the surface and count as outside
    Map<scalar> d(2*candidates.size());
    for (const label celli : candidates)
    {
        d.insert(celli, distance(C[celli]));
    }

    const labelUList& own = mesh_.owner();
    const labelUList& nei = mesh_.neighbour();
    const surfaceScalarField& deltaCoeffs = mesh_.nonOrthDeltaCoeffs();
    const surfaceScalarField& magSf = mesh_.magSf();
    const scalarField& V = mesh_.V();
    // Owner-to-neighbour centre vectors of coupled patches, on first use
    PtrList<vectorField> patchDelta(mesh_.boundary().size());

    for (const label celli : candidates)
    {
        const scalar dc = d[celli];
        if (dc <= 0)
        {
            cells.append(celli);
            weights.append(-1);
            continue;
        }
        scalar w = 0;
        for (const label facei : mesh_.cells()[celli])
        {
            scalar dn = GREAT, coeff = 0;
            if (mesh_.isInternalFace(facei))
            {
                const label other = own[facei] == celli ? nei[facei] : own[facei];
                const auto iter = d.cfind(other);
                if (iter.found())
                {
                    dn = iter.val();
                }
                coeff = magSf[facei]*deltaCoeffs[facei];
            }
            else
            {
                // Across a processor (or cyclic) boundary: the neighbour's
                // centre is this centre plus the patch's delta
                const label patchi = mesh_.boundaryMesh().whichPatch(facei);
                const fvPatch& fvp = mesh_.boundary()[patchi];
                if (!fvp.coupled())
                {
                    continue;
                }
                const label k = facei - fvp.start();
                if (!patchDelta.set(patchi))
                {
                    patchDelta.set(patchi, fvp.delta().ptr());
                }
                dn = distance(C[celli] + patchDelta[patchi][k]);
                coeff = fvp.magSf()[k]*deltaCoeffs.boundaryField()[patchi][k];
            }
            if (dn < 0)
            {
                w += coeff*(-dn)/dc;
            }
        }
        if (w > 0)
        {
            cells.append(celli);
            weights.append(w/V[celli]);
        }
    }
}


// ************************************************************************* //
