// DemSolver: the recommended DEM time step (see DemSolver.H)

#include "superDEM/DemSolver.H"
#include "DemSolverDetail.H"

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace superDEM
{

using detail::minHalfLength;

TimeStepReport DemSolver::timeStep(double impactSpeed) const
{
    const ParticleState& p = system_.particles();
    if (p.size() == 0) throw std::logic_error("DemSolver::timeStep: no particles");
    if (!(impactSpeed > 0.0)) throw std::invalid_argument("DemSolver::timeStep: impact speed must be > 0");
    const MaterialTable& mt = system_.materials();
    TimeStepReport r;
    r.rayleigh = std::numeric_limits<double>::max();
    r.hertz = std::numeric_limits<double>::max();
    r.relativeOverlap = 0.0;
    r.particle = 0;
    double best = std::numeric_limits<double>::max();
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        const Superquadric& s = system_.particleShape(i);
        const Material& m = mt.material(p.material[i]);
        const double R = contactRadius(i);
        const double hMin = minHalfLength(s);
        const double rayleigh = rayleighTime(hMin, m);
        r.rayleigh = std::min(r.rayleigh, rayleigh);

        // particle-particle (identical partner) and particle-wall
        const double Epp = effectiveYoungsModulus(m, m);
        double hertz = hertzContactTime(0.5*p.mass[i], 0.5*R, Epp, impactSpeed);
        r.relativeOverlap = std::max(r.relativeOverlap,
            hertzMaxOverlap(0.5*p.mass[i], 0.5*R, Epp, impactSpeed)/hMin);
        for (const PlaneWall& w : system_.walls())
        {
            const double Epw = effectiveYoungsModulus(m, mt.material(w.material));
            hertz = std::min(hertz, hertzContactTime(p.mass[i], R, Epw, impactSpeed));
            r.relativeOverlap = std::max(r.relativeOverlap,
                hertzMaxOverlap(p.mass[i], R, Epw, impactSpeed)/hMin);
        }
        r.hertz = std::min(r.hertz, hertz);
        const double step = std::min(0.2*rayleigh, hertz/50.0);
        if (step < best)
        {
            best = step;
            r.particle = i;
        }
    }
    // (the damping of a lubricated gap is integrated explicitly: stable
    // below twice its time scale)
    r.lubrication = lubricationTimeScale(lubrication_, system_);
    r.recommended = std::min(std::min(0.2*r.rayleigh, r.hertz/50.0), r.lubrication);
    return r;
}


double DemSolver::recommendedTimeStep(double impactSpeed) const
{
    return timeStep(impactSpeed).recommended;
}

} // End namespace superDEM
