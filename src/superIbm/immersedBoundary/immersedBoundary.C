/*---------------------------------------------------------------------------*\
  superIbmFoam: particle-resolved DNS of superquadric particles
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later (as OpenFOAM).
\*---------------------------------------------------------------------------*/

#include "immersedBoundary.H"
#include "syncTools.H"
#include "eigenConversion.H"
#include "fvc.H"
#include "unitConversion.H"
#include "Time.H"
#include "wallPolyPatch.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::immersedBoundary::mapParticles(const bool movingOnly)
{
    const superDEM::ParticleState& ps = dem_.system().particles();

    scalarField& eps = coveredSum_;

    forAll(names_, i)
    {
        if
        (
            movingOnly
         && (
                ps.mode[i] == superDEM::MotionMode::Fixed
             || movedSinceMapping(i) <= remapDistance_
            )
        )
        {
            continue;
        }
        // A restart maps at the poses of the last mapping before the write
        if (movingOnly || !restoredMapping_)
        {
            mappedPosition_[i] = ps.position[i];
            mappedOrientation_[i] = ps.orientation[i];
        }
        // Remove the old forcing
        for (const label c : forceCells_[i])
        {
            force_->primitiveFieldRef()[c] = Zero;
        }
        cellMap_->covered
        (
            dem_.system().particleShape(i),
            mappedPosition_[i],
            mappedOrientation_[i].toRotationMatrix(),
            cells_[i],
            fractions_[i]
        );
        mapForcing(i);
        forcing_[i].setSize(forceCells_[i].size());
        forcing_[i] = Zero;
    }
    // The sum afresh, not by removing old footprints and adding new ones:
    // its bits then depend on the poses only, and a restart continues
    // exactly
    eps = 0;
    forAll(names_, i)
    {
        forAll(cells_[i], k)
        {
            eps[cells_[i][k]] += fractions_[i][k];
        }
    }
    volumeFraction_->primitiveFieldRef() = min(eps, scalar(1));
    volumeFraction_->correctBoundaryConditions();
}


Foam::scalar Foam::immersedBoundary::movedSinceMapping(const label i) const
{
    const superDEM::ParticleState& ps = dem_.system().particles();
    const superDEM::Superquadric& shape = dem_.system().particleShape(i);
    const scalar shift = (ps.position[i] - mappedPosition_[i]).norm();
    if (shape.isSphere())
    {
        return shift;
    }
    const scalar angle =
        ps.orientation[i].angularDistance(mappedOrientation_[i]);
    return shift + angle*shape.boundingRadius();
}


void Foam::immersedBoundary::mapForcing(const label i)
{
    if (!wallForcing_)
    {
        forceCells_[i] = cells_[i];
        return;
    }

    const scalarField& V = mesh_.V();

    // Search one layer of cells beyond the bounding sphere: the cells next
    // to the inside ones are about as large as the covered cells. The
    // largest over all processors, so that a processor holding only such a
    // neighbour (no covered cell) still finds it.
    scalar margin = 0;
    for (const label c : cells_[i])
    {
        margin = max(margin, 2*Foam::cbrt(V[c]));
    }
    reduce(margin, maxOp<scalar>());
    DynamicList<scalar> weights;
    cellMap_->wallCells
    (
        dem_.system().particleShape(i),
        mappedPosition_[i],
        mappedOrientation_[i].toRotationMatrix(),
        margin,
        forceCells_[i],
        weights
    );

    // Inside cells hold U_p (the fully covered rate); a wall cell's rate
    // nu w grows without bound as its centre nears the surface
    wallRate_[i].setSize(weights.size());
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
        const scalar solidRate =
            viscousRate_[forceCells_[i][k]]/fractionGap(forceCells_[i][k]);
        if (weights[k] < 0)
        {
            wallRate_[i][k] = solidRate;
            insideCells_[i].append(forceCells_[i][k]);
        }
        else
        {
            wallRate_[i][k] = min(nu_*weights[k], solidRate);
        }
    }
    if (sharpFlux_)
    {
        for (const label c : insideCells_[i])
        {
            insideOf_[c] = i;
        }
    }
    if (returnReduce(insideCells_[i].size(), sumOp<label>()) == 0)
    {
        WarningInFunction
            << "particle " << names_[i] << ": no cell centre lies inside,"
            << " so the wall forcing does not see it; refine the mesh or use"
            << " forcing { method fraction; }" << endl;
    }
}


void Foam::immersedBoundary::constrainFlux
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


