/*---------------------------------------------------------------------------*\
  superIbmFoam: particle-resolved DNS of superquadric particles
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later (as OpenFOAM).
\*---------------------------------------------------------------------------*/

#include "particleCoupling.H"
#include "eigenConversion.H"
#include "Time.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::particleCoupling::read(const dictionary& dict)
{
    virtualMass_ = dict.getOrDefault<scalar>("virtualMass", virtualMass_);
    virtualInertia_ =
        dict.getOrDefault<scalar>("virtualInertia", virtualInertia_);
    maxParticleCo_ = dict.getOrDefault<scalar>("maxParticleCo", maxParticleCo_);
    maxSubSteps_ = dict.getOrDefault<label>("maxSubSteps", maxSubSteps_);
    impactSpeed_ = dict.getOrDefault<scalar>("impactSpeed", impactSpeed_);
    maxResponseCo_ = dict.getOrDefault<scalar>("maxResponseCo", maxResponseCo_);
    if (!(maxResponseCo_ > 0 && maxResponseCo_ < 2))
    {
        FatalIOErrorInFunction(dict)
            << "maxResponseCo " << maxResponseCo_ << " outside (0, 2): at 2"
            << " and above a load that resists the motion makes it oscillate"
            << " at the fluid step" << exit(FatalIOError);
    }
    if (!(impactSpeed_ > 0))
    {
        FatalIOErrorInFunction(dict)
            << "impactSpeed " << impactSpeed_ << " must be positive [m/s]"
            << exit(FatalIOError);
    }
    if (!(maxParticleCo_ > 0) || maxSubSteps_ < 1)
    {
        FatalIOErrorInFunction(dict)
            << "maxParticleCo " << maxParticleCo_ << " and maxSubSteps "
            << maxSubSteps_ << " must be positive" << exit(FatalIOError);
    }
    if (!(virtualMass_ >= 0 && virtualMass_ <= 4))
    {
        FatalIOErrorInFunction(dict)
            << "virtualMass " << virtualMass_ << " outside [0, 4]"
            << exit(FatalIOError);
    }
    if (!(virtualInertia_ >= 0 && virtualInertia_ <= 10))
    {
        FatalIOErrorInFunction(dict)
            << "virtualInertia " << virtualInertia_ << " outside [0, 10]"
            << exit(FatalIOError);
    }

    const superDEM::ParticleState& ps = dem_.system().particles();
    // A free non-spherical particle lighter than 1.5 rho_f, advanced with
    // the fluid load of the last step, starts to spin and rock without
    // bound at virtualMass 2 (validation/stress.py: a spheroid of aspect
    // ratio 4 at rho_p/rho_f 0.3, 1.01 and 1.1; at 1.5 it comes to rest);
    // virtualMass 4 holds it, and virtualInertia 8 holds a standing
    // cylinder at 1.1 on its end face, which rocks at 4
    const scalar lightRatio = 1.5, lightMass = 4, lightInertia = 8;
    forAll(names_, i)
    {
        const superDEM::Superquadric& s = dem_.system().particleShape(i);
        if (ps.mode[i] != superDEM::MotionMode::Free || s.isSphere())
        {
            continue;
        }
        const scalar ratio = ps.mass[i]/(rhoFluid_*s.volume());
        if
        (
            ratio < lightRatio
         && (virtualMass_ < lightMass || virtualInertia_ < lightInertia)
        )
        {
            FatalIOErrorInFunction(dict)
                << "particle " << names_[i] << " is free, not a sphere and"
                << " at rho_p/rho_f " << ratio << ", below " << lightRatio
                << ": with virtualMass " << virtualMass_ << " and"
                << " virtualInertia " << virtualInertia_ << " its motion,"
                << " advanced with the fluid load of the last step, grows"
                << " without bound. Set virtualMass " << lightMass
                << " and virtualInertia " << lightInertia
                << "; in constant/particleProperties (or make the particle"
                << " heavier)" << exit(FatalIOError);
        }
    }
}


