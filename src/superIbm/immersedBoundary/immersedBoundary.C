/*---------------------------------------------------------------------------*\
  superIbmFoam: particle-resolved DNS of superquadric particles
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later (as OpenFOAM).
\*---------------------------------------------------------------------------*/

#include "immersedBoundary.H"
#include "eigenConversion.H"
#include "unitConversion.H"
#include "Time.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(immersedBoundary, 0);
}


// * * * * * * * * * * * * * * Static Member Functions * * * * * * * * * * * //

const Foam::immersedBoundary& Foam::immersedBoundary::lookup
(
    const objectRegistry& obr,
    const dictionary& dict
)
{
    const immersedBoundary* ibm =
        obr.findObject<immersedBoundary>("immersedBoundary");
    if (!ibm || !ibm->active())
    {
        FatalIOErrorInFunction(dict)
            << dict.dictName() << ": needs the particles of superIbmFoam"
            << " (constant/particleProperties)" << exit(FatalIOError);
    }
    return *ibm;
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::immersedBoundary::mapParticles(const bool movingOnly)
{
    const superDEM::ParticleState& ps = dem_.system().particles();

    DynamicList<label> moved(names_.size());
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
        const superDEM::Superquadric& shape = dem_.system().particleShape(i);
        const Eigen::Matrix3d R(mappedOrientation_[i].toRotationMatrix());
        coverage_->map(i, cellMap_(), shape, mappedPosition_[i], R);
        moved.append(i);
    }
    forcing_->map(moved, cellMap_(), mappedPosition_, mappedOrientation_);
    coverage_->sum();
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
        const DynamicList<label>& cells = coverage_->cells(i);
        forAll(cells, k)
        {
            const label c = cells[k];
            const vector m(coverage_->share(i, k)*V[c]*U[c]);
            P[i] += m;
            L[i] += (C[c] - X) ^ m;
        }
    }
    Pstream::listCombineGather(P, plusEqOp<vector>());
    Pstream::listCombineScatter(P);
    Pstream::listCombineGather(L, plusEqOp<vector>());
    Pstream::listCombineScatter(L);
}


Foam::scalar Foam::immersedBoundary::equivalentDiameter(const label i) const
{
    return dem_.system().particleShape(i).volumeEquivalentDiameter();
}


Foam::scalar Foam::immersedBoundary::maxDeltaT() const
{
    return active() ? coupling_->maxDeltaT(coverage_()) : GREAT;
}


Foam::scalar Foam::immersedBoundary::dragCoefficient(const label i) const
{
    return (hydroForce_[i] & dragDir_)/forceScale(i);
}


Foam::scalar Foam::immersedBoundary::forceScale(const label i) const
{
    const scalar d = equivalentDiameter(i);
    return 0.5*rhoFluid_*sqr(Uref_)*constant::mathematical::pi*sqr(d)/4;
}


void Foam::immersedBoundary::sizeParticleLists()
{
    const label n = names_.size();
    hydroForce_.setSize(n, Zero);
    hydroTorque_.setSize(n, Zero);
    innerMomentum_.setSize(n, Zero);
    innerAngularMomentum_.setSize(n, Zero);
    mappedPosition_.resize(n);
    mappedOrientation_.resize(n);
}