void Foam::immersedBoundary::innerMomenta
(
    const volVectorField& U,
    List<vector>& P,
    List<vector>& L
) const
{
    const superDEM::ParticleState& ps = dem_.system().particles();
    const vectorField& C = mesh_.C();
    const scalarField& V = mesh_.V();

    forAll(names_, i)
    {
        const vector X(toFoam(ps.position[i]));
        P[i] = Zero;
        L[i] = Zero;
        forAll(cells_[i], k)
        {
            const label c = cells_[i][k];
            const vector m(coveredShare(i, k)*V[c]*U[c]);
            P[i] += m;
            L[i] += (C[c] - X) ^ m;
        }
    }
    Pstream::listCombineGather(P, plusEqOp<vector>());
    Pstream::listCombineScatter(P);
    Pstream::listCombineGather(L, plusEqOp<vector>());
    Pstream::listCombineScatter(L);
}


Foam::scalar Foam::immersedBoundary::coveredShare
(
    const label i,
    const label k
) const
{
    return fractions_[i][k]/max(coveredSum_[cells_[i][k]], scalar(1));
}


Foam::scalar Foam::immersedBoundary::equivalentDiameter(const label i) const
{
    return dem_.system().particleShape(i).volumeEquivalentDiameter();
}


Foam::scalar Foam::immersedBoundary::forceScale(const label i) const
{
    const scalar d = equivalentDiameter(i);
    return 0.5*rhoFluid_*sqr(Uref_)*constant::mathematical::pi*sqr(d)/4;
}


Foam::vector Foam::immersedBoundary::particleVelocity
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


Foam::vector Foam::immersedBoundary::particleVelocity
(
    const label i,
    const label c
) const
{
    return particleVelocity(i, mesh_.C()[c]);
}


Foam::scalar Foam::immersedBoundary::forcingCoefficient
(
    const label i,
    const label k
) const
{
    if (wallForcing_)
    {
        return wallRate_[i][k];
    }
    const label c = forceCells_[i][k];
    const scalar gap =
        max(1 - volumeFraction_->primitiveField()[c], fractionGap(c));
    const scalar rate = viscousForcing_ ? viscousRate_[c] : diagA_[c];
    return rate*coveredShare(i, k)/gap;
}


void Foam::immersedBoundary::sizeParticleLists()
{
    const label n = names_.size();
    cells_.setSize(n);
    fractions_.setSize(n);
    forceCells_.setSize(n);
    wallRate_.setSize(n);
    insideCells_.setSize(n);
    forcing_.setSize(n);
    hydroForce_.setSize(n, Zero);
    hydroTorque_.setSize(n, Zero);
    innerMomentum_.setSize(n, Zero);
    innerAngularMomentum_.setSize(n, Zero);
    lastAcceleration_.setSize(n, Zero);
    lastAngularAcceleration_.setSize(n, Zero);
    mappedPosition_.resize(n);
    mappedOrientation_.resize(n);
}


void Foam::immersedBoundary::createFields()
{
    volumeFraction_.reset
    (
        new volScalarField
        (
            IOobject
            (
                "ibmVolumeFraction",
                mesh_.time().timeName(),
                mesh_,
                IOobject::NO_READ,
                IOobject::AUTO_WRITE
            ),
            mesh_,
            dimensionedScalar(dimless, Zero)
        )
    );
    force_.reset
    (
        new volVectorField
        (
            IOobject
            (
                "ibmForce",
                mesh_.time().timeName(),
                mesh_,
                IOobject::NO_READ,
                IOobject::AUTO_WRITE
            ),
            mesh_,
            dimensionedVector(dimAcceleration, Zero)
        )
    );

    coveredSum_.setSize(mesh_.nCells(), Zero);
    wallCell_.setSize(mesh_.nCells(), false);
    for (const fvPatch& patch : mesh_.boundary())
    {
        if (isA<wallPolyPatch>(patch.patch()))
        {
            for (const label c : patch.faceCells())
            {
                wallCell_[c] = true;
            }
        }
    }
}


