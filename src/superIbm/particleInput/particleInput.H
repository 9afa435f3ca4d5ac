/*---------------------------------------------------------------------------*\
  superIbmFoam: particle-resolved DNS of superquadric particles
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later (as OpenFOAM).

Class
    Foam::particleInput

Description
    Reads the particle description of constant/particleProperties (gravity,
    materials, interactions, walls, named particles and insertions) into a
    superDEM::ParticleSystem, and reads and writes the particle state of
    <time>/uniform/particleState. The coupled solver (immersedBoundary) and
    the DEM-only driver (superDEMFoam) both use it, so one file describes
    the particles for both; the further top-level entries the coupled
    solver reads are listed once, in ibmKeywords(), and both callers allow
    them, so the same file runs in either. Every entry is checked: unknown keywords, missing or
    out-of-range values, particles that overlap each other or cross a wall
    stop with a FatalIOError naming the entry. A file that exists is trusted
    only when its FoamFile header says class dictionary (headerCheck); a
    description without any particle, two particles of one name (also a
    named particle b_0 next to the particle b_0 of insertion b, and a name
    given twice in particles, insertion, walls or materials, which
    OpenFOAM would otherwise merge into one), quaternion together with
    orientation, and half-lengths outside [minSize, maxSize] = [1e-9, 1e6] m
    are errors.

    Restart rule: time 0 is the initial time. A run starting at 0 reads
    0/uniform/particleState if it exists and otherwise starts from the
    dictionary; a run starting at any other time is a restart and needs
    <startTime>/uniform/particleState: a missing, empty or unparsable
    state stops with a FatalIOError naming the file, so a restart is
    never silently replaced by the initial particles. A state with a
    non-finite number or a quaternion that is not a unit quaternion (all
    zero, for one) is rejected likewise.

    The state holds, per particle in particle order, the position, velocity,
    angular velocity, orientation and contact force and torque, and the
    contact history (tangential springs and last normals), at full precision
    (17 digits), so a restart continues bit for bit. Callers add their own
    lists (e.g. the hydrodynamic loads) through the extra dictionary.

Usage
    constant/particleProperties (entries read here; all optional except
    materials):
    \verbatim
    gravity         (0 0 -9.81);        // [m/s2]
    maxInitialOverlap 1e-6;             // allowed initial overlap with a
                                        // particle or wall, relative to the
                                        // smaller min half-length (optional;
                                        // ~1e-3 for a settled bed)

    materials
    {
        glass { density 772.5; youngsModulus 1e7; poissonsRatio 0.3; }
        perspex { density 1190; }       // E = 1e7, nu = 0.3 by default
    }

    interactions                        // absent: e 0.5, mu 0.4, mu_r 0
    {
        default { restitution 0.5; friction 0.4; rollingFriction 0.05; }
        beadWall
        {
            materials       (glass perspex);
            restitution     0.5;
            friction        0.3;
            rollingFriction 0.05;       // (optional, default 0)
        }
    }

    walls                               // planes, normals into the domain
    {
        bed   { type box; min (0 0 0); max (0.11 0.11 0.41); material perspex; }
        lid   { type plane; point (0 0 0.3); normal (0 0 -1); material perspex; }
    }

    particles                           // named particles
    {
        sphere
        {
            shape           sphere;     // sphere | superquadric
            diameter        0.1;        // sphere
            // halfLengths  (a b c); epsilon1 1; epsilon2 1;  // superquadric
            material        glass;
            density         1000;       // (optional) overrides material
            position        (0 0 0);
            orientation     { axis (0 0 1); angle 0; }  // [deg] (optional)
            // quaternion   (1 0 0 0);  // w x y z, alternative to the above
            velocity        (0 0 0);    // (optional)
            angularVelocity (0 0 0);    // [rad/s] (optional)
            motion          free;       // fixed | prescribed | free
        }
    }

    insertion                           // particles <name>_<k>, k = 0, 1, ...
    {
        beads
        {
            method      random;         // random (sequential) | lattice
            min         (0 0 0);        // region the particles lie inside
            max         (0.11 0.11 0.3);
            number      3544;           // or: mass 0.535; [kg], rounded
            seed        1;              // (optional)
            maxAttempts 1000;           // random: tries per particle (optional)
            spacing     1.05;           // lattice: pitch/bounding diameter (optional)
            jitter      0.2;            // lattice: random shift (optional)
            particle                    // as under particles, no position;
            {                           // orientation may be 'random'
                shape sphere; diameter 7.2e-3; material glass;
                orientation random; motion free;
            }
        }
    }
    \endverbatim

SourceFiles
    particleInput.C       (the description, section by section, and its checks)
    particleInputState.C  (the restart state)
    particleEntries.C     (readers of single entries)
    materialLibrary.C     (materials by name)

\*---------------------------------------------------------------------------*/

#ifndef particleInput_H
#define particleInput_H

#include "dictionary.H"
#include "IOdictionary.H"
#include "Time.H"
#include "wordList.H"
#include "autoPtr.H"
#include "Tuple2.H"
#include "DynamicList.H"

#include "superDEM/DemSolver.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class materialLibrary;

