/*---------------------------------------------------------------------------*\
  superIbmFoam: particle-resolved DNS of superquadric particles
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later (as OpenFOAM).
\*---------------------------------------------------------------------------*/

#include "particlesAtRest.H"
#include "immersedBoundary.H"
#include "particleInput.H"
#include "addToRunTimeSelectionTable.H"
#include "Time.H"
#include "Pstream.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{
namespace runTimeControls
{
    defineTypeNameAndDebug(particlesAtRest, 0);
    addToRunTimeSelectionTable(runTimeCondition, particlesAtRest, dictionary);
}
}
}


// * * * * * * * * * * * * * * Static Member Functions * * * * * * * * * * * //

Foam::scalar Foam::functionObjects::runTimeControls::particlesAtRest::
largestSpeed(const superDEM::ParticleSystem& system)
{
    const superDEM::ParticleState& ps = system.particles();
    scalar v = 0;
    for (std::size_t i = 0; i < ps.size(); ++i)
    {
        if (ps.mode[i] != superDEM::MotionMode::Free)
        {
            continue;
        }
        const scalar R = system.particleShape(i).boundingRadius();
        v = max(v, scalar(ps.velocity[i].norm()));
        v = max(v, scalar(ps.omega[i].norm()*R));
    }
    // The particles are replicated on every rank; the reduction makes the
    // decision one even if their bits ever differed
    return returnReduce(v, maxOp<scalar>());
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::functionObjects::runTimeControls::particlesAtRest::particlesAtRest
(
    const word& name,
    const objectRegistry& obr,
    const dictionary& dict,
    stateFunctionObject& state
)
:
    runTimeCondition(name, obr, dict, state),
    ibm_(immersedBoundary::lookup(obr, dict)),
    speed_(0),
    window_(0),
    movingAt_(obr.time().value())
{
    particleInput::checkKeywords
    (
        dict, {"type", "groupID", "log", "active", "speed", "window"}
    );
    speed_ = dict.get<scalar>("speed");
    window_ = dict.get<scalar>("window");
    if (!(speed_ > 0))
    {
        FatalIOErrorInFunction(dict)
            << "particlesAtRest: speed " << speed_ << " must be positive [m/s]"
            << exit(FatalIOError);
    }
    if (!(window_ > 0))
    {
        FatalIOErrorInFunction(dict)
            << "particlesAtRest: window " << window_ << " must be positive [s]"
            << exit(FatalIOError);
    }
    if (!ibm_.anyFree())
    {
        FatalIOErrorInFunction(dict)
            << "particlesAtRest needs a free particle (motion free)"
            << exit(FatalIOError);
    }
    Info<< "particlesAtRest: end once every free particle has been slower than "
        << speed_ << " m/s (|u| and |omega| R) for " << window_ << " s" << nl;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::functionObjects::runTimeControls::particlesAtRest::apply()
{
    if (!active_)
    {
        return true;
    }
    const scalar t = obr_.time().value();
    const scalar v = largestSpeed(ibm_.particles());
    if (v >= speed_)
    {
        movingAt_ = t;
        return false;
    }
    // Times are sums of steps: a window of whole steps may fall short of
    // window by rounding
    if (t - movingAt_ < window_*(1 - 1e-9))
    {
        return false;
    }
    Info<< "particlesAtRest: every free particle slower than " << speed_
        << " m/s since t = " << movingAt_ << " s (fastest now " << v
        << " m/s): at rest for " << t - movingAt_ << " s, writing t = " << t
        << " and ending the run" << endl;
    return true;
}


void Foam::functionObjects::runTimeControls::particlesAtRest::write()
{}


// ************************************************************************* //
