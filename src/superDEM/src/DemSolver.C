// DEM step ordering and coupling interface (see DemSolver.H)

#include "superDEM/DemSolver.H"
#include "superDEM/Integrator.H"
#include "IntegratorKernels.H"
#include "HertzMindlinForce.H"
#include "DemSolverDetail.H"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <new>
#include <sstream>
#include <stdexcept>
#include <type_traits>

#ifdef _OPENMP
#include <omp.h>
#endif

// Inlined into every caller, not only into one: the candidate loops call
// the sphere paths once per contact, and an out-of-line call there also
// made them load every array they read again after each contact
#if defined(__GNUC__)
#define SUPERDEM_ALWAYS_INLINE __attribute__((always_inline)) inline
#else
#define SUPERDEM_ALWAYS_INLINE inline
#endif
#if defined(__GNUC__)
#define SUPERDEM_NOINLINE __attribute__((noinline))
#else
#define SUPERDEM_NOINLINE
#endif

// Everything applyContact calls inlined into it (the law kernel, the
// rolling torque): the general law path without calls, spills and result
// structs, and the sphere path's own inlining decisions unchanged
#if defined(__GNUC__)
#define SUPERDEM_FLATTEN __attribute__((flatten))
#else
#define SUPERDEM_FLATTEN
#endif