void Foam::immersedBoundary::createForcing()
{
    coverage_.reset(new particleCoverage(mesh_, names_.size()));
    forcing_ = ibmForcing::New
    (
        dict_(), mesh_, names_, dem_, coverage_(), maxFractionGap_
    );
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
    const scalar covered =
        gSum(coverage_->volumeFraction().primitiveField()*mesh_.V());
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
    if (!anyMoving())
    {
        Info<< "    all particles fixed: volume fraction computed once,"
            << " no DEM" << nl;
    }
    else if (!anyFree())
    {
        Info<< "    no free particles: no DEM, prescribed motion only" << nl;
    }
    else if (n == 1)
    {
        Info<< "    single free particle: no neighbour search" << nl;
    }
    if (anyFree())
    {
        // Time scales the DEM cannot step stop the run here, before the
        // first fluid solve (with adjustTimeStep maxDeltaT limits the step)
        const scalar dtDem = coupling_->demTimeStep();
        if (!coupling_->adjustableTimeStep())
        {
            coupling_->subStepCount(mesh_.time().deltaTValue(), nullptr);
        }
        Info<< "    DEM step " << dtDem << " s" << nl;
    }
    Info<< endl;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::immersedBoundary::immersedBoundary(const volVectorField& U)
:
    regIOobject
    (
        IOobject
        (
            "immersedBoundary",
            U.time().timeName(),
            U.mesh(),
            IOobject::NO_READ,
            IOobject::AUTO_WRITE
        )
    ),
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
    coverage_(),
    forcing_(),
    remapDistance_(0),
    restoredMapping_(false),
    maxFractionGap_(1e-6),
    innerMomentumValid_(false),
    coupling_(),
    cost_(Zero),
    costSteps_(0),
    lastCostReport_(0),
    writtenTimeIndex_(-1),
    iterationJumps_(0)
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
    checkMovedEntries();
    readParticles();
    dem_.setGravity(toEigen(gravity_));
    dem_.setFluidDensity(rhoFluid_);

    sizeParticleLists();

    readState();
    createForcing();
    readLubrication();

    mapParticles(false);

    // A fresh start: the fluid inside moving particles is that of the
    // initial field (a restart has read it with the particle state)
    if (anyMoving() && !innerMomentumValid_)
    {
        innerMomenta(U, innerMomentum_, innerAngularMomentum_);
        innerMomentumValid_ = true;
    }

    reportScene();

    if (anyFree())
    {
        bed_.reset
        (
            new bedMonitor
            (
                mesh_, dict_().subOrEmptyDict("bedMonitor"), names_, dem_
            )
        );
    }
    writtenTimeIndex_ = mesh_.time().timeIndex();
    clock_.timeIncrement();
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::immersedBoundary::addForcing(fvVectorMatrix& UEqn)
{
    if (!active())
    {
        return;
    }
    forcing_->prepare(UEqn);

    // Since the last update: the momentum matrix, time step and function
    // objects, counted with the fluid solve
    clock_.timeIncrement();

    forcing_->addSup(UEqn);
    addCost(costPart::forcing);
}


void Foam::immersedBoundary::constrainFlux
(
    surfaceScalarField& phiHbyA,
    surfaceScalarField& rAUf,
    const volScalarField& rAU
) const
{
    if (constrainsFlux())
    {
        forcing_->constrainFlux(phiHbyA, rAUf, rAU);
    }
}


void Foam::immersedBoundary::update(const volVectorField& U)
{
    if (!active())
    {
        return;
    }

    const scalar deltaT = mesh_.time().deltaTValue();
    // The fluid solve since addForcing is counted in the step, not a part
    clock_.timeIncrement();

    forcing_->loads(U, rhoFluid_, hydroForce_, hydroTorque_);

    // Rate of change of the fluid momentum inside moving particles
    if (anyMoving())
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

    if (anyMoving())
    {
        coupling_->move
        (
            deltaT, hydroForce_, hydroTorque_, bed_.valid() ? &bed_() : nullptr
        );
        if (bed_.valid())
        {
            bed_->check(dem_, hydroForce_);
        }
        addCost(costPart::dem);
        mapParticles(true);
        addCost(costPart::mapping);
    }

    // Loads of the step and the particle state at its end
    logLoads();

    addCost(costPart::output);
    reportCost();
}


bool Foam::immersedBoundary::writeObject
(
    IOstream::streamFormat,
    IOstream::versionNumber,
    IOstream::compressionType,
    const bool
) const
{
    const Time& runTime = mesh_.time();
    if (!active() || writtenTimeIndex_ == runTime.timeIndex())
    {
        return true;
    }
    writtenTimeIndex_ = runTime.timeIndex();
    // The fluid step before this call is not the particles' output
    clock_.timeIncrement();
    writeState();
    addCost(costPart::output);
    return true;
}


void Foam::immersedBoundary::addCost(const costPart part) const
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
        << pct(cost_[dem]) << " % (" << coupling_->subSteps() << " sub-steps),"
        << " output " << pct(cost_[output]) << " %" << endl;
    cost_ = Zero;
    costSteps_ = 0;
}


// ************************************************************************* //
