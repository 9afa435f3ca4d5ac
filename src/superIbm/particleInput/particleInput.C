/*---------------------------------------------------------------------------*\
  superIbmFoam: particle-resolved DNS of superquadric particles
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later (as OpenFOAM).
\*---------------------------------------------------------------------------*/

#include "particleInput.H"
#include "particleEntries.H"
#include "materialLibrary.H"
#include "noFpeTrap.H"
#include "eigenConversion.H"
#include "HashTable.H"
#include "HashSet.H"
#include "IFstream.H"

#include "superDEM/Insertion.H"

#include <cmath>

// The readers of single entries, used throughout the description's reader
using namespace Foam::particleEntries;


// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace Foam
{
namespace
{

//- The particle of an insertion: a template without a position
superDEM::ParticleTemplate readTemplate
(
    const dictionary& p,
    materialLibrary& materials,
    superDEM::ParticleSystem& ps
)
{
    particleInput::checkKeywords
    (
        p,
        {"shape", "diameter", "halfLengths", "epsilon1", "epsilon2",
         "material", "density", "orientation", "quaternion",
         "velocity", "angularVelocity", "motion"}
    );
    superDEM::ParticleTemplate t;
    t.shape = ps.addShape(readShape(p));
    t.material = materials.index(p, p.get<word>("material"), readDensity(p));
    t.orientation = readOrientation(p, true, t.randomOrientation);
    const vector v(p.getOrDefault<vector>("velocity", Zero));
    const vector w(p.getOrDefault<vector>("angularVelocity", Zero));
    checkVector(p, "velocity", v);
    checkVector(p, "angularVelocity", w);
    t.velocity = toEigen(v);
    t.omega = toEigen(w);
    t.mode = readMotion(p);
    return t;
}


//- The number of particles of insertion d: number, or the total mass
//  rounded to a number of particles of mass m
label insertionCount(const dictionary& d, const word& name, const scalar m)
{
    label n = 0;
    if (d.found("number") == d.found("mass"))
    {
        FatalIOErrorInFunction(d)
            << "insertion " << name << ": give either number or mass"
            << exit(FatalIOError);
    }
    if (d.found("number"))
    {
        n = d.get<label>("number");
    }
    else
    {
        const scalar total = d.get<scalar>("mass");
        n = label(std::round(total/m));
        if (!(total > 0))
        {
            n = 0;
        }
    }
    if (n < 1)
    {
        FatalIOErrorInFunction(d)
            << "insertion " << name << ": number or mass gives "
            << n << " particles" << exit(FatalIOError);
    }
    return n;
}

} // End anonymous namespace
} // End namespace Foam


// * * * * * * * * * * * * * * * Static Data * * * * * * * * * * * * * * * * //

const Foam::scalar Foam::particleInput::minSize = 1e-9;
const Foam::scalar Foam::particleInput::maxSize = 1e6;


// * * * * * * * * * * * * * Static Member Functions * * * * * * * * * * * * //

const Foam::wordList& Foam::particleInput::ibmKeywords()
{
    static const wordList keywords
    ({
        "rhoFluid", "coefficients", "volumeFraction", "maxFractionGap",
        "forcing", "virtualMass", "virtualInertia", "maxParticleCo",
        "maxSubSteps", "maxResponseCo", "bedMonitor",
        "impactSpeed", "lubrication"
    });
    return keywords;
}


bool Foam::particleInput::headerCheck(const IOobject& io)
{
    return !particleEntries::checkedDictionaryFile(io).empty();
}


void Foam::particleInput::checkKeywords
(
    const dictionary& dict,
    const wordList& allowed
)
{
    for (const entry& e : dict)
    {
        if (!allowed.found(e.keyword()))
        {
            FatalIOErrorInFunction(dict)
                << "Unknown entry '" << e.keyword() << "' in "
                << dict.name() << nl << "    Allowed: " << allowed
                << exit(FatalIOError);
        }
    }
}



// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::particleInput::read
(
    const dictionary& dict,
    superDEM::ParticleSystem& ps
)
{
    gravity_ = dict.getOrDefault<vector>("gravity", Zero);
    checkVector(dict, "gravity", gravity_);

    materialLibrary materials(dict, ps);

    // Walls (material indices first, pairs are set once all are known)
    if (dict.found("walls"))
    {
        readWalls(dict.subDict("walls"), materials, ps);
    }

    DynamicList<word> names;
    if (dict.found("particles"))
    {
        readNamedParticles(dict.subDict("particles"), materials, ps, names);
    }
    if (dict.found("insertion"))
    {
        const dictionary& insDicts = dict.subDict("insertion");
        for (const entry& e : insDicts)
        {
            const dictionary& d = sectionEntry(insDicts, "insertion", e);
            const label n = insert(e.keyword(), d, materials, ps);
            for (label k = 0; k < n; ++k)
            {
                names.append(e.keyword() + "_" + Foam::name(k));
            }
        }
    }
    names_.transfer(names);

    readInteractions(dict, materials, ps);
}


void Foam::particleInput::readWalls
(
    const dictionary& wallDicts,
    materialLibrary& materials,
    superDEM::ParticleSystem& ps
)
{
    for (const entry& e : wallDicts)
    {
        const dictionary& w = sectionEntry(wallDicts, "walls", e);
        const word type(w.get<word>("type"));
        const label mat = materials.index(w, w.get<word>("material"), 0);
        if (type == "box")
        {
            checkKeywords(w, {"type", "min", "max", "material"});
            const vector lo(w.get<vector>("min"));
            const vector hi(w.get<vector>("max"));
            if (!(hi.x() > lo.x() && hi.y() > lo.y() && hi.z() > lo.z()))
            {
                FatalIOErrorInFunction(w)
                    << "wall " << e.keyword() << ": max " << hi
                    << " must exceed min " << lo << " in every direction"
                    << exit(FatalIOError);
            }
            ps.addBoxWalls(toEigen(lo), toEigen(hi), mat);
        }
        else if (type == "plane")
        {
            checkKeywords(w, {"type", "point", "normal", "material"});
            const vector p(w.get<vector>("point"));
            const vector n(w.get<vector>("normal"));
            checkVector(w, "point", p);
            if (!(mag(n) > VSMALL))
            {
                FatalIOErrorInFunction(w)
                    << "wall " << e.keyword() << ": normal is zero"
                    << exit(FatalIOError);
            }
            ps.addWall(superDEM::PlaneWall(toEigen(p), toEigen(n/mag(n)), mat));
        }
        else
        {
            FatalIOErrorInFunction(w)
                << "wall " << e.keyword() << ": type '" << type
                << "', expected box or plane" << exit(FatalIOError);
        }
    }
}


void Foam::particleInput::readNamedParticles
(
    const dictionary& partDicts,
    materialLibrary& materials,
    superDEM::ParticleSystem& ps,
    DynamicList<word>& names
)
{
    for (const entry& e : partDicts)
    {
        const dictionary& p = sectionEntry(partDicts, "particles", e);
        checkKeywords
        (
            p,
            {"shape", "diameter", "halfLengths", "epsilon1", "epsilon2",
             "material", "density", "position", "orientation", "quaternion",
             "velocity", "angularVelocity", "motion"}
        );

        const superDEM::Superquadric shape(readShape(p));
        const label mat = materials.index(p, p.get<word>("material"), readDensity(p));
        const superDEM::MotionMode mode(readMotion(p));
        const vector x(p.get<vector>("position"));
        const vector v(p.getOrDefault<vector>("velocity", Zero));
        const vector w(p.getOrDefault<vector>("angularVelocity", Zero));
        checkVector(p, "position", x);
        checkVector(p, "velocity", v);
        checkVector(p, "angularVelocity", w);
        bool isRandom;

        const label s = ps.addShape(shape);
        const label i = ps.addParticle
        (
            s, mat, toEigen(x), readOrientation(p, false, isRandom),
            toEigen(v), toEigen(w), mode
        );
        ps.particles().prescribedVelocity[i] = toEigen(v);
        ps.particles().prescribedOmega[i] = toEigen(w);
        names.append(e.keyword());
    }
}