namespace superDEM
{

using detail::minHalfLength;
using detail::massForContact;
using detail::centreLineNormal;

namespace
{

//- slot = make(), with the result built in slot itself: make() (a
//  narrow-phase call) returns it by value, and an assignment would take it
//  through a temporary and a copy.
//  ContactGeometry is trivially destructible, so its storage is reused.
template<class Make>
inline void buildInPlace(ContactGeometry& slot, const Make& make)
{
    static_assert(std::is_trivially_destructible<ContactGeometry>::value, "storage reuse");
    ::new (static_cast<void*>(&slot)) ContactGeometry(make());
}

} // anonymous namespace


std::uint64_t DemSolver::pairKey(std::size_t i, std::size_t j)
{
    return (static_cast<std::uint64_t>(i) << 32) | static_cast<std::uint64_t>(j);
}


std::uint64_t DemSolver::wallKey(std::size_t i, std::size_t w)
{
    return (static_cast<std::uint64_t>(i) << 32) | (0x80000000ull | w);
}


OrientedBox DemSolver::box(std::size_t i) const
{
    OrientedBox b;
    b.centre = system_.particles().position[i];
    b.axes = system_.rotation(i);
    b.halfExtents = system_.particleShape(i).halfExtents();
    return b;
}


SUPERDEM_FLATTEN void DemSolver::applyContact
(
    const ContactTask& t,
    bool wallContact,
    ContactRecord& rec,
    double dt
)
{
    ParticleState& p = system_.particles();
    const std::size_t i = t.i;
    const long j = wallContact ? -1 : static_cast<long>(t.j);
    const ContactGeometry& g = t.geometry;

    // (equal bodies: the law parameters, R* and m* of every particle pair
    // made once per evaluation; a pair never set goes to lawParameters,
    // which throws)
    const bool equalPair = j >= 0 && equalLaw_ && !std::isnan(equalLaw_->youngsModulus);
    const int matI = p.material[i];
    const HertzMindlinParameters& prm = equalPair
      ? *equalLaw_
      : lawParameters(matI, j >= 0 ? p.material[j] : system_.walls()[t.j].material);

    const Eigen::Vector3d rI = g.point - p.position[i];
    const Eigen::Vector3d vI = p.velocity[i] + p.omega[i].cross(rI);
    Eigen::Vector3d vJ = Eigen::Vector3d::Zero();
    Eigen::Vector3d rJ = Eigen::Vector3d::Zero();
    double rEff = radiusCache_[i];
    double mEff = massCache_[i];
    if (j >= 0)
    {
        rJ = g.point - p.position[j];
        vJ = p.velocity[j] + p.omega[j].cross(rJ);
        rEff = equalPair ? equalREff_ : effectiveRadius(rEff, radiusCache_[j]);
        mEff = equalPair ? equalMEff_ : effectiveMass(mEff, massCache_[j]);
    }
    if (!(mEff > 0.0)) return;   // two bodies of infinite mass

    if (!live(rec) || !rec.touching) rec.xi.setZero();
    rec.touching = true;
    rec.stamp = evaluation_;
    rec.normal = g.normal;

    // Law: body A = i, body B = j (or the wall); force returned acts on B
    // (the kernel, not the exported HertzMindlin::force)
    const ContactForce f = hertzMindlinForce
    (
        prm, g.normal, g.overlap, vJ - vI, rEff, mEff, dt, rec.xi
    );

    p.force[i] -= f.force;
    p.torque[i] += rI.cross(-f.force);
    if (j >= 0)
    {
        p.force[j] += f.force;
        p.torque[j] += rJ.cross(f.force);
    }

    if (prm.rollingFriction > 0.0) applyRolling(prm, i, j, rEff, f.normalForce, dt);
}


void DemSolver::applyRolling
(
    const HertzMindlinParameters& prm,
    std::size_t i,
    long j,
    double rEff,
    double normalForce,
    double dt
)
{
    ParticleState& p = system_.particles();
    const Eigen::Vector3d wRel = p.omega[i] - (j >= 0 ? p.omega[j] : Eigen::Vector3d::Zero());
    const double iEff = j >= 0 ? std::min(inertiaCache_[i], inertiaCache_[j]) : inertiaCache_[i];
    const Eigen::Vector3d M = rollingResistance
    (
        prm.rollingFriction, rEff, normalForce, wRel, 0.5*iEff, dt
    );
    p.torque[i] += M;
    if (j >= 0) p.torque[j] -= M;
}


// (inline: the pair and the wall path each get the law without a call)
inline void DemSolver::sphereLaw(const SphereContact& c, ContactRecord& rec, double dt)
{
    ParticleState& p = system_.particles();
    if (!live(rec) || !rec.touching) rec.xi.setZero();
    rec.touching = true;
    rec.stamp = evaluation_;
    // (rec.normal is not kept: no sphere contact reads it, and
    // contactHistory() makes it again from the positions)

    // (the kernel, not HertzMindlin::force: a call to the exported one
    // goes through the PLT)
    const ContactForce f = hertzMindlinForce
    (
        *c.prm, c.n, c.overlap, c.uRel, c.rEff, c.mEff, dt, rec.xi
    );

    // Torques r x F with r along n: only the tangential force turns
    const Eigen::Vector3d nxFt = c.n.cross(f.tangentialForce);
    p.force[c.i] -= f.force;
    p.torque[c.i] -= c.lI*nxFt;
    if (c.j >= 0)
    {
        p.force[c.j] += f.force;
        p.torque[c.j] -= c.lJ*nxFt;
    }
    if (c.prm->rollingFriction > 0.0)
    {
        applyRolling(*c.prm, c.i, c.j, c.rEff, f.normalForce, dt);
    }
}


SUPERDEM_ALWAYS_INLINE void DemSolver::sphereSphereContact
(
    std::size_t i,
    std::size_t j,
    const Eigen::Vector3d& d,
    double distSqr,
    ContactRecord& rec,
    double dt
)
{
    const ParticleState& p = system_.particles();
    ++stats_.candidatePairs;
    const double rI = radiusCache_[i], rJ = radiusCache_[j];
    const double dist = std::sqrt(distSqr);
    const double overlap = rI + rJ - dist;
    if (!(overlap > 0.0)) return;
    ++stats_.particleContacts;
    stats_.maxRelativeOverlap =
        std::max(stats_.maxRelativeOverlap, overlap/std::min(rI, rJ));

    SphereContact c;
    c.i = i;
    c.j = static_cast<long>(j);
    // (equal spheres: the law parameters, R* and m* once per evaluation; a
    // pair never set goes to lawParameters, which throws)
    c.prm = equalSpheres_ && !std::isnan(equalLaw_->youngsModulus)
      ? equalLaw_
      : &lawParameters(p.material[i], p.material[j]);
    c.rEff = equalSpheres_ ? equalREff_ : effectiveRadius(rI, rJ);
    c.mEff = equalSpheres_ ? equalMEff_ : effectiveMass(massCache_[i], massCache_[j]);
    if (!(c.mEff > 0.0)) return;   // two bodies of infinite mass

    // The contact point lies midway between the surfaces on the centre line
    c.n = centreLineNormal(d, dist);
    c.overlap = overlap;
    // Lever arms from the centres to the contact point (i: +lI n, j: -lJ n)
    c.lI = rI - 0.5*overlap;
    c.lJ = rJ - 0.5*overlap;
    // Velocity of j minus that of i at the contact point
    c.uRel = -p.velocity[i] + p.velocity[j] - (c.lI*p.omega[i] + c.lJ*p.omega[j]).cross(c.n);
    sphereLaw(c, rec, dt);
}


SUPERDEM_ALWAYS_INLINE void DemSolver::sphereWallContact
(
    std::size_t i,
    std::size_t w,
    ContactRecord& rec,
    double dt
)
{
    const ParticleState& p = system_.particles();
    const PlaneWall& wall = system_.walls()[w];
    const double rI = radiusCache_[i];
    const double overlap = rI - wall.signedDistance(p.position[i]);
    if (!(overlap > 0.0)) return;
    ++stats_.wallContacts;
    stats_.maxRelativeOverlap = std::max(stats_.maxRelativeOverlap, overlap/rI);

    SphereContact c;
    c.i = i;
    c.j = -1;
    c.prm = &lawParameters(p.material[i], wall.material);
    c.rEff = rI;
    c.mEff = massCache_[i];
    if (!(c.mEff > 0.0)) return;
    c.n = -wall.normal;
    c.overlap = overlap;
    c.lI = rI - 0.5*overlap;
    c.lJ = 0.0;
    c.uRel = -p.velocity[i] - (c.lI*p.omega[i]).cross(c.n);
    sphereLaw(c, rec, dt);
}


void DemSolver::updateLawCache()
{
    const MaterialTable& mt = system_.materials();
    const std::size_t m = mt.size();
    lawCache_.resize(m*m);
    lawCacheMaterials_ = m;
    for (std::size_t a = 0; a < m; ++a)
    {
        for (std::size_t b = 0; b < m; ++b)
        {
            const int ia = static_cast<int>(a), ib = static_cast<int>(b);
            HertzMindlinParameters& prm = lawCache_[a*m + b];
            try
            {
                prm = HertzMindlin::parameters
                (
                    mt.material(ia), mt.material(ib), mt.pair(ia, ib), limitAttraction_
                );
            }
            catch (const std::out_of_range&)
            {
                // Pair never set: NaN marks it; used only if such a contact
                // happens (applyContact throws then)
                prm.youngsModulus = std::numeric_limits<double>::quiet_NaN();
            }
        }
    }
}


void DemSolver::detectPair(ContactTask& t, const std::vector<Eigen::Matrix3d>& rot) const
{
    const ParticleState& p = system_.particles();
    const std::size_t i = t.i, j = t.j;
    const Superquadric& si = system_.particleShape(i);
    const Superquadric& sj = system_.particleShape(j);
    t.narrow = false;
    // Sphere pairs: sphereSphereContact in the serial pass
    if (si.isSphere() && sj.isSphere()) return;
    // Exact cylinder pairs skip the box test: last step's separating axis
    // (one closed-form evaluation) rejects a separated pair faster
    if (narrow_.exactCylinders && si.isCylinder() && sj.isCylinder())
    {
        detectCylinderPair(t);
        return;
    }
    OrientedBox bi, bj;
    bi.centre = p.position[i];
    bi.axes = rot[i];
    bi.halfExtents = si.halfExtents();
    bj.centre = p.position[j];
    bj.axes = rot[j];
    bj.halfExtents = sj.halfExtents();
    t.hint = broad_.lastAxis(t.key);
    t.axis = separatingAxis(bi, bj, t.hint);
    if (t.axis >= 0) return;
    t.geometry = bodyBody(poses_[i], poses_[j], warmNormal(t), narrow_);
    t.narrow = true;
}


// (out of line: inlined, it changes the register use of the sphere loops
// in computeForces and makes them slower)
SUPERDEM_NOINLINE void DemSolver::detectCylinderPair(ContactTask& t) const
{
    t.hint = -1;
    t.axis = -1;
    // (straight to the cylinder path: bodyBody's frame is the generic
    // iteration's)
    buildInPlace
    (
        t.geometry,
        [&]
        {
            return allCylinders_
              ? cylinderCylinder(cylinders_[t.i], cylinders_[t.j], warmNormal(t), narrow_)
              : cylinderCylinder(poses_[t.i], poses_[t.j], warmNormal(t), narrow_);
        }
    );
    t.narrow = true;
}


const Eigen::Vector3d* DemSolver::warmNormal(const ContactTask& t) const
{
    // The history is only read here; it changes in the serial pass
    // (a zero normal: the record was a sphere pair's until a shape changed)
    const ContactRecord& found = pairHistory_.recs[t.index];
    // (three compares: isZero(0.0) makes the absolute values and their
    // maximum first)
    const Eigen::Vector3d& n = found.normal;
    const bool zero = n.x() == 0.0 && n.y() == 0.0 && n.z() == 0.0;
    return live(found) && !zero ? &found.normal : nullptr;
}


// (out of line, as detectCylinderPair)
SUPERDEM_NOINLINE void DemSolver::detectWall(ContactTask& t) const
{
    // Spheres: sphereWallContact in the serial pass
    if (system_.particleShape(t.i).isSphere()) return;
    const PlaneWall& w = system_.walls()[t.j];
    buildInPlace
    (
        t.geometry,
        [&]
        {
            return allCylinders_
              ? cylinderPlane(cylinders_[t.i], w) : bodyPlane(poses_[t.i], w, narrow_);
        }
    );
}


DemSolver::ContactTask DemSolver::makeTask
(
    std::size_t k,
    std::size_t i,
    std::size_t j,
    std::uint64_t key
)
{
    ContactTask t;
    t.i = i;
    t.j = j;
    t.key = key;
    t.index = k;
    t.hint = -1;
    t.axis = -1;
    t.narrow = false;
    return t;
}


void DemSolver::detectQueuedTasks(int nThreads)
{
    // OBB test and narrow phase per task, in parallel: a task writes only
    // itself
    const long nPairs = static_cast<long>(pairTasks_.size());
    const long nWalls = static_cast<long>(wallTasks_.size());
#ifdef _OPENMP
    #pragma omp parallel num_threads(nThreads) if (nPairs + nWalls > 64)
#endif
    {
#ifdef _OPENMP
        #pragma omp for schedule(dynamic, 32) nowait
#endif
        for (long k = 0; k < nPairs; ++k) detectPair(pairTasks_[k], rot_);
#ifdef _OPENMP
        #pragma omp for schedule(dynamic, 32)
#endif
        for (long k = 0; k < nWalls; ++k) detectWall(wallTasks_[k]);
    }
}


inline void DemSolver::finishWallTask
(
    const ContactTask& t,
    bool sphere,
    double dt
)
{
    ContactRecord& rec = wallHistory_.recs[t.index];
    if (sphere)
    {
        sphereWallContact(t.i, t.j, rec, dt);
        return;
    }
    const ContactGeometry& g = t.geometry;
    if (!g.touching) return;
    ++stats_.wallContacts;
    stats_.maxRelativeOverlap = std::max
    (
        stats_.maxRelativeOverlap,
        g.overlap/shapeMinHalfLength_[system_.particles().shape[t.i]]
    );
    applyContact(t, true, rec, dt);
}


void DemSolver::computeForces(double dt)
{
    ParticleState& p = system_.particles();
    stats_ = SolverStatistics();
    updateLawCache();
    const int nThreads = threads();

    ++evaluation_;

    const EvaluationKind kind = prepareEvaluation();
    const bool anyNonSphere = kind.anyNonSphere;
    const bool allFree = kind.allFree;
    const bool allCylinders = kind.allCylinders;
    const std::vector<PlaneWall>& walls = system_.walls();
    broad_.beginStep();

    // Spheres (closed-form geometry and the law in one pass, no task)
    const bool allSpheres = !anyNonSphere;
    auto isSphere = [&](std::size_t i)
    {
        return allSpheres || (!allCylinders && system_.particleShape(i).isSphere());
    };

    // ---- the serial part of a pair task: OBB cache, history, law, sums
    auto finishPair = [&](const ContactTask& t)
    {
        const std::size_t i = t.i, j = t.j;
        ContactRecord& rec = pairHistory_.recs[t.index];
        if (!allCylinders && isSphere(i) && isSphere(j))
        {
            // (d and its square as the candidate loop makes them)
            const Eigen::Vector3d d = p.position[j] - p.position[i];
            sphereSphereContact(i, j, d, d.squaredNorm(), rec, dt);
            return;
        }
        const ContactGeometry& g = t.geometry;
        ++stats_.candidatePairs;
        // (nothing to remember without a separating box axis)
        if (t.axis >= 0) broad_.remember(t.key, t.hint, t.axis);
        if (!t.narrow)
        {
            ++stats_.obbRejected;
            return;
        }
        if (!g.converged) ++stats_.notConverged;
        if (!g.touching)
        {
            // Remember the normal for the warm start, no spring
            rec.normal = g.normal;
            rec.xi.setZero();
            rec.touching = false;
            rec.stamp = evaluation_;
            return;
        }
        ++stats_.particleContacts;
        stats_.maxRelativeOverlap = std::max
        (
            stats_.maxRelativeOverlap,
            g.overlap/std::min(shapeMinHalfLength_[p.shape[i]], shapeMinHalfLength_[p.shape[j]])
        );
        applyContact(t, false, rec, dt);
    };
    auto finishWall = [&](const ContactTask& t)
    {
        finishWallTask(t, isSphere(t.i), dt);
    };
    // One thread: detect and finish each task at once (the same order and
    // the same bits as the parallel path: a task reads only its own
    // history record, which no other task writes). Several: candidates
    // (serial, cheap), detection (parallel), then the serial part in the
    // serial order. All-sphere systems stay fused on any number of threads:
    // their detection is a distance test, cheaper than queueing a task
    const bool fused = nThreads <= 1 || !anyNonSphere;
    pairTasks_.clear();
    wallTasks_.clear();
    // A candidate: detected and finished at once, or queued for detection
    // (spheres too, so that the law runs in the same order)
    auto takePair = [&]
    (
        std::size_t k,
        std::size_t i,
        std::size_t j,
        const Eigen::Vector3d& d,
        double distSqr
    )
    {
        if (!fused)
        {
            pairTasks_.push_back(makeTask(k, i, j, pairKey(i, j)));
        }
        else if (!allCylinders && isSphere(i) && isSphere(j))
        {
            sphereSphereContact(i, j, d, distSqr, pairHistory_.recs[k], dt);
        }
        else
        {
            ContactTask t = makeTask(k, i, j, pairKey(i, j));
            if (allCylinders) detectCylinderPair(t);
            else detectPair(t, rot_);
            finishPair(t);
        }
    };
    auto takeWall = [&](std::size_t k, std::size_t i, std::size_t w)
    {
        if (!fused)
        {
            wallTasks_.push_back(makeTask(k, i, w, wallKey(i, w)));
        }
        else if (isSphere(i))
        {
            sphereWallContact(i, w, wallHistory_.recs[k], dt);
        }
        else
        {
            ContactTask t = makeTask(k, i, w, wallKey(i, w));
            detectWall(t);
            finishWall(t);
        }
    };

    // ---- candidates: bounding spheres overlap
    const std::vector<NeighbourSearch::Pair>& pairs = neighbours_.pairs();
    for (std::size_t k = 0; k < pairs.size(); ++k)
    {
        const std::size_t i = pairs[k].first, j = pairs[k].second;
        if (!allFree && p.mode[i] != MotionMode::Free && p.mode[j] != MotionMode::Free) continue;
        const double rij = rCache_[i] + rCache_[j];
        const Eigen::Vector3d d = p.position[j] - p.position[i];
        const double distSqr = d.squaredNorm();
        if (distSqr > rij*rij) continue;
        takePair(k, i, j, d, distSqr);
    }
    for (std::size_t k = 0; k < wallList_.size(); ++k)
    {
        const std::size_t i = wallList_[k].first, w = wallList_[k].second;
        if (p.mode[i] != MotionMode::Free) continue;
        if (walls[w].signedDistance(p.position[i]) >= rCache_[i]) continue;
        takeWall(k, i, w);
    }

    if (!fused)
    {
        detectQueuedTasks(nThreads);

        // ---- history, law and force sums (serial, in the serial order)
        for (const ContactTask& t : pairTasks_) finishPair(t);
        for (const ContactTask& t : wallTasks_) finishWall(t);
    }

    addLubrication(lubrication_, neighbours_.pairs(), wallList_, system_);
    forcesValid_ = true;
}


void DemSolver::advance(double dt, int nSubSteps)
{
    if (!(dt > 0.0) || !std::isfinite(dt))
    {
        std::ostringstream os;
        os << "DemSolver::advance: time step dt = " << dt << " must be positive";
        throw std::invalid_argument(os.str());
    }
    if (nSubSteps < 1)
    {
        throw std::invalid_argument("DemSolver::advance: nSubSteps must be >= 1");
    }
    ParticleState& p = system_.particles();
    const std::size_t n = p.size();
    const long nl = static_cast<long>(n);
    // Gravity and buoyancy per particle, constant over the sub-steps, and
    // the total loads as totalForce() and totalTorque() make them (the
    // same bits, without a call and a shape lookup per particle and kick)
    // (and which bodies take the isotropic kick and drift: modes and
    // inertias do not change during advance())
    weight_.resize(n);
    isotropic_.resize(n);
    for (std::size_t i = 0; i < n; ++i)
    {
        weight_[i] = netWeight(i);
        isotropic_[i] = Integrator::freeIsotropic(p, i);
    }
    auto force = [&](std::size_t i) -> Eigen::Vector3d
    {
        return p.force[i] + p.externalForce[i] + weight_[i];
    };
    auto torque = [&](std::size_t i) -> Eigen::Vector3d
    {
        return p.torque[i] + p.externalTorque[i];
    };
    for (int s = 0; s < nSubSteps; ++s)
    {
        if (!forcesValid_) computeForces(dt);
        // Per particle and cheap: serial, since every parallel
        // region waits for all threads (see setThreads)
        // Rotations (non-sphere systems): one per particle for the kick
        // and the drift, which returns that of the new orientation for
        // computeForces and the closing kick
        if (rot_.size() == n && n > 0)
        {
            for (long k = 0; k < nl; ++k)
            {
                const std::size_t i = static_cast<std::size_t>(k);
                // (the last step's rotation, unless the orientation was
                // changed from outside since)
                Eigen::Matrix3d& R = rot_[i];
                if (!(rotOrientation_[i].coeffs() == p.orientation[i].coeffs()))
                {
                    R = system_.rotation(i);
                }
                // (the kernels, inlined: no call per particle)
                kickWithRotation(p, i, force(i), torque(i), 0.5*dt, R);
                driftWith(p, i, dt, R);
                rotOrientation_[i] = p.orientation[i];
            }
            rotationsCurrent_ = true;
        }
        else
        {
            for (long k = 0; k < nl; ++k)
            {
                const std::size_t i = static_cast<std::size_t>(k);
                if (isotropic_[i])
                {
                    Integrator::kickIsotropic(p, i, force(i), torque(i), 0.5*dt);
                    Integrator::driftIsotropic(p, i, dt);
                    continue;
                }
                Integrator::kick(p, i, force(i), torque(i), 0.5*dt);
                Integrator::drift(p, i, dt);
            }
        }
        computeForces(dt);
        // (rot_: the rotations of these orientations, when computeForces
        // needed them)
        const bool haveRotations = rot_.size() == n;
        for (long k = 0; k < nl; ++k)
        {
            const std::size_t i = static_cast<std::size_t>(k);
            if (haveRotations)
            {
                kickWithRotation(p, i, force(i), torque(i), 0.5*dt, rot_[i]);
            }
            else if (isotropic_[i])
            {
                Integrator::kickIsotropic(p, i, force(i), torque(i), 0.5*dt);
            }
            else
            {
                Integrator::kick(p, i, force(i), torque(i), 0.5*dt);
            }
        }
        time_ += dt;
    }
}

} // End namespace superDEM
