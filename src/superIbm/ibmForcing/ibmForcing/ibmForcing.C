/*---------------------------------------------------------------------------*\
  superIbmFoam: particle-resolved DNS of superquadric particles
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later (as OpenFOAM).
\*---------------------------------------------------------------------------*/

#include "ibmForcing.H"
#include "eigenConversion.H"
#include "Time.H"
#include "wallPolyPatch.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(ibmForcing, 0);
    defineRunTimeSelectionTable(ibmForcing, dictionary);
}


// * * * * * * * * * * * * * * Static Member Functions * * * * * * * * * * * //

Foam::scalar Foam::ibmForcing::kinematicViscosity(const fvMesh& mesh)
{
    const IOdictionary& transport =
        mesh.lookupObject<IOdictionary>("transportProperties");
    return dimensionedScalar("nu", dimViscosity, transport).value();
}


// * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * * * //

bool Foam::ibmForcing::viscousScale(const dictionary& dict)
{
    const word scale(dict.getOrDefault<word>("scale", "viscous"));
    if (scale != "viscous" && scale != "matrix")
    {
        FatalIOErrorInFunction(dict)
            << "forcing: scale '" << scale << "': expected viscous or matrix"
            << exit(FatalIOError);
    }
    return scale == "viscous";
}


Foam::scalar Foam::ibmForcing::readViscousRate
(
    const dictionary& dict,
    const bool computeRate
)
{
    const scalar beta = dict.getOrDefault<scalar>("penaltyNumber", 28);
    if (!(beta > 0))
    {
        FatalIOErrorInFunction(dict)
            << "forcing: penaltyNumber " << beta
            << " must be positive" << exit(FatalIOError);
    }
    if (computeRate)
    {
        nu_ = kinematicViscosity(mesh_);
        viscousRate_ = beta*nu_/pow(mesh_.V().field(), 2.0/3.0);
    }
    return beta;
}


Foam::vector Foam::ibmForcing::particleVelocity
(
    const label i,
    const point& x
) const
{
    const superDEM::ParticleState& ps = dem_.system().particles();
    return toFoam
    (
        superDEM::rigidBodyVelocity
        (
            ps.velocity[i], ps.omega[i], ps.position[i], toEigen(x)
        )
    );
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::ibmForcing::ibmForcing
(
    const dictionary& dict,
    const fvMesh& mesh,
    const wordList& names,
    const superDEM::DemSolver& dem,
    const particleCoverage& coverage,
    const scalar maxFractionGap
)
:
    onWallPatch_(mesh.nCells(), false),
    maxFractionGap_(maxFractionGap),
    force_
    (
        IOobject
        (
            "ibmForce",
            mesh.time().timeName(),
            mesh,
            IOobject::NO_READ,
            IOobject::AUTO_WRITE
        ),
        mesh,
        dimensionedVector(dimAcceleration, Zero)
    ),
    mesh_(mesh),
    names_(names),
    dem_(dem),
    coverage_(coverage),
    cells_(names.size()),
    nu_(0),
    viscousRate_()
{
    for (const fvPatch& patch : mesh_.boundary())
    {
        if (isA<wallPolyPatch>(patch.patch()))
        {
            for (const label c : patch.faceCells())
            {
                onWallPatch_[c] = true;
            }
        }
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::ibmForcing::map
(
    const labelUList& moved,
    const particleCellMap& cellMap,
    const superDEM::Vector3dList& positions,
    const superDEM::QuaternionList& orientations
)
{
    vectorField& f = force_.primitiveFieldRef();
    for (const label i : moved)
    {
        for (const label c : cells_[i])
        {
            f[c] = Zero;
        }
    }
    startMapping(moved);
    for (const label i : moved)
    {
        mapCells
        (
            i, cellMap, dem_.system().particleShape(i), positions[i],
            orientations[i].toRotationMatrix()
        );
    }
    finishMapping(moved);
}


void Foam::ibmForcing::addSup(fvVectorMatrix& UEqn) const
{
    const scalarField& V = mesh_.V();
    const vectorField& C = mesh_.C();

    // fvMatrix diagonal and source are per volume times V
    scalarField& diag = UEqn.diag();
    vectorField& source = UEqn.source();
    forAll(names_, i)
    {
        forAll(cells_[i], k)
        {
            const label c = cells_[i][k];
            const scalar kappaV = coefficient(i, k)*V[c];
            diag[c] += kappaV;
            source[c] += kappaV*particleVelocity(i, C[c]);
        }
    }
}


void Foam::ibmForcing::loads
(
    const volVectorField& U,
    const scalar rhoFluid,
    List<vector>& force,
    List<vector>& torque
)
{
    const superDEM::ParticleState& ps = dem_.system().particles();
    const vectorField& C = mesh_.C();
    const scalarField& V = mesh_.V();

    vectorField& fTotal = force_.primitiveFieldRef();
    forAll(names_, i)
    {
        for (const label c : cells_[i])
        {
            fTotal[c] = Zero;
        }
    }

    // A cell forced by several particles (bodies at a contact or closer
    // than a cell) is driven to the kappa-weighted mean U_m of their
    // velocities, and particle i receives its kappa_i's part of the cell's
    // forcing, kappa_i (U_m - U): the cell's load is split in proportion
    // to the shares. Each particle's own kappa_i (U_i - U) would add
    // kappa_i (U_i - U_m), a coupling of the bodies' relative velocity at
    // the fully covered rate (rate/maxFractionGap) that the explicit
    // particle update cannot integrate: two soft spheres meeting at 1 m/s
    // were thrown apart at a hundred times that speed within a step.
    const bool shared = names_.size() > 1;
    labelList nForcing(shared ? mesh_.nCells() : 0, Zero);
    scalarField kappaSum(shared ? mesh_.nCells() : 0, Zero);
    vectorField kappaU(shared ? mesh_.nCells() : 0, Zero);
    if (shared)
    {
        forAll(names_, i)
        {
            forAll(cells_[i], k)
            {
                const label c = cells_[i][k];
                const scalar kappa = coefficient(i, k);
                ++nForcing[c];
                kappaSum[c] += kappa;
                kappaU[c] += kappa*particleVelocity(i, C[c]);
            }
        }
    }

    forAll(names_, i)
    {
        const vector X(toFoam(ps.position[i]));
        vector F(Zero), T(Zero);
        forAll(cells_[i], k)
        {
            const label c = cells_[i][k];
            const vector target
            (
                shared && nForcing[c] > 1 && kappaSum[c] > VSMALL
              ? kappaU[c]/kappaSum[c]
              : particleVelocity(i, C[c])
            );
            const vector f(coefficient(i, k)*(target - U[c]));
            fTotal[c] += f;

            const vector Fc(-rhoFluid*V[c]*f);
            F += Fc;
            T += (C[c] - X) ^ Fc;
        }
        force[i] = F;
        torque[i] = T;
    }
    Pstream::listCombineGather(force, plusEqOp<vector>());
    Pstream::listCombineScatter(force);
    Pstream::listCombineGather(torque, plusEqOp<vector>());
    Pstream::listCombineScatter(torque);
}


// ************************************************************************* //