superDEM::TimeStepReport Foam::particleCoupling::demTimeScales
(
    label& fastest
) const
{
    // The contact time scale at the fastest particle speed, at least
    // impactSpeed, so that a resting bed still resolves its contacts
    const superDEM::ParticleState& ps = dem_.system().particles();
    fastest = -1;
    scalar vMax = impactSpeed_;
    forAll(names_, i)
    {
        const scalar v = ps.velocity[i].norm();
        if (!std::isfinite(v))
        {
            FatalErrorInFunction
                << "particle " << names_[i] << " at time "
                << mesh_.time().timeName() << " has velocity "
                << toFoam(ps.velocity[i]) << ": its state is wrong"
                << exit(FatalError);
        }
        if (v > vMax)
        {
            vMax = v;
            fastest = i;
        }
    }
    return input_.timeScales(dem_, vMax);
}


Foam::scalar Foam::particleCoupling::virtualShare
(
    const scalar coefficient,
    const label i
) const
{
    const scalar V = dem_.system().particleShape(i).volume();
    return coefficient*rhoFluid_*V/dem_.system().particles().mass[i];
}


Foam::scalar Foam::particleCoupling::responseTime
(
    const label i,
    const vector& force,
    const vector& torque
) const
{
    const superDEM::Superquadric& s = dem_.system().particleShape(i);
    // Below this motion the load's change is the solvers' noise
    const scalar visible = 1e-3*s.inscribedRadius();
    const scalar m = dem_.system().particles().mass[i];
    scalar tau = GREAT;

    const vector& du = velocityChange_[i];
    if (mag(du)*lastDeltaT_ > visible)
    {
        const scalar k = -((force - lastForce_[i]) & du)/magSqr(du);
        const scalar mEff = (1 + virtualShare(virtualMass_, i))*m;
        if (k > 0)
        {
            tau = min(tau, mEff/k);
        }
    }
    const vector& dw = omegaChange_[i];
    if (mag(dw)*s.boundingRadius()*lastDeltaT_ > visible)
    {
        const scalar k = -((torque - lastTorque_[i]) & dw)/magSqr(dw);
        const Eigen::Vector3d n(toEigen(vector(dw/mag(dw))));
        const scalar In = n.dot(dem_.system().worldInertia(i)*n);
        const scalar IEff = (1 + virtualShare(virtualInertia_, i))*In;
        if (k > 0)
        {
            tau = min(tau, IEff/k);
        }
    }
    return tau;
}


