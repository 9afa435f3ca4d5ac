/*---------------------------------------------------------------------------*\
  superIbmFoam: particle-resolved DNS of superquadric particles
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later (as OpenFOAM).
\*---------------------------------------------------------------------------*/

#include "particleInput.H"
#include "particleEntries.H"
#include "noFpeTrap.H"
#include "eigenConversion.H"
#include "IFstream.H"
#include "fileOperation.H"

#include <cmath>

using namespace Foam::particleEntries;

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

namespace
{

//- The IOobject of <timeName>/uniform/particleState
Foam::IOobject stateObject(const Foam::Time& runTime)
{
    return Foam::IOobject
    (
        "particleState",
        runTime.timeName(),
        "uniform",
        runTime,
        Foam::IOobject::MUST_READ,
        Foam::IOobject::NO_WRITE,
        false
    );
}

} // End anonymous namespace


bool Foam::particleInput::stateExists(const Time& runTime)
{
    return !checkedDictionaryFile(stateObject(runTime)).empty();
}


Foam::autoPtr<Foam::IOdictionary> Foam::particleInput::readState
(
    const Time& runTime,
    superDEM::DemSolver& dem
) const
{
    IOobject io(stateObject(runTime));

    // Time 0 is the initial time: without a state the particles start as
    // the dictionary describes them. Any other start time is a restart,
    // which must not silently begin again from the dictionary
    const fileName file(checkedDictionaryFile(io));
    if (file.empty())
    {
        if (runTime.value() == 0)
        {
            return autoPtr<IOdictionary>();
        }
        FatalIOError
        (
            FUNCTION_NAME, __FILE__, __LINE__, io.objectPath()
        )   << "no particle state " << io.objectPath() << " to restart from at"
            << " time " << runTime.timeName() << nl
            << "    (only a run starting at time 0 may start from "
            << "constant/particleProperties alone)" << exit(FatalIOError);
    }

    autoPtr<IOdictionary> statePtr;
    {
        const noFpeTrap noTrap;
        statePtr.reset(new IOdictionary(io));
    }
    const IOdictionary& state = statePtr();

    const wordList names(state.get<wordList>("names"));
    if (names != names_)
    {
        FatalIOErrorInFunction(state)
            << "the " << names.size() << " particles of " << io.objectPath()
            << " are not the " << names_.size()
            << " particles of constant/particleProperties" << exit(FatalIOError);
    }
    superDEM::ParticleState& ps = dem.system().particles();
    const label n = names_.size();
    const List<vector> x(state.get<List<vector>>("position"));
    const List<vector> v(state.get<List<vector>>("velocity"));
    const List<vector> w(state.get<List<vector>>("angularVelocity"));
    const List<FixedList<scalar, 4>> q
    (
        state.get<List<FixedList<scalar, 4>>>("quaternion")
    );
    const List<vector> F(state.get<List<vector>>("contactForce"));
    const List<vector> T(state.get<List<vector>>("contactTorque"));
    if (x.size() != n || v.size() != n || w.size() != n || q.size() != n
     || F.size() != n || T.size() != n)
    {
        FatalIOErrorInFunction(state)
            << "lists of " << io.objectPath() << " need " << n << " entries"
            << exit(FatalIOError);
    }
    checkFinite(state, "position", x);
    checkFinite(state, "velocity", v);
    checkFinite(state, "angularVelocity", w);
    checkFinite(state, "quaternion", q);
    checkFinite(state, "contactForce", F);
    checkFinite(state, "contactTorque", T);
    forAll(q, i)
    {
        // Written unit to 17 digits; anything else was not written by a run
        const scalar norm =
            std::sqrt(sqr(q[i][0]) + sqr(q[i][1]) + sqr(q[i][2]) + sqr(q[i][3]));
        if (!(mag(norm - 1) < 1e-6))
        {
            FatalIOErrorInFunction(state)
                << "quaternion " << q[i] << " of particle " << names_[i]
                << " in " << io.objectPath() << " is not a unit quaternion"
                << " (norm " << norm << ")" << exit(FatalIOError);
        }
    }
    for (label i = 0; i < n; ++i)
    {
        ps.position[i] = toEigen(x[i]);
        ps.velocity[i] = toEigen(v[i]);
        ps.omega[i] = toEigen(w[i]);
        ps.orientation[i] = toEigen(q[i]);
        ps.force[i] = toEigen(F[i]);
        ps.torque[i] = toEigen(T[i]);
    }

    const dictionary& c = state.subDict("contacts");
    const List<FixedList<label, 3>> pairs(c.get<List<FixedList<label, 3>>>("pairs"));
    const List<vector> spring(c.get<List<vector>>("spring"));
    const List<vector> normal(c.get<List<vector>>("normal"));
    if (spring.size() != pairs.size() || normal.size() != pairs.size())
    {
        FatalIOErrorInFunction(c)
            << "contacts: pairs, spring and normal differ in length"
            << exit(FatalIOError);
    }
    checkFinite(c, "spring", spring);
    checkFinite(c, "normal", normal);
    std::vector<superDEM::ContactHistoryEntry> history(pairs.size());
    forAll(pairs, k)
    {
        superDEM::ContactHistoryEntry& e = history[k];
        e.first = pairs[k][0];
        e.second = pairs[k][1];
        e.wall = (pairs[k][2] & 1) != 0;
        e.touching = (pairs[k][2] & 2) != 0;
        e.spring = toEigen(spring[k]);
        e.normal = toEigen(normal[k]);
    }
    try
    {
        dem.restoreContacts(history);
    }
    catch (const std::exception& err)
    {
        FatalIOErrorInFunction(c)
            << err.what() << exit(FatalIOError);
    }
    dem.setTime(runTime.value());

    Info<< "particleInput: state of " << n << " particles and "
        << label(history.size()) << " contacts read from "
        << io.objectPath() << endl;
    return statePtr;
}


