// Hertz-Mindlin contact law (see ContactLaw.H)

#include "superDEM/ContactLaw.H"

#include <algorithm>
#include <cmath>

namespace superDEM
{

namespace
{
const double sqrt5over6 = std::sqrt(5.0/6.0);
}


HertzMindlinParameters HertzMindlin::parameters
(
    const Material& a,
    const Material& b,
    const PairProperties& pair,
    bool limitAttraction
)
{
    HertzMindlinParameters p;
    p.youngsModulus = effectiveYoungsModulus(a, b);
    p.shearModulus = effectiveShearModulus(a, b);
    p.beta = dampingRatioFromRestitution(pair.restitution);
    p.friction = pair.friction;
    p.rollingFriction = pair.rollingFriction;
    p.limitAttraction = limitAttraction;
    p.normalStiffness = 2.0*p.youngsModulus;
    p.tangentialStiffness = 8.0*p.shearModulus;
    p.normalDamping = -2.0*sqrt5over6*p.beta*std::sqrt(p.normalStiffness);
    p.dampingRatio = std::sqrt(p.tangentialStiffness/p.normalStiffness);
    return p;
}


Eigen::Vector3d HertzMindlin::rollingTorque
(
    double muR,
    double rEff,
    double normalForce,
    const Eigen::Vector3d& omegaRel,
    double iEff,
    double dt
)
{
    const double w = omegaRel.norm();
    if (!(muR > 0.0) || !(normalForce > 0.0) || !(w > 0.0)) return Eigen::Vector3d::Zero();
    const double mag = std::min(muR*rEff*normalForce, iEff*w/dt);
    return -mag/w*omegaRel;
}


double HertzMindlin::hertzForce(double eEff, double rEff, double delta)
{
    return 4.0/3.0*eEff*std::sqrt(rEff)*delta*std::sqrt(delta);
}


double HertzMindlin::normalDamping
(
    double beta, double eEff, double rEff, double mEff, double delta
)
{
    const double Sn = 2.0*eEff*std::sqrt(rEff*delta);
    return -2.0*sqrt5over6*beta*std::sqrt(Sn*mEff);
}


ContactForce HertzMindlin::force
(
    const HertzMindlinParameters& prm,
    const Eigen::Vector3d& n,
    double delta,
    const Eigen::Vector3d& uRel,
    double rEff,
    double mEff,
    double dt,
    Eigen::Vector3d& xi
)
{
    ContactForce out;
    const double sqrtRd = std::sqrt(rEff*delta);
    const double Sn = prm.normalStiffness*sqrtRd;
    const double St = prm.tangentialStiffness*sqrtRd;
    // eta_t = eta_n sqrt(St/Sn), and St/Sn is constant per material pair
    const double etaN = prm.normalDamping*std::sqrt(sqrtRd*mEff);
    const double etaT = prm.dampingRatio*etaN;

    const double un = uRel.dot(n);
    const Eigen::Vector3d ut = uRel - un*n;

    // Elastic part 4/3 E* sqrt(R*) delta^1.5 = (2/3) S_n delta (= hertzForce)
    double Fn = (2.0/3.0)*Sn*delta - etaN*un;
    if (prm.limitAttraction && Fn < 0.0) Fn = 0.0;

    // Keep the spring in the current tangent plane, preserving its length
    const double len0Sqr = xi.squaredNorm();
    if (len0Sqr > 0.0)
    {
        xi -= xi.dot(n)*n;
        const double len1Sqr = xi.squaredNorm();
        if (len1Sqr > 0.0) xi *= std::sqrt(len0Sqr/len1Sqr);
    }
    xi += dt*ut;

    Eigen::Vector3d Ft = -St*xi - etaT*ut;
    // Coulomb cap on the repulsive part only: an attractive (damping-
    // dominated) normal force at the end of a contact carries no friction
    const double cap = prm.friction*std::max(Fn, 0.0);
    const double ftSqr = Ft.squaredNorm();
    out.sliding = false;
    if (ftSqr > cap*cap)
    {
        Ft *= cap/std::sqrt(ftSqr);
        xi = (St > 0.0) ? Eigen::Vector3d(-(Ft + etaT*ut)/St) : Eigen::Vector3d::Zero();
        out.sliding = true;
    }

    out.normalForce = Fn;
    out.tangentialForce = Ft;
    out.force = Fn*n + Ft;
    return out;
}

} // End namespace superDEM
