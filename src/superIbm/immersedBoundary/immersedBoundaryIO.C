/*---------------------------------------------------------------------------*\
  superIbmFoam: particle-resolved DNS of superquadric particles
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later (as OpenFOAM).
\*---------------------------------------------------------------------------*/
// immersedBoundary (immersedBoundary.H): reading constant/particleProperties
// and the restart state; writing the particle state, the series and the
// shapes

#include "immersedBoundary.H"
#include "syncTools.H"
#include "eigenConversion.H"
#include "fvc.H"
#include "unitConversion.H"
#include "Time.H"
#include "wallPolyPatch.H"


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::immersedBoundary::readParticles()
{
    const dictionary& dict = dict_();

    rhoFluid_ = dict.get<scalar>("rhoFluid");
    if (!(rhoFluid_ > 0))
    {
        FatalIOErrorInFunction(dict)
            << "rhoFluid " << rhoFluid_ << " must be positive"
            << exit(FatalIOError);
    }
    maxFractionGap_ = dict.getOrDefault<scalar>("maxFractionGap", 1e-6);
    if (!(maxFractionGap_ > 0 && maxFractionGap_ < 0.1))
    {
        FatalIOErrorInFunction(dict)
            << "maxFractionGap " << maxFractionGap_ << " outside (0, 0.1)"
            << exit(FatalIOError);
    }

    const dictionary coeffs(dict.subOrEmptyDict("coefficients"));
    particleInput::checkKeywords(coeffs, {"Uref", "dragDirection", "liftDirection"});
    Uref_ = coeffs.getOrDefault<scalar>("Uref", 1);
    dragDir_ = coeffs.getOrDefault<vector>("dragDirection", vector(1, 0, 0));
    liftDir_ = coeffs.getOrDefault<vector>("liftDirection", vector(0, 1, 0));
    if (!(Uref_ > 0) || mag(dragDir_) < VSMALL || mag(liftDir_) < VSMALL)
    {
        FatalIOErrorInFunction(coeffs)
            << "coefficients: Uref must be positive and the directions non-zero"
            << exit(FatalIOError);
    }
    dragDir_ /= mag(dragDir_);
    liftDir_ -= (liftDir_ & dragDir_)*dragDir_;
    if (mag(liftDir_) < SMALL)
    {
        FatalIOErrorInFunction(coeffs)
            << "coefficients: liftDirection is parallel to dragDirection"
            << exit(FatalIOError);
    }
    liftDir_ /= mag(liftDir_);

    const dictionary vfDict(dict.subOrEmptyDict("volumeFraction"));
    particleInput::checkKeywords
    (
        vfDict, {"maxDepth", "refineBand", "levelSet", "remapTolerance"}
    );
    cellMap_.reset(new particleCellMap(mesh_, vfDict));
    const scalar remapTolerance =
        vfDict.getOrDefault<scalar>("remapTolerance", 0);
    if (!(remapTolerance >= 0 && remapTolerance <= 0.5))
    {
        FatalIOErrorInFunction(vfDict)
            << "volumeFraction: remapTolerance " << remapTolerance
            << " outside [0, 0.5]" << exit(FatalIOError);
    }
    remapDistance_ = remapTolerance*Foam::cbrt(gMin(mesh_.V().field()));

    // Gravity, materials, interactions, walls, particles, insertions:
    // the description shared with superDEMFoam
    input_.reset
    (
        new particleInput
        (
            dict,
            dem_.system(),
            particleInput::ibmKeywords(),
            particleInput::stateExists(mesh_.time())
        )
    );
    names_ = input_->names();
    gravity_ = input_->gravity();
    dem_.setGravity(toEigen(gravity_));
    dem_.setFluidDensity(rhoFluid_);

    coupling_.reset
    (
        new particleCoupling(dict, mesh_, names_, dem_, input_(), rhoFluid_)
    );
}


void Foam::immersedBoundary::readState()
{
    const autoPtr<IOdictionary> state(input_->readState(mesh_.time(), dem_));
    if (!state.valid())
    {
        return;
    }
    // A state written by superDEMFoam (a packed bed) has no fluid entries:
    // the fluid inside the particles is then taken from the initial field
    if (!state->found("innerMomentum"))
    {
        Info<< "immersedBoundary: a particle state without fluid entries"
            << " (DEM only): the flow starts from the initial field" << endl;
        return;
    }
    // The poses of the last mapping (absent in older states: map afresh)
    const List<vector> X
    (
        state->getOrDefault<List<vector>>("mappedPosition", List<vector>())
    );
    const List<FixedList<scalar, 4>> q
    (
        state->getOrDefault<List<FixedList<scalar, 4>>>
        (
            "mappedQuaternion", List<FixedList<scalar, 4>>()
        )
    );
    if (X.size() == names_.size() && q.size() == names_.size())
    {
        forAll(X, i)
        {
            mappedPosition_[i] = toEigen(X[i]);
            mappedOrientation_[i] = toEigen(q[i]);
        }
        restoredMapping_ = true;
    }
    innerMomentum_ = state->get<List<vector>>("innerMomentum");
    innerAngularMomentum_ = state->get<List<vector>>("innerAngularMomentum");
    coupling_->readState(*state);
    innerMomentumValid_ = true;
}


