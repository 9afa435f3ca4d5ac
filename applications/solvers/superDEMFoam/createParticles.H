// The particles of constant/particleProperties (the file superIbmFoam
// reads; its fluid entries are accepted and ignored) and the DEM step

Foam::IOobject particlePropertiesIO
(
    "particleProperties",
    runTime.constant(),
    runTime,
    Foam::IOobject::MUST_READ,
    Foam::IOobject::NO_WRITE
);
if (!Foam::particleInput::headerCheck(particlePropertiesIO))
{
    FatalErrorInFunction
        << "no " << particlePropertiesIO.objectPath()
        << ": superDEMFoam needs the particles" << Foam::exit(Foam::FatalError);
}
// (without the floating-point trap: with FOAM_SIGFPE a number beyond the
// double range would trap in the reader instead of a parse error that
// names the file and line)
const bool trapFpe = Foam::sigFpe::active();
Foam::sigFpe::unset();
Foam::IOdictionary particleProperties(particlePropertiesIO);
if (trapFpe)
{
    Foam::sigFpe::set();
}

superDEM::DemSolver dem;
const Foam::particleInput input
(
    particleProperties,
    dem.system(),
    Foam::particleInput::ibmKeywords(),
    Foam::particleInput::stateExists(runTime)
);
const Foam::label nParticles = input.names().size();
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
const Foam::scalar maxOverlap = control.getOrDefault<Foam::scalar>("maxOverlap", 0.5);
if (!(impactSpeed > 0) || progressInterval < 1 || !(settledEnergy >= 0)
 || (vtkSegments != 0 && vtkSegments < 4) || !(maxOverlap > 0 && maxOverlap <= 1))
{
    FatalIOErrorInFunction(control)
        << "impactSpeed > 0, progressInterval >= 1, settledKineticEnergy >= 0,"
        << " vtkSegments 0 (no VTK) or >= 4 and maxOverlap in (0, 1] required"
        << Foam::exit(Foam::FatalIOError);
}
// (absent: DemSolver's default, OMP_NUM_THREADS if set, else 1)
const Foam::label demThreads = control.getOrDefault<Foam::label>("demThreads", 0);
if (control.found("demThreads") && demThreads < 1)
{
    FatalIOErrorInFunction(control)
        << "demThreads " << demThreads << " must be >= 1"
        << Foam::exit(Foam::FatalIOError);
}

const Foam::scalar maxDeltaTRatio = 10;
const superDEM::TimeStepReport timeScales = input.timeScales(dem, impactSpeed);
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
else if (runTime.deltaTValue() > maxDeltaTRatio*timeScales.recommended)
{
    // The recommended step resolves a contact in 50 steps or more;
    // beyond ten times it a contact takes fewer than 5, the explicit
    // integration of the Hertz spring overshoots and the overlaps it
    // misses grow until the forces overflow
    FatalIOErrorInFunction(control)
        << "deltaT " << runTime.deltaTValue() << " s is more than "
        << maxDeltaTRatio << " times the recommended step "
        << timeScales.recommended << " s: use deltaT auto or a smaller step"
        << Foam::exit(Foam::FatalIOError);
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

// Smallest half-length per particle: the scale of the step and overlap
// limits (checkStep.H, checkOverlap.H)
Foam::scalarList minHalfLength(nParticles);
for (Foam::label i = 0; i < nParticles; ++i)
{
    const superDEM::Superquadric& s = dem.system().particleShape(i);
    minHalfLength[i] = Foam::min(s.a(), Foam::min(s.b(), s.c()));
}
