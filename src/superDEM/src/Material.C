// Material table and derived contact quantities (see Material.H)

#include "superDEM/Material.H"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace superDEM
{

int MaterialTable::addMaterial(const Material& m)
{
    std::ostringstream os;
    if (!(m.density > 0.0) || !std::isfinite(m.density))
    {
        os << "Material: density = " << m.density << " must be positive";
    }
    else if (!(m.youngsModulus > 0.0) || !std::isfinite(m.youngsModulus))
    {
        os << "Material: Young's modulus = " << m.youngsModulus << " must be positive";
    }
    else if (!(m.poissonRatio > -1.0 && m.poissonRatio < 0.5))
    {
        os << "Material: Poisson's ratio = " << m.poissonRatio << " outside (-1, 0.5)";
    }
    if (!os.str().empty()) throw std::invalid_argument(os.str());

    materials_.push_back(m);
    const std::size_t n = materials_.size();
    pairs_.resize(n*(n + 1)/2);
    pairSet_.resize(n*(n + 1)/2, 0);
    return static_cast<int>(n - 1);
}


std::size_t MaterialTable::pairIndex(int i, int j)
{
    const std::size_t lo = static_cast<std::size_t>(i < j ? i : j);
    const std::size_t hi = static_cast<std::size_t>(i < j ? j : i);
    return hi*(hi + 1)/2 + lo;
}


void MaterialTable::setPair
(
    int i,
    int j,
    double restitution,
    double friction,
    double rollingFriction
)
{
    material(i);
    material(j);
    if (!(restitution > 0.0 && restitution <= 1.0))
    {
        std::ostringstream os;
        os << "MaterialTable: restitution = " << restitution << " outside (0, 1]";
        throw std::invalid_argument(os.str());
    }
    if (!(friction >= 0.0) || !std::isfinite(friction))
    {
        std::ostringstream os;
        os << "MaterialTable: friction = " << friction << " must be >= 0";
        throw std::invalid_argument(os.str());
    }
    if (!(rollingFriction >= 0.0) || !std::isfinite(rollingFriction))
    {
        std::ostringstream os;
        os << "MaterialTable: rolling friction = " << rollingFriction << " must be >= 0";
        throw std::invalid_argument(os.str());
    }
    const std::size_t k = pairIndex(i, j);
    pairs_[k] = PairProperties(restitution, friction, rollingFriction);
    pairSet_[k] = 1;
}


const Material& MaterialTable::material(int i) const
{
    if (i < 0 || static_cast<std::size_t>(i) >= materials_.size())
    {
        std::ostringstream os;
        os << "MaterialTable: material index " << i << " out of range [0, "
           << materials_.size() << ")";
        throw std::out_of_range(os.str());
    }
    return materials_[i];
}


const PairProperties& MaterialTable::pair(int i, int j) const
{
    material(i);
    material(j);
    const std::size_t k = pairIndex(i, j);
    if (!pairSet_[k])
    {
        std::ostringstream os;
        os << "MaterialTable: restitution/friction for material pair (" << i
           << ", " << j << ") not set";
        throw std::out_of_range(os.str());
    }
    return pairs_[k];
}


double effectiveYoungsModulus(const Material& m1, const Material& m2)
{
    return 1.0/((1.0 - m1.poissonRatio*m1.poissonRatio)/m1.youngsModulus
              + (1.0 - m2.poissonRatio*m2.poissonRatio)/m2.youngsModulus);
}


double effectiveShearModulus(const Material& m1, const Material& m2)
{
    return 1.0/(2.0*(2.0 - m1.poissonRatio)*(1.0 + m1.poissonRatio)/m1.youngsModulus
              + 2.0*(2.0 - m2.poissonRatio)*(1.0 + m2.poissonRatio)/m2.youngsModulus);
}


double dampingRatioFromRestitution(double e)
{
    const double pi = 3.14159265358979323846;
    if (e >= 1.0) return 0.0;
    const double l = std::log(e);
    return l/std::sqrt(l*l + pi*pi);
}


double rayleighTime(double radius, const Material& m)
{
    const double pi = 3.14159265358979323846;
    return pi*radius*std::sqrt(m.density/m.shearModulus())
        /(0.1631*m.poissonRatio + 0.8766);
}


double hertzContactTime(double mEff, double rEff, double eEff, double v)
{
    return 2.87*std::pow(mEff*mEff/(rEff*eEff*eEff*v), 0.2);
}


double hertzMaxOverlap(double mEff, double rEff, double eEff, double v)
{
    return std::pow(15.0*mEff*v*v/(16.0*eEff*std::sqrt(rEff)), 0.4);
}

} // End namespace superDEM