void Foam::immersedBoundary::writeState() const
{
    // Full precision (entries keep the precision they are added with)
    const unsigned int precision = IOstream::defaultPrecision(17);
    dictionary extra;
    extra.add("innerMomentum", innerMomentum_);
    extra.add("innerAngularMomentum", innerAngularMomentum_);
    extra.add("hydroForce", hydroForce_);
    extra.add("hydroTorque", hydroTorque_);
    coupling_->writeState(extra);
    List<vector> X(names_.size());
    List<FixedList<scalar, 4>> q(names_.size());
    forAll(X, i)
    {
        X[i] = toFoam(mappedPosition_[i]);
        q[i] = toFoam(mappedOrientation_[i]);
    }
    extra.add("mappedPosition", X);
    extra.add("mappedQuaternion", q);
    IOstream::defaultPrecision(precision);
    input_->writeState(mesh_.time(), dem_, extra);
}


void Foam::immersedBoundary::readLubrication()
{
    const dictionary& dict = dict_();
    if (!dict.found("lubrication"))
    {
        return;
    }
    const dictionary& ld = dict.subDict("lubrication");
    particleInput::checkKeywords(ld, {"cutoff", "minimumGap"});
    const scalar cutoffCells = ld.get<scalar>("cutoff");
    superDEM::LubricationSettings s;
    s.minimumGap = ld.getOrDefault<scalar>("minimumGap", s.minimumGap);
    if (!(cutoffCells > 0 && cutoffCells <= 4))
    {
        FatalIOErrorInFunction(ld)
            << "lubrication: cutoff " << cutoffCells << " outside (0, 4]"
            << " cells" << exit(FatalIOError);
    }
    if (!(s.minimumGap > 0 && s.minimumGap < 0.1))
    {
        FatalIOErrorInFunction(ld)
            << "lubrication: minimumGap " << s.minimumGap << " outside"
            << " (0, 0.1) of the reduced radius" << exit(FatalIOError);
    }
    const superDEM::ParticleState& ps = dem_.system().particles();
    forAll(names_, i)
    {
        if
        (
            ps.mode[i] == superDEM::MotionMode::Free
         && !dem_.system().particleShape(i).isSphere()
        )
        {
            FatalIOErrorInFunction(ld)
                << "lubrication acts on spheres only; particle " << names_[i]
                << " is free and not a sphere" << exit(FatalIOError);
        }
    }
    const scalar h = Foam::cbrt(gMin(mesh_.V().field()));
    s.viscosity = rhoFluid_*ibmForcing::kinematicViscosity(mesh_);
    s.cutoff = cutoffCells*h;
    dem_.setLubrication(s);
    Info<< "immersedBoundary: lubrication of sphere gaps below "
        << s.cutoff << " m (" << cutoffCells << " cells), mu = "
        << s.viscosity << " Pa s, smallest gap " << s.minimumGap << " R*"
        << nl;
}


void Foam::immersedBoundary::checkMovedEntries() const
{
    const dictionary& dict = dict_();
    const string stop
    (
        "the stop is a condition of OpenFOAM's runTimeControl: functions"
        " { stop { type runTimeControl; libs"
        " (\"libutilityFunctionObjects.so\"); conditions { c { type "
    );
    const std::pair<word, string> moved[] =
    {
        {"steadyState", stop + "steadyDrag; tolerance; window; } } } }"},
        {"stopAtRest", stop + "particlesAtRest; speed; window; } } } }"},
        {
            "particleSeries",
            "the series are the function object particleLoads: functions"
            " { particles { type particleLoads; particles (names); } }"
        },
        {
            "vtkSegments",
            "the VTK frames are the function object particleShapes:"
            " functions { shapes { type particleShapes; segments 16; } }"
        }
    };
    for (const auto& entry : moved)
    {
        if (dict.found(entry.first))
        {
            FatalIOErrorInFunction(dict)
                << entry.first << ": " << entry.second.c_str()
                << " in system/controlDict" << exit(FatalIOError);
        }
    }
}


void Foam::immersedBoundary::logLoads() const
{
    for (label i = 0; i < min(names_.size(), label(3)); ++i)
    {
        Info<< "immersedBoundary: " << names_[i] << " F = " << hydroForce_[i]
            << " Cd = " << dragCoefficient(i) << endl;
    }
}


// ************************************************************************* //