void Foam::particleInput::writeState
(
    const Time& runTime,
    const superDEM::DemSolver& dem,
    const dictionary& extra
) const
{
    IOdictionary state
    (
        IOobject
        (
            "particleState",
            runTime.timeName(),
            "uniform",
            runTime,
            IOobject::NO_READ,
            IOobject::NO_WRITE,
            false
        )
    );

    // Full precision: a restart continues bit for bit. Entries are turned
    // into tokens when added, so the precision is raised before that
    const unsigned int precision = IOstream::defaultPrecision(17);

    const superDEM::ParticleState& ps = dem.system().particles();
    const label n = names_.size();
    List<vector> x(n), v(n), w(n), F(n), T(n);
    List<FixedList<scalar, 4>> q(n);
    for (label i = 0; i < n; ++i)
    {
        x[i] = toFoam(ps.position[i]);
        v[i] = toFoam(ps.velocity[i]);
        w[i] = toFoam(ps.omega[i]);
        F[i] = toFoam(ps.force[i]);
        T[i] = toFoam(ps.torque[i]);
        q[i] = toFoam(ps.orientation[i]);
    }
    state.add("names", names_);
    state.add("position", x);
    state.add("velocity", v);
    state.add("angularVelocity", w);
    state.add("quaternion", q);
    state.add("contactForce", F);
    state.add("contactTorque", T);

    const std::vector<superDEM::ContactHistoryEntry> history(dem.contactHistory());
    List<FixedList<label, 3>> pairs(history.size());
    List<vector> spring(history.size()), normal(history.size());
    forAll(pairs, k)
    {
        const superDEM::ContactHistoryEntry& e = history[k];
        pairs[k] = FixedList<label, 3>
        ({
            label(e.first), label(e.second),
            label((e.wall ? 1 : 0) + (e.touching ? 2 : 0))
        });
        spring[k] = toFoam(e.spring);
        normal[k] = toFoam(e.normal);
    }
    dictionary c;
    c.add("pairs", pairs);   // first, second, flags (1: wall, 2: touching)
    c.add("spring", spring);
    c.add("normal", normal);
    state.add("contacts", c);

    state.merge(extra);

    state.regIOobject::writeObject
    (
        IOstream::ASCII, IOstream::currentVersion, IOstream::UNCOMPRESSED, true
    );
    IOstream::defaultPrecision(precision);
}


// ************************************************************************* //
