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
    fullFraction_(mesh.nCells(), Zero),
    near_(),
    cellStamp_(mesh.nCells(), 0),
    cellValue_(mesh.nCells(), 0),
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
        fullFraction_[celli] = sumOverTets
        (
            celli,
            [](const Eigen::Vector3d x[4], label, label, label)
            {
                return superDEM::detail::tetVolume(x[0], x[1], x[2], x[3]);
            }
        );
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
    return fullFraction_[celli];
}


void Foam::particleCellMap::nextStamp() const
{
    if (stamp_ == labelMax)
    {
        // Start the count again (a long bed run maps billions of poses):
        // no cached value may look current
        pointStamp_ = 0;
        faceStamp_ = 0;
        cellStamp_ = 0;
        stamp_ = 0;
    }
    ++stamp_;
}


void Foam::particleCellMap::collectCells
(
    const label nodei,
    const treeBoundBox& box,
    DynamicList<label>& cells
) const
{
    using tree = indexedOctree<treeDataCell>;
    const tree::node& nod = cellTree_.nodes()[nodei];
    for (direction octant = 0; octant < nod.subNodes_.size(); ++octant)
    {
        const labelBits index = nod.subNodes_[octant];
        if (tree::isNode(index))
        {
            const label subi = tree::getNode(index);
            if (cellTree_.nodes()[subi].bb_.overlaps(box))
            {
                collectCells(subi, box, cells);
            }
        }
        else if (tree::isContent(index) && nod.bb_.subBbox(octant).overlaps(box))
        {
            for (const label celli : cellTree_.contents()[tree::getContent(index)])
            {
                // A cell sits in several leaves: stamped once it is listed
                if
                (
                    cellStamp_[celli] != stamp_
                 && cellTree_.shapes().overlaps(celli, box)
                )
                {
                    cellStamp_[celli] = stamp_;
                    cells.append(celli);
                }
            }
        }
    }
}


Foam::labelList Foam::particleCellMap::cellsInCube
(
    const Eigen::Vector3d& X,
    const scalar r
) const
{
    const point centre(X(0), X(1), X(2));
    const treeBoundBox box(centre - vector::uniform(r), centre + vector::uniform(r));
    DynamicList<label> cells;
    if (cellTree_.nodes().size() && box.overlaps(cellTree_.bb()))
    {
        nextStamp();
        collectCells(0, box, cells);
    }
    labelList sorted;
    sorted.transfer(cells);
    Foam::sort(sorted);
    return sorted;
}


const Foam::labelList& Foam::particleCellMap::cellsNear
(
    const label i,
    const Eigen::Vector3d& X,
    const scalar r
) const
{
    if (near_.size() <= i)
    {
        near_.resize(i + 1);
    }
    // The cube of half-width r round X lies in the kept one while the
    // largest coordinate shift plus r stays within the kept half-width
    nearCells& near = near_[i];
    if (near.radius < 0 || (X - near.centre).cwiseAbs().maxCoeff() + r > near.radius)
    {
        near.centre = X;
        near.radius = 1.1*r;
        near.cells = cellsInCube(X, near.radius);
    }
    return near.cells;
}


void Foam::particleCellMap::covered
(
    const label i,
    const superDEM::Superquadric& shape,
    const Eigen::Vector3d& X,
    const Eigen::Matrix3d& R,
    DynamicList<label>& cells,
    DynamicList<scalar>& fractions
) const
{
    if (levelSet_ == levelSetType::harmonic)
    {
        coveredBy(i, shape, X, R, placedHarmonicLevelSet{shape, X, R}, cells, fractions);
    }
    else
    {
        coveredBy(i, shape, X, R, placedRadialLevelSet{shape, X, R}, cells, fractions);
    }
}


template<class LevelSet>
void Foam::particleCellMap::coveredBy
(
    const label i,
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
    const labelList& near = cellsNear(i, X, rOut);
    // A new pose for the level set values cached by cellFraction
    nextStamp();
    for (const label celli : near)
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
    const label i,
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

    // The candidates: cells that may reach within margin of the bounding
    // sphere, stamped, with the signed distances of their centres. Cells
    // farther are farther than margin from the surface and count as
    // outside. A centre well within the inscribed sphere or beyond the
    // bounding sphere is known to be inside or outside from its distance
    // to X and holds -VGREAT or VGREAT until a weight needs its signed
    // distance, which for a superquadric costs two evaluations of the
    // shape: most candidates lie beyond the bounding sphere.
    const scalar reach = shape.boundingRadius() + margin;
    const scalar rInside = 0.999*shape.inscribedRadius();
    const scalar rOutside = 1.001*shape.boundingRadius();
    const labelList& near = cellsNear(i, X, reach);
    nextStamp();
    DynamicList<label> candidates(near.size());
    const point centre(X(0), X(1), X(2));
    for (const label celli : near)
    {
        const scalar r = mag(C[celli] - centre);
        if (r - cellRadius_[celli] < reach)
        {
            cellStamp_[celli] = stamp_;
            cellValue_[celli] =
                r < rInside ? -VGREAT
              : r > rOutside ? VGREAT
              : distance(C[celli]);
            candidates.append(celli);
        }
    }
    const auto signedDistance = [&](const label celli)
    {
        if (mag(cellValue_[celli]) == VGREAT)
        {
            cellValue_[celli] = distance(C[celli]);
        }
        return cellValue_[celli];
    };

    const labelUList& own = mesh_.owner();
    const labelUList& nei = mesh_.neighbour();
    const surfaceScalarField& deltaCoeffs = mesh_.nonOrthDeltaCoeffs();
    const surfaceScalarField& magSf = mesh_.magSf();
    const scalarField& V = mesh_.V();
    // Owner-to-neighbour centre vectors of coupled patches, on first use
    PtrList<vectorField> patchDelta(mesh_.boundary().size());

    for (const label celli : candidates)
    {
        if (cellValue_[celli] <= 0)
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
                if (cellStamp_[other] == stamp_ && cellValue_[other] < 0)
                {
                    dn = signedDistance(other);
                }
                coeff = magSf[facei]*deltaCoeffs[facei];
            }
            else
            {
                // Across a processor (or cyclic) boundary: the neighbour's
                // centre is this centre plus the patch's delta (beyond the
                // bounding sphere: outside, its distance unused)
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
                const point x = C[celli] + patchDelta[patchi][k];
                dn = mag(x - centre) > rOutside ? VGREAT : distance(x);
                coeff = fvp.magSf()[k]*deltaCoeffs.boundaryField()[patchi][k];
            }
            if (dn < 0)
            {
                w += coeff*(-dn)/signedDistance(celli);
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
