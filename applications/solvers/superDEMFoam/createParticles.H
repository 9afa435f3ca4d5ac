// The particles of constant/particleProperties (the file superIbmFoam
// reads; its fluid entries are accepted and ignored) and the DEM step

Foam::IOdictionary particleProperties
(
    Foam::IOobject
    (
        "particleProperties",
        runTime.constant(),
        runTime,
        Foam::IOobject::MUST_READ,
        Foam::IOobject::NO_WRITE
    )
);

superDEM::DemSolver dem;
const Foam::particleInput input
(
    particleProperties,
    dem.system(),
    {"rhoFluid", "coefficients", "volumeFraction", "maxFractionGap"}
);
const Foam::label nParticles = input.names().size();
if (nParticles == 0)
{
    FatalIOErrorInFunction(particleProperties)
        << "no particles: give particles or insertion" << Foam::exit(Foam::FatalIOError);
}
dem.setGravity(Foam::toEigen(input.gravity()));

const bool restarted = input.readState(runTime, dem).valid();
if (!restarted)
{
    dem.setTime(runTime.value());
}

// Run control (controlDict)
const Foam::dictionary& control = runTime.controlDict();
const Foam::scalar impactSpeed = control.getOrDefault<Foam::scalar>("impactSpeed", 1);
const Foam::label progressInterval = control.getOrDefault<Foam::label>("progressInterval", 1000);
const Foam::scalar settledEnergy = control.getOrDefault<Foam::scalar>("settledKineticEnergy", 0);
const Foam::scalar settledAfter = control.getOrDefault<Foam::scalar>("settledAfter", 0);
const Foam::label vtkSegments = control.getOrDefault<Foam::label>("vtkSegments", 16);
if (!(impactSpeed > 0) || progressInterval < 1 || !(settledEnergy >= 0)
 || (vtkSegments != 0 && vtkSegments < 4))
{
    FatalIOErrorInFunction(control)
        << "impactSpeed > 0, progressInterval >= 1, settledKineticEnergy >= 0"
        << " and vtkSegments 0 (no VTK) or >= 4 required"
        << Foam::exit(Foam::FatalIOError);
}

const superDEM::TimeStepReport timeScales = dem.timeStep(impactSpeed);
Foam::Info<< "superDEMFoam: " << nParticles << " particles, "
    << label(dem.system().walls().size()) << " wall planes" << Foam::nl
    << "    Rayleigh time " << timeScales.rayleigh << " s, Hertz contact time "
    << timeScales.hertz << " s at " << impactSpeed << " m/s (peak overlap "
    << timeScales.relativeOverlap << " of the smallest half-length)" << Foam::nl
    << "    recommended step " << timeScales.recommended << " s" << Foam::endl;
if (autoDeltaT)
{
    // With writeControl runTime: a whole number of steps per write interval
    Foam::scalar dt = timeScales.recommended;
    const Foam::word writeControl(control.getOrDefault<Foam::word>("writeControl", "timeStep"));
    if (writeControl == "runTime" || writeControl == "adjustableRunTime")
    {
        const Foam::scalar interval = control.get<Foam::scalar>("writeInterval");
        dt = interval/std::ceil(interval/dt*(1 - 1e-12));
    }
    runTime.setDeltaT(dt, false);
    Foam::Info<< "    deltaT auto: " << runTime.deltaTValue() << " s" << Foam::endl;
}
else if (runTime.deltaTValue() > timeScales.recommended)
{
    Foam::Warning
        << "deltaT " << runTime.deltaTValue() << " s exceeds the recommended "
        << timeScales.recommended << " s" << Foam::endl;
}

// Total mass of the free particles (kinetic energy per mass)
Foam::scalar freeMass = 0;
{
    const superDEM::ParticleState& p = dem.system().particles();
    for (Foam::label i = 0; i < nParticles; ++i)
    {
        if (p.mode[i] == superDEM::MotionMode::Free) freeMass += p.mass[i];
    }
}
Foam::Info<< "    free particle mass " << freeMass << " kg" << Foam::nl << Foam::endl;