Foam::label Foam::particleInput::insert
(
    const word& name,
    const dictionary& d,
    materialLibrary& materials,
    superDEM::ParticleSystem& ps
)
{
    checkKeywords
    (
        d,
        {"method", "min", "max", "number", "mass", "seed",
         "maxAttempts", "spacing", "jitter", "particle"}
    );
    const superDEM::ParticleTemplate t
    (
        readTemplate(d.subDict("particle"), materials, ps)
    );

    const vector lo(d.get<vector>("min"));
    const vector hi(d.get<vector>("max"));
    const superDEM::Superquadric& s = ps.shape(t.shape);
    const scalar D = 2*s.boundingRadius();
    if (!(hi.x() - lo.x() >= D && hi.y() - lo.y() >= D && hi.z() - lo.z() >= D))
    {
        FatalIOErrorInFunction(d)
            << "insertion " << name << ": region " << lo << " " << hi
            << " does not hold one particle (bounding diameter " << D << ")"
            << exit(FatalIOError);
    }

    const scalar m = ps.materials().material(t.material).density*s.volume();
    const label n = insertionCount(d, name, m);

    const label seed = d.getOrDefault<label>("seed", 1);
    superDEM::Insertion ins(seed);
    const word method(d.get<word>("method"));
    const label before = ps.size();
    std::size_t added = 0;
    if (method != "random" && method != "lattice")
    {
        FatalIOErrorInFunction(d)
            << "insertion " << name << ": method '" << method
            << "', expected random or lattice" << exit(FatalIOError);
    }
    if (placedByState_)
    {
        // Counted and described here, placed by the restart state
        const Eigen::Vector3d centre(toEigen(0.5*(lo + hi)));
        for (label k = 0; k < n; ++k)
        {
            const std::size_t i = ps.addParticle
            (
                t.shape, t.material, centre, t.orientation, t.velocity,
                t.omega, t.mode
            );
            ps.particles().prescribedVelocity[i] = t.velocity;
            ps.particles().prescribedOmega[i] = t.omega;
        }
        added = n;
    }
    else if (method == "random")
    {
        const label attempts = d.getOrDefault<label>("maxAttempts", 1000);
        if (attempts < 1)
        {
            FatalIOErrorInFunction(d)
                << "maxAttempts must be >= 1" << exit(FatalIOError);
        }
        added = ins.randomSequential(ps, t, toEigen(lo), toEigen(hi), n, attempts);
    }
    else if (method == "lattice")
    {
        const scalar spacing = d.getOrDefault<scalar>("spacing", 1.0);
        const scalar jitter = d.getOrDefault<scalar>("jitter", 0.0);
        if (!(spacing >= 1) || !(jitter >= 0 && jitter <= 1))
        {
            FatalIOErrorInFunction(d)
                << "insertion " << name << ": spacing " << spacing
                << " must be >= 1 and jitter " << jitter << " in [0, 1]"
                << exit(FatalIOError);
        }
        added = ins.lattice(ps, t, toEigen(lo), toEigen(hi), n, spacing, jitter);
    }
    if (label(added) < n)
    {
        FatalIOErrorInFunction(d)
            << "insertion " << name << ": only " << label(added)
            << " of " << n << " particles fit into " << lo << " " << hi
            << " (" << method << "); enlarge the region" << exit(FatalIOError);
    }
    inserted_.append(Tuple2<word, label>(name, n));
    Info<< "particleInput: inserted " << n << " particles '" << name
        << "' (" << (placedByState_ ? word("placed by the state") : method)
        << ", " << n*m << " kg) from index " << before << endl;
    return n;
}


