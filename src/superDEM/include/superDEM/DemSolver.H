/*---------------------------------------------------------------------------*\
Class
    superDEM::DemSolver

Description
    Orders the pieces of one DEM step and is the interface used by the CFD
    coupling. Per sub-step (velocity Verlet):
        kick(dt/2) -> drift(dt) -> contact forces -> kick(dt/2)
    Contact forces: linked-cell candidates (bounding spheres) -> oriented
    box separating-axis test (cached axis) -> narrow phase (point, normal,
    overlap; warm-started from the pair history) -> Hertz-Mindlin law.
    Sphere pairs and sphere-wall contacts take one pass instead (closed
    form and law, no box test, no contact point). Walls are infinite
    planes; their candidates are listed with the Verlet list. Total load on particle i:
        F = F_contact + F_external + (m - rho_f V) g      (eq. 2.9)
        T = T_contact + T_external                      (world frame)
    External loads (fluid force and torque about the centre, world frame)
    are held constant over the sub-steps of one advance().

    Effective radius: the sphere radius for spheres, the volume-equivalent
    radius for any other shape (see README for why).

    Threads (OpenMP builds, setThreads or OMP_NUM_THREADS; serial by
    default): the candidates are listed serially, their box tests and
    narrow phases run in parallel into the list, and the history, the law
    and the force sums then run serially in list order, so the result is
    the same bits for any thread count.

Usage
    superDEM::DemSolver dem;                      // owns a ParticleSystem
    ... fill dem.system() (shapes, materials, walls, particles) ...
    dem.setGravity(Eigen::Vector3d(0, 0, -9.81));
    dem.setFluidDensity(1.2);
    dem.setThreads(2);                            // optional
    double dt = dem.recommendedTimeStep(1.0);     // impact speed 1 m/s
    // every CFD step:
    for (i...) dem.setExternalForceTorque(i, Ffluid[i], Tfluid[i]);
    dem.advance(dtCfd/nSub, nSub);
    const superDEM::ParticleState& p = dem.system().particles();

SourceFiles
    DemSolver.C

\*---------------------------------------------------------------------------*/

#ifndef superDEM_DemSolver_H
#define superDEM_DemSolver_H

#include "superDEM/BroadPhase.H"
#include "superDEM/ContactLaw.H"
#include "superDEM/NarrowPhase.H"
#include "superDEM/Lubrication.H"
#include "superDEM/NeighbourSearch.H"
#include "superDEM/ParticleSystem.H"