/*---------------------------------------------------------------------------*\
                         Class particleInput Declaration
\*---------------------------------------------------------------------------*/

class particleInput
{
    // Private data

        //- Particle names, in particle order
        wordList names_;

        //- Gravity [m/s2]
        vector gravity_;

        //- Number of particles from each insertion
        List<Tuple2<word, label>> inserted_;

        //- A restart state will place every particle (readState): the
        //  insertions only count and describe theirs
        bool placedByState_;


    // Private Member Functions

        //- Materials, interactions, walls, particles, insertions
        void read(const dictionary& dict, superDEM::ParticleSystem& ps);

        //- The walls section: boxes and planes
        static void readWalls
        (
            const dictionary& wallDicts,
            materialLibrary& materials,
            superDEM::ParticleSystem& ps
        );

        //- The particles section; appends their names
        static void readNamedParticles
        (
            const dictionary& partDicts,
            materialLibrary& materials,
            superDEM::ParticleSystem& ps,
            DynamicList<word>& names
        );

        //- Insertion `name` of the insertion section: adds its particles
        //  and returns their number
        label insert
        (
            const word& name,
            const dictionary& d,
            materialLibrary& materials,
            superDEM::ParticleSystem& ps
        );

        //- The interactions section (absent: e 0.5, mu 0.4, mu_r 0 for
        //  every pair)
        static void readInteractions
        (
            const dictionary& dict,
            const materialLibrary& materials,
            superDEM::ParticleSystem& ps
        );

        //- Stop if a name is given twice in particles, insertion, walls or
        //  materials of the file dict was read from (the parsed dictionary
        //  has merged them), or two particles have one name
        void checkNames(const dictionary& dict) const;

        //- Stop if particles overlap each other or cross a wall
        void checkOverlaps
        (
            const dictionary& dict,
            const superDEM::ParticleSystem& ps
        ) const;


public:

    // Static Data

        //- Smallest and largest half-length of a particle [m]. No mesh or
        //  wall box of a case is known here, so the bound is absolute:
        //  below 1 nm continuum contact mechanics and a continuum fluid have
        //  no meaning, and 1e6 leaves room for non-dimensional cases (the
        //  largest tutorial particle is 1) while stopping 1e30
        static const scalar minSize;
        static const scalar maxSize;


    // Static Member Functions

        //- The top-level entries of particleProperties read by the coupled
        //  solver only (immersedBoundary); the DEM-only driver accepts and
        //  ignores them, so one file serves both
        static const wordList& ibmKeywords();

        //- True if the dictionary file of io exists (as the reader would
        //  find it, e.g. in the parent case of a processor directory) and
        //  has a valid FoamFile header of class dictionary; false only when
        //  the file is absent. A file that exists with an empty, missing,
        //  misspelt or incomplete header, or another class, is a
        //  FatalIOError naming the file
        static bool headerCheck(const IOobject& io);

        //- Fail with a FatalIOError on keywords of dict not in allowed
        static void checkKeywords
        (
            const dictionary& dict,
            const wordList& allowed
        );


    // Constructors

        //- Read dict into ps (which should be empty). callerKeywords: the
        //  further top-level entries the caller reads (all others are
        //  errors). placedByState: a restart state will set every
        //  particle's position (stateExists), so the insertions do not
        //  place theirs (a random placement may not fit a box lowered
        //  since the packing) and the dictionary's positions are not
        //  checked for overlaps
        particleInput
        (
            const dictionary& dict,
            superDEM::ParticleSystem& ps,
            const wordList& callerKeywords,
            const bool placedByState = false
        );


    // Member Functions

        //- Particle names, in particle order
        const wordList& names() const
        {
            return names_;
        }

        //- Gravity [m/s2]
        const vector& gravity() const
        {
            return gravity_;
        }

        //- Insertion names and the number each inserted
        const List<Tuple2<word, label>>& inserted() const
        {
            return inserted_;
        }

        //- Whether <timeName>/uniform/particleState exists (readState
        //  then sets the particles)
        static bool stateExists(const Time& runTime);

        //- Overwrite the state of dem from <timeName>/uniform/particleState;
        //  returns it (for the caller's own entries), or an empty pointer
        //  when a run starting at time 0 has none. At any other time the
        //  state must exist, parse and hold finite numbers and unit
        //  quaternions (FatalIOError naming the file otherwise)
        autoPtr<IOdictionary> readState
        (
            const Time& runTime,
            superDEM::DemSolver& dem
        ) const;

        //- dem.timeStep(speed), computed without the floating-point trap:
        //  the time scales of a particle too small, stiff or dense for
        //  double overflow or vanish, and a FatalError names the particle
        //  that sets the step when it is not a positive finite number
        superDEM::TimeStepReport timeScales
        (
            const superDEM::DemSolver& dem,
            const scalar speed
        ) const;

        //- Write the state of dem, and the entries of extra, into
        //  <timeName>/uniform/particleState (build extra at
        //  IOstream::defaultPrecision(17) for exact values: entries keep
        //  the precision they were added with)
        void writeState
        (
            const Time& runTime,
            const superDEM::DemSolver& dem,
            const dictionary& extra = dictionary::null
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

#endif

// ************************************************************************* //
