/*---------------------------------------------------------------------------*\
  superIbmFoam: particle-resolved DNS of superquadric particles
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later (as OpenFOAM).
\*---------------------------------------------------------------------------*/

#include "surfaceForcing.H"
#include "addToRunTimeSelectionTable.H"
#include "syncTools.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(surfaceForcing, 0);
    addToRunTimeSelectionTable(ibmForcing, surfaceForcing, dictionary);
}


// * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * * * //

void Foam::surfaceForcing::mapCells
(
    const label i,
    const particleCellMap& cellMap,
    const superDEM::Superquadric& shape,
    const Eigen::Vector3d& X,
    const Eigen::Matrix3d& R
)
{
    DynamicList<scalar> weights;
    cellMap.surfaceCells(i, shape, X, R, margin_[i], cells_[i], weights);

    // Inside cells hold U_p (the fully covered rate); a cell outside gets
    // the rate nu w, which grows without bound as its centre nears the
    // surface
    rates_[i].setSize(weights.size());
    if (sharpFlux_)
    {
        for (const label c : insideCells_[i])
        {
            insideOf_[c] = -1;
        }
    }
    insideCells_[i].clear();
    forAll(weights, k)
    {
        const label c = cells_[i][k];
        const scalar solidRate = viscousRate_[c]/fractionGap(c);
        if (weights[k] < 0)
        {
            rates_[i][k] = solidRate;
            insideCells_[i].append(c);
        }
        else
        {
            rates_[i][k] = min(nu_*weights[k], solidRate);
        }
    }
    if (sharpFlux_)
    {
        for (const label c : insideCells_[i])
        {
            insideOf_[c] = i;
        }
    }
}


void Foam::surfaceForcing::startMapping(const labelUList& moved)
{
    // Search one layer of cells beyond the bounding sphere: the cells next
    // to the inside ones are about as large as the covered cells. The
    // largest over all processors, so that a processor holding only such a
    // neighbour (no covered cell) still finds it.
    const scalarField& V = mesh_.V();
    scalarList margin(moved.size(), Zero);
    forAll(moved, k)
    {
        for (const label c : coverage_.cells(moved[k]))
        {
            margin[k] = max(margin[k], 2*Foam::cbrt(V[c]));
        }
    }
    Pstream::listCombineGather(margin, maxEqOp<scalar>());
    Pstream::listCombineScatter(margin);
    forAll(moved, k)
    {
        margin_[moved[k]] = margin[k];
    }
}


void Foam::surfaceForcing::finishMapping(const labelUList& moved)
{
    labelList nInside(moved.size());
    forAll(moved, k)
    {
        nInside[k] = insideCells_[moved[k]].size();
    }
    Pstream::listCombineGather(nInside, plusEqOp<label>());
    Pstream::listCombineScatter(nInside);
    forAll(moved, k)
    {
        if (nInside[k] == 0)
        {
            WarningInFunction
                << "particle " << names_[moved[k]] << ": no cell centre lies"
                << " inside, so the surface forcing does not see it; refine"
                << " the mesh or use forcing { method fraction; }" << endl;
        }
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::surfaceForcing::surfaceForcing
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
    rates_(names.size()),
    sharpFlux_(dict.getOrDefault<bool>("sharpFlux", false)),
    insideCells_(names.size()),
    insideOf_(sharpFlux_ ? mesh.nCells() : 0, -1),
    margin_(names.size(), Zero)
{
    const bool viscous = viscousScale(dict);
    readViscousRate(dict, viscous);
    if (!viscous)
    {
        FatalIOErrorInFunction(dict)
            << "forcing: method surface needs scale viscous"
            << exit(FatalIOError);
    }
    Info<< "immersedBoundary: surface forcing (cells with centres inside"
        << " hold U_p, the next cells nu w, nu = " << nu_ << " m2/s)" << nl;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::surfaceForcing::constrainFlux
(
    surfaceScalarField& phiHbyA,
    surfaceScalarField& rAUf,
    const volScalarField& rAU
) const
{
    if (!sharpFlux_)
    {
        return;
    }
    const vectorField& Cf = mesh_.Cf();
    const vectorField& Sf = mesh_.Sf();
    const labelUList& own = mesh_.owner();
    const labelUList& nei = mesh_.neighbour();

    const auto rigidFlux = [&](const label i, const point& x, const vector& S)
    {
        return S & particleVelocity(i, x);
    };

    scalarField& phi = phiHbyA.primitiveFieldRef();
    scalarField& gamma = rAUf.primitiveFieldRef();
    forAll(nei, facei)
    {
        const label i = max(insideOf_[own[facei]], insideOf_[nei[facei]]);
        if (i < 0)
        {
            continue;
        }
        phi[facei] = rigidFlux(i, Cf[facei], Sf[facei]);
        gamma[facei] = min(rAU[own[facei]], rAU[nei[facei]]);
    }

    // Coupled faces: the neighbour's inside flag and rAU across the boundary
    labelList nbrInside(mesh_.nBoundaryFaces(), -1);
    forAll(nbrInside, bFacei)
    {
        nbrInside[bFacei] = insideOf_[own[mesh_.nInternalFaces() + bFacei]];
    }
    syncTools::swapBoundaryFaceList(mesh_, nbrInside);
    forAll(mesh_.boundary(), patchi)
    {
        const fvPatch& fvp = mesh_.boundary()[patchi];
        if (!fvp.coupled())
        {
            continue;
        }
        const scalarField rAUn(rAU.boundaryField()[patchi].patchNeighbourField());
        const labelUList& faceCells = fvp.faceCells();
        fvsPatchScalarField& phip = phiHbyA.boundaryFieldRef()[patchi];
        fvsPatchScalarField& gammap = rAUf.boundaryFieldRef()[patchi];
        forAll(fvp, k)
        {
            const label bFacei = fvp.start() + k - mesh_.nInternalFaces();
            const label i = max(insideOf_[faceCells[k]], nbrInside[bFacei]);
            if (i < 0)
            {
                continue;
            }
            phip[k] = rigidFlux(i, fvp.Cf()[k], fvp.Sf()[k]);
            gammap[k] = min(rAU[faceCells[k]], rAUn[k]);
        }
    }
}


// ************************************************************************* //
