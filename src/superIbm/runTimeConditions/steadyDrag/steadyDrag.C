/*---------------------------------------------------------------------------*\
  superIbmFoam: particle-resolved DNS of superquadric particles
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later (as OpenFOAM).
\*---------------------------------------------------------------------------*/

#include "steadyDrag.H"
#include "immersedBoundary.H"
#include "particleInput.H"
#include "addToRunTimeSelectionTable.H"
#include "Time.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{
namespace runTimeControls
{
    defineTypeNameAndDebug(steadyDrag, 0);
    addToRunTimeSelectionTable(runTimeCondition, steadyDrag, dictionary);
}
}
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::functionObjects::runTimeControls::steadyDrag::forgetBeforeJump
(
    const scalarList& cd
)
{
    if (ibm_.iterationJumps() == jumps_)
    {
        return;
    }
    jumps_ = ibm_.iterationJumps();
    if (historyTime_.empty())
    {
        return;
    }
    // A smaller jump is part of the settling the condition judges
    bool big = false;
    forAll(cd, i)
    {
        const scalar before = historyCd_[i].last();
        big = big || mag(cd[i] - before) > 0.5*tolerance_*max(mag(cd[i]), VSMALL);
    }
    if (big)
    {
        Info<< "    " << name() << ": the steady stop restarts after the jump"
            << endl;
        historyTime_.clear();
        forAll(historyCd_, i)
        {
            historyCd_[i].clear();
        }
    }
}


void Foam::functionObjects::runTimeControls::steadyDrag::sample
(
    const scalar window
)
{
    const scalar t = obr_.time().value();
    scalarList cd(ibm_.nParticles());
    forAll(cd, i)
    {
        cd[i] = ibm_.dragCoefficient(i);
    }
    forgetBeforeJump(cd);

    historyTime_.append(t);
    forAll(cd, i)
    {
        historyCd_[i].append(cd[i]);
    }

    // Keep three windows and one sample at or before their start
    const scalar span = 3*window;
    label drop = 0;
    while (drop + 1 < historyTime_.size() && historyTime_[drop + 1] <= t - span)
    {
        ++drop;
    }
    if (drop > 0)
    {
        const label n = historyTime_.size() - drop;
        for (label k = 0; k < n; ++k)
        {
            historyTime_[k] = historyTime_[k + drop];
            forAll(historyCd_, i)
            {
                historyCd_[i][k] = historyCd_[i][k + drop];
            }
        }
        historyTime_.setSize(n);
        forAll(historyCd_, i)
        {
            historyCd_[i].setSize(n);
        }
    }
}


// * * * * * * * * * * * * * * Static Member Functions * * * * * * * * * * * //

Foam::functionObjects::runTimeControls::steadyDrag::estimate
Foam::functionObjects::runTimeControls::steadyDrag::estimateSteady
(
    const scalarList& time,
    const scalarList& cd,
    const scalar t,
    const scalar window
)
{
    // Sample means over the three windows ending at t (oldest first) and
    // the range of the last one
    scalar sum[3] = {0, 0, 0};
    label count[3] = {0, 0, 0};
    scalar lo = GREAT, hi = -GREAT;
    forAll(time, k)
    {
        const scalar age = t - time[k];
        if (age >= 3*window) continue;
        const label w = 2 - min(label(age/window), label(2));
        sum[w] += cd[k];
        ++count[w];
        if (w == 2)
        {
            lo = min(lo, cd[k]);
            hi = max(hi, cd[k]);
        }
    }
    estimate e;
    e.range = GREAT;
    e.remaining = GREAT;
    if (count[0] == 0 || count[1] == 0 || count[2] < 2)
    {
        return e;
    }
    const scalar m0 = sum[0]/count[0];
    const scalar m1 = sum[1]/count[1];
    const scalar m2 = sum[2]/count[2];
    const scalar scale = max(mag(m2), VSMALL);
    e.range = (hi - lo)/scale;

    // A slowly decaying mode, which a range test alone takes for steady,
    // shows as window means that change with one sign by shrinking steps
    const scalar d1 = m1 - m0;
    const scalar d2 = m2 - m1;
    if (d1*d2 > 0)
    {
        const scalar q = d2/d1;
        e.remaining = mag(d2)*(q < 10.0/11.0 ? q/(1 - q) : 10)/scale;
    }
    else
    {
        e.remaining = max(mag(d1), mag(d2))/scale;
    }
    return e;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::functionObjects::runTimeControls::steadyDrag::steadyDrag
(
    const word& name,
    const objectRegistry& obr,
    const dictionary& dict,
    stateFunctionObject& state
)
:
    runTimeCondition(name, obr, dict, state),
    ibm_(immersedBoundary::lookup(obr, dict)),
    tolerance_(0),
    window_(0),
    historyTime_(),
    historyCd_(ibm_.nParticles()),
    jumps_(ibm_.iterationJumps())
{
    particleInput::checkKeywords
    (
        dict, {"type", "groupID", "log", "active", "tolerance", "window"}
    );
    tolerance_ = dict.get<scalar>("tolerance");
    window_ = dict.get<scalar>("window");
    if (!(tolerance_ > 0 && tolerance_ < 1))
    {
        FatalIOErrorInFunction(dict)
            << "steadyDrag " << name << ": tolerance " << tolerance_
            << " outside (0, 1)" << exit(FatalIOError);
    }
    if (!(window_ > 0))
    {
        FatalIOErrorInFunction(dict)
            << "steadyDrag " << name << ": window " << window_
            << " must be positive (convective times d/Uref)"
            << exit(FatalIOError);
    }
    if (ibm_.anyFree())
    {
        FatalIOErrorInFunction(dict)
            << "steadyDrag " << name << " is for fixed or prescribed"
            << " particles only (use particlesAtRest for free ones)"
            << exit(FatalIOError);
    }
    Info<< "steadyDrag: stop once every C_D varies by less than "
        << tolerance_ << " (relative) over " << window_
        << " convective times and its change still to come, estimated from"
        << " the means of the last three such windows, is as small" << nl;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::functionObjects::runTimeControls::steadyDrag::apply()
{
    if (!active_)
    {
        return true;
    }
    scalar dMax = 0;
    for (label i = 0; i < ibm_.nParticles(); ++i)
    {
        dMax = max(dMax, ibm_.equivalentDiameter(i));
    }
    const scalar window = window_*dMax/ibm_.Uref();
    const scalar t = obr_.time().value();
    sample(window);
    if (historyTime_.first() > t - 3*window)
    {
        return false;
    }

    scalar worstRange = 0;
    scalar worstRemaining = 0;
    forAll(historyCd_, i)
    {
        const estimate e = estimateSteady(historyTime_, historyCd_[i], t, window);
        worstRange = max(worstRange, e.range);
        worstRemaining = max(worstRemaining, e.remaining);
    }
    if (worstRange < tolerance_ && worstRemaining < tolerance_)
    {
        Info<< "steadyDrag: steady at t = " << t << ": C_D varied by "
            << worstRange << " (relative) over the last " << window
            << " s, change still to come estimated " << worstRemaining << endl;
        return true;
    }
    return false;
}


void Foam::functionObjects::runTimeControls::steadyDrag::write()
{}


// ************************************************************************* //
