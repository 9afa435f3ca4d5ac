/*---------------------------------------------------------------------------*\
Class
    superDEM::MaterialTable

Description
    Material data (density, Young's modulus, Poisson's ratio) per material
    type and interaction data (restitution, friction) per unordered pair of
    types, stored once (packed upper triangle, symmetric by construction).
    Quantities derived from them (effective moduli, damping ratio from the
    restitution coefficient, Rayleigh and Hertz time scales) are computed by
    the named free functions below, never inline in a kernel.

Usage
    superDEM::MaterialTable mt;
    int glass = mt.addMaterial(superDEM::Material(772.5, 1e7, 0.3));
    int wall  = mt.addMaterial(superDEM::Material(2500.0, 1e7, 0.3));
    mt.setPair(glass, glass, 0.5, 0.4);   // restitution, friction (p-p)
    mt.setPair(glass, wall,  0.5, 0.3);   // (p-w), table 2 of Wang 2025

SourceFiles
    Material.C

\*---------------------------------------------------------------------------*/

#ifndef superDEM_Material_H
#define superDEM_Material_H

#include <cmath>
#include <cstddef>
#include <vector>

namespace superDEM
{

//- Bulk properties of one material type
struct Material
{
    //- Density [kg/m^3]
    double density;
    //- Young's modulus [Pa]
    double youngsModulus;
    //- Poisson's ratio [-]
    double poissonRatio;

    Material(double rho = 1000.0, double E = 1e7, double nu = 0.3)
    :
        density(rho), youngsModulus(E), poissonRatio(nu)
    {}

    //- Shear modulus E/(2(1+nu))
    double shearModulus() const
    {
        return youngsModulus/(2.0*(1.0 + poissonRatio));
    }
};


//- Interaction properties of an unordered pair of material types
struct PairProperties
{
    //- Normal coefficient of restitution in (0, 1]
    double restitution;
    //- Coulomb friction coefficient >= 0
    double friction;
    //- Rolling-resistance coefficient >= 0 (0: none, as in the paper)
    double rollingFriction;

    PairProperties(double e = 0.5, double mu = 0.4, double muR = 0.0)
    :
        restitution(e), friction(mu), rollingFriction(muR)
    {}
};


class MaterialTable
{
public:

    //- Add a material type (validated), returns its index
    int addMaterial(const Material& m);

    //- Set restitution, friction and (optional) rolling friction for the
    //  pair (i, j) == (j, i)
    void setPair
    (
        int i,
        int j,
        double restitution,
        double friction,
        double rollingFriction = 0.0
    );

    //- Material i (throws std::out_of_range)
    const Material& material(int i) const;

    //- Pair properties (throws std::out_of_range if never set)
    const PairProperties& pair(int i, int j) const;

    //- Number of material types
    std::size_t size() const { return materials_.size(); }

private:

    //- Packed upper-triangle index of (min, max)
    static std::size_t pairIndex(int i, int j);

    std::vector<Material> materials_;
    std::vector<PairProperties> pairs_;
    std::vector<char> pairSet_;
};


// Derived quantities (named helpers)

//- E* = 1/((1-nu1^2)/E1 + (1-nu2^2)/E2)
double effectiveYoungsModulus(const Material& m1, const Material& m2);

//- G* = 1/(2(2-nu1)(1+nu1)/E1 + 2(2-nu2)(1+nu2)/E2)  (Mindlin)
double effectiveShearModulus(const Material& m1, const Material& m2);

//- R* = R1 R2/(R1 + R2); a non-positive R2 means a plane (R* = R1)
//  (inline: once per contact and step)
inline double effectiveRadius(double r1, double r2)
{
    if (!(r2 > 0.0)) return r1;
    if (!(r1 > 0.0)) return r2;
    return r1*r2/(r1 + r2);
}

//- m* = m1 m2/(m1 + m2); a non-positive m means infinite mass
inline double effectiveMass(double m1, double m2)
{
    if (!(m2 > 0.0) || std::isinf(m2)) return m1;
    if (!(m1 > 0.0) || std::isinf(m1)) return m2;
    return m1*m2/(m1 + m2);
}

//- beta = ln e / sqrt(ln^2 e + pi^2)  (Tsuji; zero for e = 1)
double dampingRatioFromRestitution(double restitution);

//- Rayleigh wave time pi R sqrt(rho/G)/(0.1631 nu + 0.8766)
double rayleighTime(double radius, const Material& m);

//- Hertz contact duration 2.87 (m*^2/(R* E*^2 v))^(1/5) at impact speed v
double hertzContactTime(double mEff, double rEff, double eEff, double impactSpeed);

//- Peak Hertz overlap (15 m* v^2/(16 E* sqrt(R*)))^(2/5) without damping
double hertzMaxOverlap(double mEff, double rEff, double eEff, double impactSpeed);

} // End namespace superDEM

#endif