void Foam::particleInput::readInteractions
(
    const dictionary& dict,
    const materialLibrary& materials,
    superDEM::ParticleSystem& ps
)
{
    // Interactions of every pair of DEM materials
    const label nMat = ps.materials().size();
    if (!dict.found("interactions"))
    {
        for (label i = 0; i < nMat; ++i)
        {
            for (label j = i; j < nMat; ++j)
            {
                ps.materials().setPair(i, j, 0.5, 0.4, 0.0);
            }
        }
        return;
    }

    const dictionary& inter = dict.subDict("interactions");
    HashTable<superDEM::PairProperties> pairs;
    autoPtr<superDEM::PairProperties> fallback;
    for (const entry& e : inter)
    {
        const dictionary& d = sectionEntry(inter, "interactions", e);
        const bool isDefault = e.keyword() == "default";
        if (isDefault)
        {
            checkKeywords(d, {"restitution", "friction", "rollingFriction"});
        }
        else
        {
            checkKeywords(d, {"materials", "restitution", "friction", "rollingFriction"});
        }
        const superDEM::PairProperties prop
        (
            d.get<scalar>("restitution"),
            d.get<scalar>("friction"),
            d.getOrDefault<scalar>("rollingFriction", 0)
        );
        if (!(prop.restitution > 0 && prop.restitution <= 1)
         || !(prop.friction >= 0) || !(prop.rollingFriction >= 0))
        {
            FatalIOErrorInFunction(d)
                << "interaction " << e.keyword() << ": restitution in (0, 1],"
                << " friction and rollingFriction >= 0" << exit(FatalIOError);
        }
        if (isDefault)
        {
            fallback.reset(new superDEM::PairProperties(prop));
            continue;
        }
        const wordList mats(d.get<wordList>("materials"));
        if (mats.size() != 2 || !materials.found(mats[0]) || !materials.found(mats[1]))
        {
            FatalIOErrorInFunction(d)
                << "interaction " << e.keyword() << ": materials " << mats
                << " must be two names from " << materials.names()
                << exit(FatalIOError);
        }
        pairs.set(mats[0] + "|" + mats[1], prop);
        pairs.set(mats[1] + "|" + mats[0], prop);
    }
    for (label i = 0; i < nMat; ++i)
    {
        for (label j = i; j < nMat; ++j)
        {
            const word key(materials.baseName(i) + "|" + materials.baseName(j));
            if (pairs.found(key))
            {
                const superDEM::PairProperties& p = pairs[key];
                ps.materials().setPair(i, j, p.restitution, p.friction, p.rollingFriction);
            }
            else if (fallback.valid())
            {
                const superDEM::PairProperties& p = fallback();
                ps.materials().setPair(i, j, p.restitution, p.friction, p.rollingFriction);
            }
            else
            {
                FatalIOErrorInFunction(inter)
                    << "interactions: no entry for the materials ("
                    << materials.baseName(i) << " " << materials.baseName(j)
                    << ") and no default" << exit(FatalIOError);
            }
        }
    }
}



void Foam::particleInput::checkNames(const dictionary& dict) const
{
    // Two particles of one name (e.g. a named particle b_0 and particle 0
    // of insertion b): outputs and restarts find particles by name
    HashTable<label> index(2*names_.size());
    forAll(names_, i)
    {
        if (!index.insert(names_[i], i))
        {
            FatalIOErrorInFunction(dict)
                << "two particles are named " << names_[i] << " in "
                << dict.name() << " (particles " << index[names_[i]] << " and "
                << i << "; insertion b names its particles b_0, b_1, ...)"
                << exit(FatalIOError);
        }
    }

    // A name given twice in one collection: the parsed dictionary has
    // merged the two entries into one, so the file itself is scanned
    // (entries brought in by #include are not)
    fileName file;
    const IOdictionary* ioPtr = dynamic_cast<const IOdictionary*>(&dict);
    if (ioPtr)
    {
        file = typeFilePath<IOdictionary>(*ioPtr);
    }
    else if (isFile(dict.name()))
    {
        file = dict.name();
    }
    if (file.empty())
    {
        return;
    }

    const wordHashSet collections({"particles", "insertion", "walls", "materials"});
    HashTable<wordHashSet> seen;
    IFstream is(file);
    label depth = 0;
    bool statementStart = true;
    word topKeyword;
    word collection;
    token t;
    while (true)
    {
        is.read(t);
        if (is.bad() || !t.good())
        {
            break;
        }
        if (t.isPunctuation())
        {
            switch (t.pToken())
            {
                case token::BEGIN_BLOCK:
                    if (depth == 0)
                    {
                        collection =
                            collections.found(topKeyword) ? topKeyword : word::null;
                    }
                    ++depth;
                    statementStart = true;
                    break;
                case token::END_BLOCK:
                    --depth;
                    statementStart = true;
                    break;
                case token::END_STATEMENT:
                    statementStart = true;
                    break;
                default:
                    statementStart = false;
            }
            continue;
        }
        if (!statementStart || !t.isWord())
        {
            statementStart = false;
            continue;
        }
        const word key(t.wordToken());
        if (key[0] == '#')
        {
            // A directive and its argument (#include "file")
            is.read(t);
            statementStart = true;
            continue;
        }
        statementStart = false;
        if (depth == 0)
        {
            topKeyword = key;
        }
        else if (depth == 1 && !collection.empty() && !seen(collection).insert(key))
        {
            FatalIOErrorInFunction(is)
                << "'" << key << "' is given twice in " << collection << " of "
                << file << " (the second would be merged into the first)"
                << exit(FatalIOError);
        }
    }
}