void Foam::particleCoupling::measureResponse
(
    const UList<vector>& hydroForce,
    const UList<vector>& hydroTorque
)
{
    const superDEM::ParticleState& ps = dem_.system().particles();
    forAll(names_, i)
    {
        if (ps.mode[i] != superDEM::MotionMode::Free)
        {
            continue;
        }
        const scalar tau = responseTime(i, hydroForce[i], hydroTorque[i]);
        const scalar held = responseLimit_[i];
        const scalar relaxed = held < GREAT ? 1.01*held : GREAT;
        // A single step longer than the response time is the jolt of a
        // contact starting or ending; two in a row limit the step
        tooLong_[i] = tau < lastDeltaT_ ? tooLong_[i] + 1 : 0;
        if (tooLong_[i] < 2)
        {
            responseLimit_[i] = relaxed;
            cutGain_[i] = 0;
            continue;
        }
        // A damping load's k does not depend on the step, so a cut lowers
        // the step's gain deltaT/tau by the cut; a load that answers the
        // velocity change over the step (the inertia of the forced fluid)
        // scales as 1/deltaT and keeps its gain, and a shorter step does
        // not cure it (the virtual mass does): hold the limit then
        const scalar gain = lastDeltaT_/tau;
        if (cutGain_[i] > 0 && gain > 0.5*cutGain_[i])
        {
            responseLimit_[i] = held;
        }
        else
        {
            // Cutting the step by 4 at most at once
            responseLimit_[i] =
                min(relaxed, max(tau, 0.25*lastDeltaT_/maxResponseCo_));
            cutGain_[i] = gain;
        }
    }
    lastForce_ = hydroForce;
    lastTorque_ = hydroTorque;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::particleCoupling::particleCoupling
(
    const dictionary& dict,
    const fvMesh& mesh,
    const wordList& names,
    superDEM::DemSolver& dem,
    const particleInput& input,
    const scalar rhoFluid
)
:
    mesh_(mesh),
    names_(names),
    dem_(dem),
    input_(input),
    rhoFluid_(rhoFluid),
    virtualMass_(2),
    virtualInertia_(4),
    maxParticleCo_(0.5),
    maxSubSteps_(1000),
    impactSpeed_(0.1),
    maxResponseCo_(1),
    anyMoving_(false),
    anyFree_(false),
    lastAcceleration_(names.size(), Zero),
    lastAngularAcceleration_(names.size(), Zero),
    subSteps_(0),
    velocityChange_(names.size(), Zero),
    omegaChange_(names.size(), Zero),
    lastDeltaT_(0),
    lastForce_(names.size(), Zero),
    lastTorque_(names.size(), Zero),
    responseLimit_(names.size(), GREAT),
    tooLong_(names.size(), 0),
    cutGain_(names.size(), 0)
{
    const superDEM::ParticleState& ps = dem_.system().particles();
    forAll(names_, i)
    {
        anyMoving_ = anyMoving_ || ps.mode[i] != superDEM::MotionMode::Fixed;
        anyFree_ = anyFree_ || ps.mode[i] == superDEM::MotionMode::Free;
    }
    read(dict);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::particleCoupling::demTimeStep() const
{
    label fastest = -1;
    return demTimeScales(fastest).recommended;
}


bool Foam::particleCoupling::adjustableTimeStep() const
{
    return mesh_.time().controlDict().getOrDefault<Switch>
    (
        "adjustTimeStep", false
    );
}


Foam::label Foam::particleCoupling::subStepCount
(
    const scalar deltaT,
    const bedMonitor* bed
) const
{
    label fastest = -1;
    const superDEM::TimeStepReport r(demTimeScales(fastest));
    const bool adjustable = adjustableTimeStep();
    const scalar limit =
        min((adjustable ? 2 : 1)*scalar(maxSubSteps_), scalar(labelMax));

    // Compared before dividing: a runaway speed or a small, stiff particle
    // asks for more sub-steps than a label holds
    if (deltaT <= limit*r.recommended)
    {
        // A contact at this speed would overlap by more than the bed
        // monitor accepts: the Hertz law does not hold there, and a contact
        // that starts and ends within one fluid step escapes the monitor,
        // which sees the overlap of the step's last sub-step (such impacts
        // threw particles apart faster than they met). The peak is that of
        // a dry head-on impact at the fastest speed (DemSolver::timeStep),
        // for every particle.
        if (bed && r.relativeOverlap > bed->maxOverlap())
        {
            const scalar speed = fastest < 0 ? impactSpeed_
              : scalar(dem_.system().particles().velocity[fastest].norm());
            FatalErrorInFunction
                << "at time " << mesh_.time().timeName() << " a Hertz impact at "
                << speed << " m/s ("
                << (fastest < 0 ? "impactSpeed" : "the speed of particle ")
                << (fastest < 0 ? word::null : names_[fastest])
                << ") would overlap by " << r.relativeOverlap << " of the"
                << " smallest half-length, more than bedMonitor maxOverlap "
                << bed->maxOverlap() << ": the particles are too soft for that"
                << " speed. Raise the material's youngsModulus (the overlap"
                << " scales as E^-0.4) or lower the speed"
                << exit(FatalError);
        }
        return max(label(1), label(std::ceil(deltaT/r.recommended)));
    }
    const scalar speed = fastest < 0 ? impactSpeed_
      : scalar(dem_.system().particles().velocity[fastest].norm());
    FatalErrorInFunction
        << "the fluid step " << deltaT << " s at time "
        << mesh_.time().timeName() << " needs more than " << limit
        << " DEM sub-steps of " << r.recommended << " s (maxSubSteps "
        << maxSubSteps_ << (adjustable ? ", twice that with adjustTimeStep" : "")
        << "). The DEM step is set by particle " << names_[r.particle]
        << ": Rayleigh time " << r.rayleigh << " s, Hertz contact time "
        << r.hertz << " s at " << speed << " m/s ("
        << (fastest < 0 ? "impactSpeed" : "the speed of particle ")
        << (fastest < 0 ? word::null : names_[fastest])
        << "). Check the particles' speed, size and material, or use"
        << " adjustTimeStep, a smaller deltaT or a larger maxSubSteps"
        << exit(FatalError);
    return 0;
}


void Foam::particleCoupling::move
(
    const scalar deltaT,
    const UList<vector>& hydroForce,
    const UList<vector>& hydroTorque,
    const bedMonitor* bed
)
{
    measureResponse(hydroForce, hydroTorque);

    const superDEM::ParticleState& ps = dem_.system().particles();
    const label n = names_.size();
    List<Eigen::Vector3d> u0(n), w0(n), aFluid(n), alphaFluid(n);
    forAll(names_, i)
    {
        Eigen::Vector3d F(toEigen(hydroForce[i]));
        Eigen::Vector3d T(toEigen(hydroTorque[i]));
        if (ps.mode[i] == superDEM::MotionMode::Free)
        {
            const Eigen::Matrix3d I(dem_.system().worldInertia(i));
            const scalar m = ps.mass[i];
            const Eigen::Vector3d G(dem_.netWeight(i));
            // The DEM advances m du/dt = F' + G (+ contacts); choose F' so
            // that without contacts (1 + c) m du/dt = F + c m a_old + G,
            // and the torque alike
            const scalar c = virtualShare(virtualMass_, i);
            F = (F + c*m*toEigen(lastAcceleration_[i]) - c*G)/(1 + c);
            const scalar ci = virtualShare(virtualInertia_, i);
            T = (T + ci*I*toEigen(lastAngularAcceleration_[i]))/(1 + ci);
            // The acceleration without contacts: the virtual-mass term must
            // not carry a contact's deceleration into the next step, where
            // it would act as a force with no contact to balance it
            aFluid[i] = (F + G)/m;
            alphaFluid[i] = I.inverse()*T;
        }
        dem_.setExternalForceTorque(i, F, T);
        u0[i] = ps.velocity[i];
        w0[i] = ps.omega[i];
    }

    const label nSub = anyFree_ ? subStepCount(deltaT, bed) : 1;
    dem_.advance(deltaT/nSub, nSub);

    forAll(names_, i)
    {
        const bool free = ps.mode[i] == superDEM::MotionMode::Free;
        lastAcceleration_[i] = toFoam
        (
            free ? aFluid[i] : Eigen::Vector3d((ps.velocity[i] - u0[i])/deltaT)
        );
        lastAngularAcceleration_[i] = toFoam
        (
            free ? alphaFluid[i] : Eigen::Vector3d((ps.omega[i] - w0[i])/deltaT)
        );
        velocityChange_[i] = toFoam(Eigen::Vector3d(ps.velocity[i] - u0[i]));
        omegaChange_[i] = toFoam(Eigen::Vector3d(ps.omega[i] - w0[i]));
    }
    lastDeltaT_ = deltaT;
    subSteps_ = nSub;

    if (anyFree_ && (mesh_.time().timeIndex() % 100 == 1 || nSub > maxSubSteps_))
    {
        Info<< "immersedBoundary: " << nSub << " DEM sub-steps of "
            << deltaT/nSub << " s" << endl;
    }
}


Foam::scalar Foam::particleCoupling::maxDeltaT
(
    const particleCoverage& coverage
) const
{
    if (!anyMoving_)
    {
        return GREAT;
    }

    const superDEM::ParticleState& ps = dem_.system().particles();
    const scalarField& V = mesh_.V();
    scalar dt = GREAT, fastestSpeed = 0;
    label fastest = -1;
    forAll(names_, i)
    {
        if (ps.mode[i] == superDEM::MotionMode::Fixed)
        {
            continue;
        }
        // Smallest cell the particle covers (this processor)
        scalar h = GREAT;
        for (const label c : coverage.cells(i))
        {
            h = min(h, Foam::cbrt(V[c]));
        }
        const scalar speed =
            ps.velocity[i].norm()
          + ps.omega[i].norm()*dem_.system().particleShape(i).boundingRadius();
        if (speed > fastestSpeed)
        {
            fastestSpeed = speed;
            fastest = i;
        }
        if (speed > VSMALL && h < GREAT)
        {
            dt = min(dt, maxParticleCo_*h/speed);
        }
    }
    if (anyFree_)
    {
        dt = min(dt, maxSubSteps_*demTimeStep());
        dt = min(dt, maxResponseCo_*min(responseLimit_));
    }
    reduce(dt, minOp<scalar>());

    // A runaway speed (a state written by hand, a blown-up particle) would
    // otherwise shrink the step until the run crawls without end
    const Time& runTime = mesh_.time();
    const scalar stepBudget = 1e9;
    const scalar remaining = runTime.endTime().value() - runTime.value();
    if (remaining > stepBudget*dt)
    {
        FatalErrorInFunction
            << "at time " << runTime.timeName() << " the particles limit the"
            << " step to " << dt << " s: reaching endTime would take more"
            << " than " << stepBudget << " steps. The fastest particle is "
            << (fastest < 0 ? word("none") : names_[fastest]) << " at "
            << fastestSpeed << " m/s. Check the particles' speeds (e.g. in"
            << " the restart state), maxParticleCo and maxSubSteps"
            << exit(FatalError);
    }
    return dt;
}


void Foam::particleCoupling::writeState(dictionary& state) const
{
    state.add("acceleration", lastAcceleration_);
    state.add("angularAcceleration", lastAngularAcceleration_);
    state.add("velocityChange", velocityChange_);
    state.add("omegaChange", omegaChange_);
    state.add("responseDeltaT", lastDeltaT_);
    state.add("responseLimit", responseLimit_);
    state.add("responseTooLong", tooLong_);
    state.add("responseCutGain", cutGain_);
}


void Foam::particleCoupling::readState(const dictionary& state)
{
    // The loads of the last step are the immersed boundary's entries
    const label n = names_.size();
    const List<vector> none(n, Zero);
    lastAcceleration_ = state.getOrDefault<List<vector>>("acceleration", none);
    lastAngularAcceleration_ =
        state.getOrDefault<List<vector>>("angularAcceleration", none);
    lastForce_ = state.getOrDefault<List<vector>>("hydroForce", none);
    lastTorque_ = state.getOrDefault<List<vector>>("hydroTorque", none);
    velocityChange_ = state.getOrDefault<List<vector>>("velocityChange", none);
    omegaChange_ = state.getOrDefault<List<vector>>("omegaChange", none);
    lastDeltaT_ = state.getOrDefault<scalar>("responseDeltaT", 0);
    responseLimit_ =
        state.getOrDefault<scalarField>("responseLimit", scalarField(n, GREAT));
    tooLong_ =
        state.getOrDefault<labelList>("responseTooLong", labelList(n, 0));
    cutGain_ =
        state.getOrDefault<scalarField>("responseCutGain", scalarField(n, 0));
}


// ************************************************************************* //