void Foam::immersedBoundary::reportScene() const
{
    const label n = names_.size();
    const superDEM::ParticleState& ps = dem_.system().particles();
    label nFixed = 0, nPrescribed = 0, nFree = 0, nSpheres = 0;
    forAll(names_, i)
    {
        nFixed += ps.mode[i] == superDEM::MotionMode::Fixed;
        nPrescribed += ps.mode[i] == superDEM::MotionMode::Prescribed;
        nFree += ps.mode[i] == superDEM::MotionMode::Free;
        nSpheres += dem_.system().particleShape(i).isSphere();
    }
    const scalar covered = gSum(volumeFraction_->primitiveField()*mesh_.V());
    scalar exact = 0;
    forAll(names_, i)
    {
        exact += dem_.system().particleShape(i).volume();
    }

    Info<< "immersedBoundary: " << n << " particles (" << nFixed << " fixed, "
        << nPrescribed << " prescribed, " << nFree << " free; " << nSpheres
        << " spheres on the exact sphere path)" << nl
        << "    covered volume " << covered << " m3, particles "
        << exact << " m3 (" << 100*(covered/exact - 1) << " %)" << nl;
    if (!anyMoving_)
    {
        Info<< "    all particles fixed: volume fraction computed once,"
            << " no DEM" << nl;
    }
    else if (!anyFree_)
    {
        Info<< "    no free particles: no DEM, prescribed motion only" << nl;
    }
    else if (n == 1)
    {
        Info<< "    single free particle: no neighbour search" << nl;
    }
    if (anyFree_)
    {
        // Time scales the DEM cannot step stop the run here, before the
        // first fluid solve (with adjustTimeStep maxDeltaT limits the step)
        const scalar dtDem = demTimeStep();
        if (!adjustableTimeStep())
        {
            subStepCount(mesh_.time().deltaTValue());
        }
        Info<< "    DEM step " << dtDem << " s" << nl;
    }
    Info<< endl;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::immersedBoundary::immersedBoundary(const volVectorField& U)
:
    mesh_(U.mesh()),
    dict_(),
    rhoFluid_(1),
    gravity_(Zero),
    Uref_(1),
    dragDir_(1, 0, 0),
    liftDir_(0, 1, 0),
    names_(),
    dem_(),
    cellMap_(),
    remapDistance_(0),
    restoredMapping_(false),
    wallForcing_(false),
    nu_(0),
    sharpFlux_(false),
    insideCells_(),
    insideOf_(),
    diagA_(),
    viscousForcing_(true),
    penaltyNumber_(28),
    viscousRate_(),
    maxFractionGap_(1e-6),
    innerMomentumValid_(false),
    virtualMass_(2),
    virtualInertia_(4),
    maxParticleCo_(0.5),
    maxSubSteps_(1000),
    impactSpeed_(0.1),
    anyMoving_(false),
    anyFree_(false),
    demSubSteps_(0),
    cost_(Zero),
    costSteps_(0),
    lastCostReport_(0),
    vtkSegments_(16),
    steadyTolerance_(0),
    steadyWindow_(0),
    jumped_(false),
    stopAtRest_()
{
    IOobject io
    (
        "particleProperties",
        mesh_.time().constant(),
        mesh_,
        IOobject::MUST_READ,
        IOobject::NO_WRITE
    );
    if (!particleInput::headerCheck(io))
    {
        Info<< "immersedBoundary: no constant/particleProperties,"
            << " running without particles (as pimpleFoam)" << nl << endl;
        return;
    }

    dict_.reset(new IOdictionary(io));
    readParticles();
    dem_.setGravity(toEigen(gravity_));
    dem_.setFluidDensity(rhoFluid_);

    sizeParticleLists();

    readState();
    readForcing();
    readLubrication();
    readSteadyState();
    if (dict_().found("stopAtRest"))
    {
        stopAtRest_.reset
        (
            new stopAtRest
            (
                dict_().subDict("stopAtRest"), dem_, mesh_.time().value()
            )
        );
    }

    createFields();
    mapParticles(false);

    // A fresh start: the fluid inside moving particles is that of the
    // initial field (a restart has read it with the particle state)
    if (anyMoving_ && !innerMomentumValid_)
    {
        innerMomenta(U, innerMomentum_, innerAngularMomentum_);
        innerMomentumValid_ = true;
    }

    reportScene();

    if (anyFree_)
    {
        bed_.reset
        (
            new bedMonitor
            (
                mesh_, dict_().subOrEmptyDict("bedMonitor"), names_, dem_,
                rhoFluid_
            )
        );
    }
    openOutputs();
    writeShapes();
    clock_.timeIncrement();
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::immersedBoundary::addForcing(fvVectorMatrix& UEqn)
{
    if (!active())
    {
        return;
    }

    const scalarField& V = mesh_.V();

    if (!viscousForcing_)
    {
        diagA_ = UEqn.A()().primitiveField();
    }

    // Since the last update: the momentum matrix, time step and function
    // objects, counted with the fluid solve
    clock_.timeIncrement();

    // fvMatrix diagonal and source are per volume times V
    scalarField& diag = UEqn.diag();
    vectorField& source = UEqn.source();
    forAll(names_, i)
    {
        forAll(forceCells_[i], k)
        {
            const label c = forceCells_[i][k];
            const scalar kappaV = forcingCoefficient(i, k)*V[c];
            diag[c] += kappaV;
            source[c] += kappaV*particleVelocity(i, c);
        }
    }
    addCost(costPart::forcing);
}


bool Foam::immersedBoundary::update(const volVectorField& U)
{
    if (!active())
    {
        return false;
    }

    const superDEM::ParticleState& ps = dem_.system().particles();
    const vectorField& C = mesh_.C();
    const scalarField& V = mesh_.V();
    const scalar deltaT = mesh_.time().deltaTValue();
    // The fluid solve since addForcing is counted in the step, not a part
    clock_.timeIncrement();

    // Loads from the forcing with the final velocity (eq. 2.1, 2.6): the
    // fluid received f = kappa (U_p - U), the particle receives -f
    vectorField& fTotal = force_->primitiveFieldRef();
    forAll(names_, i)
    {
        for (const label c : forceCells_[i])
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
            forAll(forceCells_[i], k)
            {
                const label c = forceCells_[i][k];
                const scalar kappa = forcingCoefficient(i, k);
                ++nForcing[c];
                kappaSum[c] += kappa;
                kappaU[c] += kappa*particleVelocity(i, c);
            }
        }
    }

    forAll(names_, i)
    {
        const vector X(toFoam(ps.position[i]));
        vector F(Zero), T(Zero);
        forAll(forceCells_[i], k)
        {
            const label c = forceCells_[i][k];
            const vector target
            (
                shared && nForcing[c] > 1 && kappaSum[c] > VSMALL
              ? kappaU[c]/kappaSum[c]
              : particleVelocity(i, c)
            );
            forcing_[i][k] = forcingCoefficient(i, k)*(target - U[c]);
            fTotal[c] += forcing_[i][k];

            const vector Fc(-rhoFluid_*V[c]*forcing_[i][k]);
            F += Fc;
            T += (C[c] - X) ^ Fc;
        }
        hydroForce_[i] = F;
        hydroTorque_[i] = T;
    }
    Pstream::listCombineGather(hydroForce_, plusEqOp<vector>());
    Pstream::listCombineScatter(hydroForce_);
    Pstream::listCombineGather(hydroTorque_, plusEqOp<vector>());
    Pstream::listCombineScatter(hydroTorque_);

    // Rate of change of the fluid momentum inside moving particles
    if (anyMoving_)
    {
        List<vector> P(names_.size()), L(names_.size());
        innerMomenta(U, P, L);
        if (innerMomentumValid_)
        {
            forAll(names_, i)
            {
                hydroForce_[i] += rhoFluid_*(P[i] - innerMomentum_[i])/deltaT;
                hydroTorque_[i] +=
                    rhoFluid_*(L[i] - innerAngularMomentum_[i])/deltaT;
            }
        }
        innerMomentum_ = P;
        innerAngularMomentum_ = L;
        innerMomentumValid_ = true;
    }
    addCost(costPart::loads);

    if (anyMoving_)
    {
        moveParticles(deltaT);
        if (bed_.valid())
        {
            bed_->check(dem_, hydroForce_);
        }
        addCost(costPart::dem);
        mapParticles(true);
        addCost(costPart::mapping);
    }

    // Loads of the step and the particle state at its end
    writeOutputs();
    if (bed_.valid())
    {
        bed_->write(dem_, hydroForce_);
    }

    const bool stop =
        updateSteadyStop()
     || (stopAtRest_.valid() && stopAtRest_->atRest(dem_, mesh_.time().value()));
    addCost(costPart::output);
    return stop;
}


void Foam::immersedBoundary::write()
{
    if (!active())
    {
        return;
    }
    if (mesh_.time().writeTime())
    {
        writeState();
        writeShapes();
    }
    addCost(costPart::output);
    reportCost();
}


void Foam::immersedBoundary::addCost(const costPart part)
{
    cost_[part] += clock_.timeIncrement();
}


void Foam::immersedBoundary::reportCost()
{
    ++costSteps_;
    if (costSteps_ < 100 && !mesh_.time().writeTime())
    {
        return;
    }
    const scalar elapsed = clock_.elapsedTime();
    const scalar total = max(elapsed - lastCostReport_, VSMALL);
    lastCostReport_ = elapsed;
    scalar parts = 0;
    for (const scalar c : cost_)
    {
        parts += c;
    }
    const auto pct = [&](const scalar c)
    {
        return label(100*min(c/total, scalar(1)) + 0.5);
    };
    Info<< "immersedBoundary: " << costSteps_ << " steps, " << total
        << " s wall clock: fluid and function objects " << pct(total - parts)
        << " %, mapping "
        << pct(cost_[mapping]) << " %, forcing " << pct(cost_[forcing])
        << " %, loads " << pct(cost_[loads]) << " %, DEM "
        << pct(cost_[dem]) << " % (" << demSubSteps_ << " sub-steps),"
        << " output " << pct(cost_[output]) << " %" << endl;
    cost_ = Zero;
    costSteps_ = 0;
}


// ************************************************************************* //
