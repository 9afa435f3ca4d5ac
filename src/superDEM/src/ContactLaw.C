// Hertz-Mindlin contact law (see ContactLaw.H)

#include "superDEM/ContactLaw.H"
#include "HertzMindlinForce.H"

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
    return rollingResistance(muR, rEff, normalForce, omegaRel, iEff, dt);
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
    return hertzMindlinForce(prm, n, delta, uRel, rEff, mEff, dt, xi);
}

} // End namespace superDEM
