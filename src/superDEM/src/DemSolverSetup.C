// DemSolver: construction, settings, external loads and energy (see DemSolver.H)

#include "superDEM/DemSolver.H"

#include <cmath>
#include <stdexcept>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace superDEM
{

DemSolver::DemSolver()
:
    // (from 1: the first evaluation is 2, so a fresh record, stamp 0, is
    // never live)
    evaluation_(1),
    system_(),
    gravity_(Eigen::Vector3d::Zero()),
    fluidDensity_(0.0),
    limitAttraction_(false),
    historyAligned_(false),
    stats_(),
    forcesValid_(false),
    time_(0.0),
    skin_(0.0),
    wallsBuilt_(0),
    lawCacheMaterials_(0),
    threads_(0),
    rotationsCurrent_(false),
    allCylinders_(false)
{}


int DemSolver::threads() const
{
#ifdef _OPENMP
    if (threads_ > 0) return threads_;
    return std::getenv("OMP_NUM_THREADS") ? omp_get_max_threads() : 1;
#else
    return 1;
#endif
}


DemSolver::DemSolver(const ParticleSystem& system)
:
    DemSolver()
{
    system_ = system;
}


void DemSolver::setFluidDensity(double rho)
{
    if (!(rho >= 0.0) || !std::isfinite(rho))
    {
        throw std::invalid_argument("DemSolver: fluid density must be >= 0");
    }
    fluidDensity_ = rho;
}


void DemSolver::setExternalForceTorque
(
    std::size_t i,
    const Eigen::Vector3d& F,
    const Eigen::Vector3d& T
)
{
    ParticleState& p = system_.particles();
    if (i >= p.size()) throw std::out_of_range("DemSolver: particle index out of range");
    p.externalForce[i] = F;
    p.externalTorque[i] = T;
}


void DemSolver::setLubrication(const LubricationSettings& s)
{
    s.check();
    lubrication_ = s;
    // (the lists reach further: build them again)
    xBuild_.clear();
    forcesValid_ = false;
}


double DemSolver::lubricationReach() const
{
    return lubrication_.active() ? lubrication_.cutoff : 0.0;
}


void DemSolver::clearExternalLoads()
{
    ParticleState& p = system_.particles();
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        p.externalForce[i].setZero();
        p.externalTorque[i].setZero();
    }
}


void DemSolver::setPrescribedMotion
(
    std::size_t i,
    const Eigen::Vector3d& v,
    const Eigen::Vector3d& omega
)
{
    ParticleState& p = system_.particles();
    if (i >= p.size()) throw std::out_of_range("DemSolver: particle index out of range");
    p.prescribedVelocity[i] = v;
    p.prescribedOmega[i] = omega;
}


Eigen::Vector3d DemSolver::netWeight(std::size_t i) const
{
    const double V = system_.particleShape(i).volume();
    return (system_.particles().mass[i] - fluidDensity_*V)*gravity_;
}


Eigen::Vector3d DemSolver::totalForce(std::size_t i) const
{
    const ParticleState& p = system_.particles();
    return p.force[i] + p.externalForce[i] + netWeight(i);
}


Eigen::Vector3d DemSolver::totalTorque(std::size_t i) const
{
    const ParticleState& p = system_.particles();
    return p.torque[i] + p.externalTorque[i];
}


double DemSolver::contactRadius(const Superquadric& s)
{
    return s.isSphere() ? s.a() : 0.5*s.volumeEquivalentDiameter();
}


double DemSolver::contactRadius(std::size_t i) const
{
    return contactRadius(system_.particleShape(i));
}


double DemSolver::potentialEnergy() const
{
    const ParticleState& p = system_.particles();
    double e = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        if (p.mode[i] != MotionMode::Free) continue;
        const double V = system_.particleShape(i).volume();
        e -= (p.mass[i] - fluidDensity_*V)*gravity_.dot(p.position[i]);
    }
    return e;
}

} // End namespace superDEM