#include <Eigen/Core>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace superDEM
{

//- Time scales limiting the DEM step
struct TimeStepReport
{
    //- Smallest Rayleigh time over the particles [s]
    double rayleigh;
    //- Smallest Hertz contact duration at the given impact speed [s]
    double hertz;
    //- Largest peak overlap at that speed relative to the smallest half-length
    double relativeOverlap;
    //- Smallest lubrication time scale (Lubrication.H; infinite without)
    double lubrication;
    //- min(0.2 rayleigh, hertz/50, lubrication) [s]
    double recommended;
    //- The particle whose own time scales give recommended
    std::size_t particle;
};

//- Counters of the last force evaluation
struct SolverStatistics
{
    std::size_t candidatePairs;
    std::size_t obbRejected;
    std::size_t particleContacts;
    std::size_t wallContacts;
    std::size_t notConverged;
    //- Largest overlap / (min half-length of the smaller body)
    double maxRelativeOverlap;
};


//- One record of the contact history (for exact restarts)
struct ContactHistoryEntry
{
    //- First particle
    std::size_t first;
    //- Second particle, or the wall index when wall is true
    std::size_t second;
    //- True for a particle-wall record
    bool wall;
    //- True while the bodies touch (the spring below is loaded)
    bool touching;
    //- Tangential spring [m]
    Eigen::Vector3d spring;
    //- Last normal (warm start of the narrow phase)
    Eigen::Vector3d normal;
};


class DemSolver
{
public:

    // Constructors

        DemSolver();
        explicit DemSolver(const ParticleSystem& system);


    // Set-up

        ParticleSystem& system() { return system_; }
        const ParticleSystem& system() const { return system_; }

        void setGravity(const Eigen::Vector3d& g) { gravity_ = g; }
        const Eigen::Vector3d& gravity() const { return gravity_; }

        //- Fluid density for buoyancy (eq. 2.9); 0 by default
        void setFluidDensity(double rho);
        double fluidDensity() const { return fluidDensity_; }

        //- Normal lubrication of sphere pairs and sphere-wall gaps below
        //  s.cutoff (Lubrication.H); off by default. Throws on bad settings
        void setLubrication(const LubricationSettings& s);
        const LubricationSettings& lubrication() const { return lubrication_; }

        //- Clamp normal contact forces at zero (default false)
        void setLimitAttraction(bool on) { limitAttraction_ = on; }

        NarrowPhaseSettings& narrowPhaseSettings() { return narrow_; }

        //- Threads for the contact detection and the integration (OpenMP
        //  builds only): 0 (default) = OMP_NUM_THREADS if it is set, else
        //  1. Serial unless asked for: threads wait for each other several
        //  times per step, and on a shared machine a thread that lost its
        //  core stalls the others, which can make a threaded run far slower
        //  than a serial one. Results do not depend on it:
        //  the narrow phases run in parallel into a per-pair list, and
        //  the history, the law and the force sums run serially in the
        //  serial order, so any thread count gives the same bits.
        void setThreads(int n) { threads_ = n > 0 ? n : 0; }

        //- Threads used by the next force evaluation (1 without OpenMP)
        int threads() const;


    // Coupling interface

        //- External force and torque (world frame, about the centre) on
        //  particle i, held until changed
        void setExternalForceTorque
        (
            std::size_t i,
            const Eigen::Vector3d& F,
            const Eigen::Vector3d& T
        );

        //- Zero all external loads
        void clearExternalLoads();

        //- Velocity and (world) angular velocity of a Prescribed particle
        void setPrescribedMotion
        (
            std::size_t i,
            const Eigen::Vector3d& v,
            const Eigen::Vector3d& omega
        );

        //- Advance nSubSteps steps of size dt (throws on dt <= 0)
        void advance(double dt, int nSubSteps = 1);

        //- Call after editing positions/orientations directly
        void invalidateForces() { forcesValid_ = false; }

        //- Simulated time
        double time() const { return time_; }


    // Forces and diagnostics

        //- Evaluate contact forces for the current state (dt is used for
        //  the tangential spring increment)
        void computeForces(double dt);

        //- Weight less buoyancy of particle i, (m_i - rho_f V_i) g: the one
        //  place the DEM and its callers take it from
        Eigen::Vector3d netWeight(std::size_t i) const;

        //- Total force on particle i (contact + external + netWeight)
        Eigen::Vector3d totalForce(std::size_t i) const;

        //- Total torque on particle i (world frame)
        Eigen::Vector3d totalTorque(std::size_t i) const;

        //- Time scales at the given impact speed (needs >= 1 particle)
        TimeStepReport timeStep(double impactSpeed) const;

        //- timeStep(impactSpeed).recommended
        double recommendedTimeStep(double impactSpeed) const;

        //- Effective contact radius used for particle i
        double contactRadius(std::size_t i) const;

        //- Gravitational (incl. buoyancy) potential energy of free particles
        double potentialEnergy() const;

        //- Counters of the last force evaluation
        const SolverStatistics& statistics() const { return stats_; }

        //- Number of pair/wall records in the contact history
        std::size_t historySize() const;


    // Restart

        //- The contact history, sorted by (wall, first, second)
        std::vector<ContactHistoryEntry> contactHistory() const;

        //- Replace the contact history and mark the contact forces and
        //  torques now in system().particles() as those of the current
        //  state, so the next advance() continues exactly where the run
        //  that wrote them stopped (throws on indices out of range)
        void restoreContacts(const std::vector<ContactHistoryEntry>& history);

        //- Set the simulated time (e.g. on restart)
        void setTime(double t) { time_ = t; }


private:

    //- Per-pair (or particle-wall) history
    struct ContactRecord
    {
        Eigen::Vector3d xi;
        Eigen::Vector3d normal;
        bool touching;
        //- Force evaluation that last visited the record; a record not
        //  visited by the previous evaluation is dead (as if erased; a
        //  fresh record has stamp 0, which is never live)
        std::uint64_t stamp;
    };

    //- Contact records in the order of a candidate list: recs[k] is the
    //  record of keys[k], keys ascending. The history of the particle
    //  pairs follows the Verlet list (keys[k] = pairKey of pair k), that of
    //  the walls the wall candidates, so the force loop finds a record by
    //  the candidate's index, without a search, and walks it in memory
    //  order. remap() carries the records over when a list is rebuilt.
    struct HistoryList
    {
        std::vector<std::uint64_t> keys;
        std::vector<ContactRecord> recs;

        //- Make keys = newKeys (ascending), keeping the record of every key
        //  in both, new keys with a fresh record (never live, not touching)
        void remap(const std::vector<std::uint64_t>& newKeys);

        void clear() { keys.clear(); recs.clear(); }
    };

    //- True if rec was visited by this or the previous evaluation
    bool live(const ContactRecord& rec) const
    {
        return rec.stamp + 1 >= evaluation_;
    }

    //- Number of force evaluations so far
    std::uint64_t evaluation_;

    static std::uint64_t pairKey(std::size_t i, std::size_t j);
    static std::uint64_t wallKey(std::size_t i, std::size_t w);

    //- One particle pair or particle-wall candidate of a force
    //  evaluation; the geometry is filled by the (parallel) detection
    struct ContactTask
    {
        std::size_t i;
        //- Second particle, or the wall index for a wall task
        std::size_t j;
        std::uint64_t key;
        //- Index of the candidate in its list (Verlet pairs or wall
        //  candidates), which is that of its history record
        std::size_t index;
        //- Cached OBB axis given to the test, and the separating axis
        //  found (-1: boxes overlap; not used for sphere pairs and walls)
        int hint;
        int axis;
        //- True if the narrow phase ran (not sphere-sphere, not OBB-rejected)
        bool narrow;
        ContactGeometry geometry;
    };

    //- A pair (j a particle) or wall (j a wall) task of candidate k
    static ContactTask makeTask
    (
        std::size_t k,
        std::size_t i,
        std::size_t j,
        std::uint64_t key
    );

    //- History, law and force sums of a detected wall task (sphere: the
    //  closed-form sphere path instead of the task's geometry)
    void finishWallTask(const ContactTask& t, bool sphere, double dt);

    //- Detection of the queued pair and wall tasks on nThreads threads
    void detectQueuedTasks(int nThreads);

    //- Detection of one pair task (thread-safe: reads the state, the
    //  history and the OBB cache, writes only the task)
    void detectPair(ContactTask& t, const std::vector<Eigen::Matrix3d>& rot) const;

    //- detectPair for a pair of exact cylinders (no box test)
    void detectCylinderPair(ContactTask& t) const;

    //- Last step's normal of pair task t for a warm start (null: none)
    const Eigen::Vector3d* warmNormal(const ContactTask& t) const;

    //- Detection of one wall task (thread-safe)
    void detectWall(ContactTask& t) const;

    //- Apply the law for the detected contact of task t (a particle pair,
    //  or with wall t.j) with its history record rec
    void applyContact
    (
        const ContactTask& t,
        bool wallContact,
        ContactRecord& rec,
        double dt
    );

    //- Rolling resistance of a contact with j (j < 0: a wall)
    void applyRolling
    (
        const HertzMindlinParameters& prm,
        std::size_t i,
        long j,
        double rEff,
        double normalForce,
        double dt
    );

    //- A touching sphere contact, as the law needs it
    struct SphereContact
    {
        std::size_t i;
        //- Second particle, or -1 for a wall
        long j;
        const HertzMindlinParameters* prm;
        //- Normal from i to j (or into the wall) and overlap
        Eigen::Vector3d n;
        double overlap;
        //- Velocity of j (or the wall) minus that of i at the contact point
        Eigen::Vector3d uRel;
        double rEff;
        double mEff;
        //- Lever arms: the contact point is x_i + lI n = x_j - lJ n
        double lI;
        double lJ;
    };

    //- Sphere pair candidate i < j at distance vector d = x_j - x_i
    //  (distSqr = |d|^2): closed-form detection and the law in one pass
    //  (no task, no contact point; the result of detectPair and
    //  applyContact to round-off)
    void sphereSphereContact
    (
        std::size_t i,
        std::size_t j,
        const Eigen::Vector3d& d,
        double distSqr,
        ContactRecord& rec,
        double dt
    );

    //- Sphere i against wall w, likewise
    void sphereWallContact
    (
        std::size_t i,
        std::size_t w,
        ContactRecord& rec,
        double dt
    );

    //- The law for a touching sphere contact; the contact point lies on
    //  the centre line midway between the surfaces, so every lever arm is
    //  parallel to n
    void sphereLaw(const SphereContact& c, ContactRecord& rec, double dt);

    //- True when all particles are spheres of one radius, mass and
    //  material (this evaluation). All particles of one contact radius,
    //  mass and material, of any shape: equalLaw_ is set (else null), and
    //  every particle pair has these law parameters (in lawCache_), R* and
    //  m*
    bool equalSpheres_ = false;
    const HertzMindlinParameters* equalLaw_ = nullptr;
    double equalREff_ = 0.0;
    double equalMEff_ = 0.0;

    OrientedBox box(std::size_t i) const;

    //- Effective contact radius of a shape
    static double contactRadius(const Superquadric& s);

    ParticleSystem system_;
    Eigen::Vector3d gravity_;
    double fluidDensity_;
    bool limitAttraction_;
    NarrowPhaseSettings narrow_;
    NeighbourSearch neighbours_;
    BroadPhase broad_;
    //- Contact history: the particle pairs' in the order of
    //  neighbours_.pairs(), the walls' in that of wallList_ (once
    //  historyAligned_; restoreContacts() leaves them sorted by key only,
    //  and the next evaluation rebuilds the lists and remaps)
    HistoryList pairHistory_;
    HistoryList wallHistory_;
    bool historyAligned_;
    SolverStatistics stats_;
    bool forcesValid_;
    double time_;
    std::vector<Eigen::Vector3d> xCache_;
    std::vector<double> rCache_;
    //- contactRadius() per particle for the current evaluation
    std::vector<double> radiusCache_;
    //- Mass per particle as the contacts see it (-1: infinite, not Free)
    std::vector<double> massCache_;
    //- Smallest principal moment per particle as the rolling torque sees
    //  it (1e300: not Free); filled only when some pair rolls
    std::vector<double> inertiaCache_;
    //- Gravity and buoyancy (m - rho_f V) g per particle (advance())
    std::vector<Eigen::Vector3d> weight_;
    //- Integrator::freeIsotropic per particle (advance())
    std::vector<char> isotropic_;
    //- Bounding and contact radius and smallest half-axis per shape
    //  (filled per evaluation)
    std::vector<double> shapeRadius_;
    std::vector<double> shapeContactRadius_;
    std::vector<double> shapeMinHalfLength_;

    //- Verlet list: positions at the last neighbour build and its skin;
    //  the list is rebuilt once a particle has moved skin/2 (pairs are
    //  still filtered by the exact bounding-sphere test, so the result is
    //  the same as a rebuild every step)
    std::vector<Eigen::Vector3d> xBuild_;
    double skin_;

    //- Lubrication below a gap of lubrication_.cutoff: the pair and wall
    //  lists reach that much further
    LubricationSettings lubrication_;

    //- Particle-wall candidates of the last build (particle, wall) in
    //  increasing order, and the number of walls then
    std::vector<NeighbourSearch::Pair> wallList_;
    std::size_t wallsBuilt_;

    //- How much further than the skin the pair and wall lists reach
    double lubricationReach() const;

    //- What one force evaluation deals with
    struct EvaluationKind
    {
        bool anyNonSphere;
        bool allFree;
        bool allCylinders;
    };

    //- The first stage of computeForces: zeroed contact loads, the caches
    //  per particle and shape, rotations and narrow-phase poses, and the
    //  Verlet pair and wall lists, rebuilt when a particle has moved half
    //  the skin
    EvaluationKind prepareEvaluation();

    //- Rebuild wallList_ at xBuild_
    void buildWallList();

    //- Remap pairHistory_ and wallHistory_ onto the lists just built
    void alignHistory();

    //- Law parameters per material pair (n x n), refreshed every
    //  computeForces() (materials may be edited between calls)
    std::vector<HertzMindlinParameters> lawCache_;
    std::size_t lawCacheMaterials_;

    //- Refresh lawCache_
    void updateLawCache();

    //- Law parameters of materials a and b (throws for a pair never set)
    const HertzMindlinParameters& lawParameters(int a, int b) const
    {
        const HertzMindlinParameters& prm = lawCache_[a*lawCacheMaterials_ + b];
        if (std::isnan(prm.youngsModulus)) system_.materials().pair(a, b);   // throws
        return prm;
    }

    //- Thread count setting (0: OpenMP default)
    int threads_;

    //- Candidates of the current evaluation (kept to reuse the storage)
    std::vector<ContactTask> pairTasks_;
    std::vector<ContactTask> wallTasks_;

    //- Rotation matrices of the current evaluation
    std::vector<Eigen::Matrix3d> rot_;
    //- The orientation each rotation of rot_ was made from (advance()
    //  makes it again only where the orientation has been changed since)
    QuaternionList rotOrientation_;
    //- Poses (shape, centre, rotation) of the current evaluation for the
    //  narrow phase (none for all-sphere systems)
    std::vector<BodyPose> poses_;
    //- True when rot_ already holds the rotations of the current
    //  orientations (advance() fills it in the drift; computeForces resets)
    bool rotationsCurrent_;
    //- All bodies exact cylinders: their cylinder poses instead (poses_
    //  empty)
    bool allCylinders_;
    std::vector<CylinderPose> cylinders_;
};

} // End namespace superDEM

#endif
