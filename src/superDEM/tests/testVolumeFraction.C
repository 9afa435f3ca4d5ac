// Covered volume of tetrahedra and of a hex grid by a level set
// (the immersed-boundary volume fraction, ibm/VolumeFraction.H)

#include "superDEM/Superquadric.H"
#include "superDEM/ibm/VolumeFraction.H"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

using Eigen::Vector3d;
using namespace superDEM;

namespace
{

const Vector3d O(0, 0, 0), X(1, 0, 0), Y(0, 1, 0), Z(0, 0, 1);

// Covered volume of a cubic grid of spacing h (each cube as 24 tets of
// cell centre, face centre and two face corners, as on the OpenFOAM side)
template<class LevelSet>
double gridCoveredVolume(const LevelSet& ls, double R, double h, int depth)
{
    const int N = int(std::ceil(R/h)) + 2;
    double V = 0;
    for (int i = -N; i < N; ++i)
    for (int j = -N; j < N; ++j)
    for (int k = -N; k < N; ++k)
    {
        const Vector3d cc((i + 0.5)*h, (j + 0.5)*h, (k + 0.5)*h);
        for (int ax = 0; ax < 3; ++ax)
        for (int s = -1; s <= 1; s += 2)
        {
            const int a1 = (ax + 1) % 3, a2 = (ax + 2) % 3;
            Vector3d fc = cc;
            fc[ax] += 0.5*s*h;
            const int uv[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
            Vector3d p[4];
            for (int q = 0; q < 4; ++q)
            {
                p[q] = fc;
                p[q][a1] += 0.5*uv[q][0]*h;
                p[q][a2] += 0.5*uv[q][1]*h;
            }
            for (int q = 0; q < 4; ++q)
            {
                V += tetCoveredVolume
                (
                    cc, fc, p[q], p[(q + 1) % 4], ls,
                    VolumeFractionControls(depth, 1.0)
                );
            }
        }
    }
    return V;
}

} // End anonymous namespace


TEST(VolumeFraction, LinearLevelSetIsExact)
{
    // Plane x + y + z = s cuts the unit corner tet: negative part is the
    // corner tet of size s (fraction s^3) for s < 1
    for (double s : {0.1, 0.37, 0.5, 0.9})
    {
        const double phi[4] = {-s, 1 - s, 1 - s, 1 - s};
        EXPECT_NEAR(linearTetNegativeFraction(phi), s*s*s, 1e-14);
        const double flipped[4] = {s, s - 1, s - 1, s - 1};
        EXPECT_NEAR(linearTetNegativeFraction(flipped), 1 - s*s*s, 1e-14);
    }
    // Two negative vertices: plane x + y = 1/2 ... fraction by symmetry
    // phi = x - 1/2 over the unit corner tet: negative part 1 - (1/2)^3
    const double phi2[4] = {-0.5, 0.5, -0.5, -0.5};
    EXPECT_NEAR(linearTetNegativeFraction(phi2), 1 - 0.125, 1e-14);
    // Two and two, with coincident values: phi = x + y - 1/2; the level-0
    // recursion must return exactly the linear formula
    const double phi3[4] = {-0.5, 0.5, 0.5, -0.5};
    const auto lin = [](const Vector3d& x) { return x(0) + x(1) - 0.5; };
    const double deep = tetCoveredVolume
    (
        O, X, Y, Z, lin, VolumeFractionControls(0, 0)
    );
    EXPECT_NEAR(deep, linearTetNegativeFraction(phi3)/6.0, 1e-15);
    // Exact: x + y of a uniform point in the tet is Beta(2, 2), so
    // P(x + y < 1/2) = 1/2
    EXPECT_NEAR(linearTetNegativeFraction(phi3), 0.5, 1e-14);
    // and a generic (distinct values) case: phi = x + 2y + 3z - 1 has one
    // negative vertex: fraction (1/1)(1/2)(1/3) = 1/6
    const double phi4[4] = {-1, 0, 1, 2};
    EXPECT_NEAR(linearTetNegativeFraction(phi4), 1.0/6.0, 1e-14);
}


TEST(VolumeFraction, SphereOnGridIsSecondOrder)
{
    const Superquadric sphere = Superquadric::sphere(0.5);
    const Vector3d c(0.013, 0.021, -0.017);
    const auto ls = [&](const Vector3d& x) { return sphere.radialDistance(x - c); };
    const double exact = sphere.volume();

    const double e8 = gridCoveredVolume(ls, 0.5, 1.0/8, 2)/exact - 1;
    const double e16 = gridCoveredVolume(ls, 0.5, 1.0/16, 2)/exact - 1;
    // measured: -8.9e-4 at D/dx = 8, -2.2e-4 at 16
    EXPECT_LT(std::abs(e8), 1.5e-3);
    EXPECT_NEAR(e8/e16, 4.0, 0.4);
}


TEST(VolumeFraction, HarmonicLevelSetNeedsNoRefinement)
{
    // Cell-sized tetrahedra (depth 0) at D/dx = 4, over offsets of the
    // centre in the cell (a Halton sequence and the two symmetric
    // positions, where grid points fall on the surface): the radial
    // distance's linear interpolation loses a few per cent of the volume,
    // the harmonic level set's error is a fraction of that
    const Superquadric sphere = Superquadric::sphere(0.5);
    const double h = 0.25, exact = sphere.volume();
    const auto halton = [](int i, int base)
    {
        double f = 1, r = 0;
        for (; i > 0; i /= base) { f /= base; r += f*(i % base); }
        return r;
    };
    std::vector<Vector3d> offsets{Vector3d::Zero(), Vector3d::Constant(0.5*h)};
    for (int i = 1; i <= 10; ++i)
    {
        offsets.push_back(h*Vector3d(halton(i, 2), halton(i, 3), halton(i, 5)));
    }
    double meanRadial = 0, meanHarmonic = 0, worstHarmonic = 0;
    for (const Vector3d& c : offsets)
    {
        const auto radial = [&](const Vector3d& x) { return sphere.radialDistance(x - c); };
        const auto harmonic = [&](const Vector3d& x) { return sphere.harmonicLevelSet(x - c); };
        const double eR = gridCoveredVolume(radial, 0.5, h, 0)/exact - 1;
        const double eH = gridCoveredVolume(harmonic, 0.5, h, 0)/exact - 1;
        meanRadial += eR/offsets.size();
        meanHarmonic += eH/offsets.size();
        worstHarmonic = std::max(worstHarmonic, std::abs(eH));
    }
    EXPECT_LT(meanRadial, -0.03);
    EXPECT_LT(std::abs(meanHarmonic), 5e-3);
    EXPECT_LT(worstHarmonic, 0.02);

    // Flat faces, an ellipsoid and the beds' cylinder (sharp rims), turned:
    // within 1.5 %
    const Eigen::Matrix3d R =
        Eigen::AngleAxisd(0.6, Vector3d(1, 2, 3).normalized()).toRotationMatrix();
    for (const Superquadric& s :
        {Superquadric(0.5, 0.5, 0.5, 0.2, 1.0), Superquadric(0.35, 0.35, 0.7, 1.0, 1.0),
         Superquadric(0.437, 0.437, 0.4365, 1e-4, 1.0)})
    {
        const auto harmonic = [&](const Vector3d& x) { return s.harmonicLevelSet(R.transpose()*x); };
        EXPECT_NEAR(gridCoveredVolume(harmonic, s.boundingRadius(), 0.25, 0)/s.volume(), 1.0, 1.5e-2);
    }
}


TEST(VolumeFraction, CylinderLikeSuperquadricOnGrid)
{
    // eps1 = 1e-4: flat ends and sharp rims; D_eq ~ 1 at D/dx = 8
    const Superquadric cyl(0.437, 0.437, 0.4365, 1e-4, 1);
    const Eigen::Matrix3d R =
        Eigen::AngleAxisd(0.6, Vector3d(1, 2, 3).normalized()).toRotationMatrix();
    const auto ls = [&](const Vector3d& x) { return cyl.radialDistance(R.transpose()*x); };
    const double V = gridCoveredVolume(ls, cyl.boundingRadius(), 1.0/8, 2);
    EXPECT_NEAR(V/cyl.volume(), 1.0, 5e-3);
}


TEST(VolumeFraction, RigidBodyVelocity)
{
    const Vector3d u = rigidBodyVelocity
    (
        Vector3d(1, 0, 0), Vector3d(0, 0, 2), Vector3d(1, 1, 1), Vector3d(2, 1, 1)
    );
    EXPECT_NEAR((u - Vector3d(1, 2, 0)).norm(), 0, 1e-15);
}
