/*---------------------------------------------------------------------------*\
  superIbmFoam: particle-resolved DNS of superquadric particles
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later (as OpenFOAM).
\*---------------------------------------------------------------------------*/
// immersedBoundary (immersedBoundary.H): the particles' side of the
// coupling, i.e. the DEM time scales and sub-steps, the free-particle update
// and the particles' limit on the fluid step

#include "immersedBoundary.H"
#include "syncTools.H"
#include "eigenConversion.H"
#include "fvc.H"
#include "unitConversion.H"
#include "Time.H"
#include "wallPolyPatch.H"


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

superDEM::TimeStepReport Foam::immersedBoundary::demTimeScales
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
    return input_->timeScales(dem_, vMax);
}


Foam::scalar Foam::immersedBoundary::demTimeStep() const
{
    label fastest = -1;
    return demTimeScales(fastest).recommended;
}


bool Foam::immersedBoundary::adjustableTimeStep() const
{
    return mesh_.time().controlDict().getOrDefault<Switch>
    (
        "adjustTimeStep", false
    );
}


Foam::label Foam::immersedBoundary::subStepCount(const scalar deltaT) const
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
        if (bed_.valid() && r.relativeOverlap > bed_->maxOverlap())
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
                << bed_->maxOverlap() << ": the particles are too soft for that"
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


void Foam::immersedBoundary::moveParticles(const scalar deltaT)
{
    const superDEM::ParticleState& ps = dem_.system().particles();
    const label n = names_.size();
    List<Eigen::Vector3d> u0(n), w0(n), aFluid(n), alphaFluid(n);
    forAll(names_, i)
    {
        Eigen::Vector3d F(toEigen(hydroForce_[i]));
        Eigen::Vector3d T(toEigen(hydroTorque_[i]));
        if (ps.mode[i] == superDEM::MotionMode::Free)
        {
            const Eigen::Matrix3d I(dem_.system().worldInertia(i));
            const scalar m = ps.mass[i];
            const scalar V = dem_.system().particleShape(i).volume();
            const Eigen::Vector3d G(dem_.netWeight(i));
            // The DEM advances m du/dt = F' + G (+ contacts); choose F' so
            // that without contacts (1 + c) m du/dt = F + c m a_old + G,
            // and the torque alike
            const scalar c = virtualMass_*rhoFluid_*V/m;
            F = (F + c*m*toEigen(lastAcceleration_[i]) - c*G)/(1 + c);
            const scalar ci = virtualInertia_*rhoFluid_*V/m;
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

    const label nSub = anyFree_ ? subStepCount(deltaT) : 1;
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
    }
    demSubSteps_ = nSub;

    if (anyFree_ && (mesh_.time().timeIndex() % 100 == 1 || nSub > maxSubSteps_))
    {
        Info<< "immersedBoundary: " << nSub << " DEM sub-steps of "
            << deltaT/nSub << " s" << endl;
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::immersedBoundary::maxDeltaT() const
{
    if (!active() || !anyMoving_)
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
        for (const label c : coverage_->cells(i))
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


// ************************************************************************* //