void Foam::particleInput::checkOverlaps
(
    const dictionary& dict,
    const superDEM::ParticleSystem& ps
) const
{
    const scalar tol = dict.getOrDefault<scalar>("maxInitialOverlap", 1e-6);
    if (!(tol >= 0 && tol < 0.5))
    {
        FatalIOErrorInFunction(dict)
            << "maxInitialOverlap " << tol << " outside [0, 0.5)" << exit(FatalIOError);
    }
    const auto pairs = superDEM::overlappingPairs(ps, tol);
    if (!pairs.empty())
    {
        FatalIOErrorInFunction(dict)
            << pairs.size() << " pairs of particles overlap, e.g. "
            << names_[pairs[0].first] << " and " << names_[pairs[0].second]
            << " by " << superDEM::particleOverlap(ps, pairs[0].first, pairs[0].second)
            << " m" << exit(FatalIOError);
    }
    const auto walls = superDEM::wallPenetrations(ps, tol);
    if (!walls.empty())
    {
        // (a particle in a corner crosses several planes: count particles)
        labelHashSet crossing;
        for (const auto& pw : walls)
        {
            crossing.insert(label(pw.first));
        }
        FatalIOErrorInFunction(dict)
            << crossing.size() << " particles cross a wall (outside the box), e.g. "
            << names_[walls[0].first] << " by "
            << superDEM::wallPenetration(ps, walls[0].first, walls[0].second)
            << " m through wall plane " << label(walls[0].second)
            << exit(FatalIOError);
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::particleInput::particleInput
(
    const dictionary& dict,
    superDEM::ParticleSystem& ps,
    const wordList& callerKeywords,
    const bool placedByState
)
:
    names_(),
    gravity_(Zero),
    inserted_(),
    placedByState_(placedByState)
{
    wordList allowed
    ({
        "FoamFile", "gravity", "materials", "interactions", "walls",
        "particles", "insertion", "maxInitialOverlap"
    });
    allowed.append(callerKeywords);
    checkKeywords(dict, allowed);

    read(dict, ps);
    if (names_.empty())
    {
        FatalIOErrorInFunction(dict)
            << "no particles in " << dict.name() << ": give particles or"
            << " insertion (a case without particles has no particleProperties)"
            << exit(FatalIOError);
    }
    checkNames(dict);
    if (!placedByState_)
    {
        checkOverlaps(dict, ps);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

superDEM::TimeStepReport Foam::particleInput::timeScales
(
    const superDEM::DemSolver& dem,
    const scalar speed
) const
{
    superDEM::TimeStepReport r;
    {
        const noFpeTrap noTrap;
        r = dem.timeStep(speed);
    }
    if (r.recommended > 0 && std::isfinite(r.recommended))
    {
        return r;
    }
    const label i = label(r.particle);
    const superDEM::ParticleSystem& ps = dem.system();
    const superDEM::Superquadric& s = ps.particleShape(i);
    FatalErrorInFunction
        << "the DEM time step " << r.recommended << " s (Rayleigh time "
        << r.rayleigh << " s, Hertz contact time " << r.hertz << " s at "
        << speed << " m/s) of particle " << names_[i] << " is not a positive"
        << " number: its smallest half-length "
        << min(s.a(), min(s.b(), s.c())) << " m, mass "
        << ps.particles().mass[i] << " kg and youngsModulus "
        << ps.materials().material(ps.particles().material[i]).youngsModulus
        << " Pa are out of the range of the contact model in double"
        << " precision: check its size, density and material"
        << exit(FatalError);
    return r;
}

// ************************************************************************* //
