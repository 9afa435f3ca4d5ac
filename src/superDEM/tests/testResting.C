// A triaxial ellipsoid and a flat cylinder-like disc (eps1 = 0.05) dropped
// tilted onto a plane settle in their stable orientation and stay at rest
// without energy gain (1e5 steps in total per particle).

#include "superDEM/DemSolver.H"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

using namespace superDEM;
using Eigen::Vector3d;

namespace
{

struct Result
{
    Eigen::Matrix3d R;
    double maxGain;       // max (E - E_settled) over the rest phase [J]
    double maxKinetic;    // max kinetic energy over the rest phase [J]
    double energyScale;   // m g (smallest half-length) [J]
    double height;
};

Result dropAndRest
(
    const Superquadric& shape, const Eigen::Quaterniond& q0, int nSettle, int nRest, double muR
)
{
    DemSolver dem;
    ParticleSystem& ps = dem.system();
    const int sh = ps.addShape(shape);
    const int mat = ps.materials().addMaterial(Material(708.5, 1e7, 0.3));
    ps.materials().setPair(mat, mat, 0.5, 0.3, muR);
    ps.addWall(PlaneWall(Vector3d::Zero(), Vector3d::UnitZ(), mat));
    ps.addParticle(sh, mat, Vector3d(0, 0, shape.boundingRadius() + 0.5e-3), q0);
    dem.setGravity(Vector3d(0, 0, -9.81));
    const double dt = dem.recommendedTimeStep(0.5);
    dem.advance(dt, nSettle);

    Result r;
    const double m = ps.particles().mass[0];
    r.energyScale = m*9.81*std::min(shape.a(), std::min(shape.b(), shape.c()));
    const double E0 = ps.kineticEnergy() + dem.potentialEnergy();
    r.maxGain = -1e300;
    r.maxKinetic = 0.0;
    for (int k = 0; k < nRest; ++k)
    {
        dem.advance(dt, 1);
        const double ke = ps.kineticEnergy();
        r.maxGain = std::max(r.maxGain, ke + dem.potentialEnergy() - E0);
        r.maxKinetic = std::max(r.maxKinetic, ke);
        EXPECT_TRUE(ps.particles().position[0].allFinite());
    }
    r.R = ps.rotation(0);
    r.height = ps.particles().position[0].z();
    return r;
}

} // anonymous namespace


TEST(Resting, TriaxialEllipsoidSettlesShortAxisVertical)
{
    const Superquadric ell(1e-3, 1.5e-3, 2.5e-3, 1.0, 1.0);
    const Eigen::Quaterniond q0(Eigen::AngleAxisd(0.7, Vector3d(1, 1, 0.2).normalized()));
    const Result r = dropAndRest(ell, q0, 60000, 40000, 0.05);
    std::printf("ellipsoid: |a-axis . z| = %.6f, height/a = %.5f, max gain %.3e mga, max KE %.3e mga\n",
                std::abs(r.R.col(0).z()), r.height/1e-3, r.maxGain/r.energyScale, r.maxKinetic/r.energyScale);
    EXPECT_GT(std::abs(r.R.col(0).z()), 0.999);          // shortest axis vertical
    EXPECT_NEAR(r.height/1e-3, 1.0, 0.02);               // resting on its flattest side
    EXPECT_LT(r.maxGain, 1e-6*r.energyScale);            // no energy gain
    EXPECT_LT(r.maxKinetic, 1e-6*r.energyScale);         // at rest
}


TEST(Resting, FlatDiscSettlesFaceDown)
{
    const Superquadric disc(3e-3, 3e-3, 1e-3, 0.05, 1.0);
    const Eigen::Quaterniond q0(Eigen::AngleAxisd(0.35, Vector3d(1, 0.3, 0).normalized()));
    const Result r = dropAndRest(disc, q0, 60000, 40000, 0.05);
    std::printf("disc: |axis . z| = %.6f, height/c = %.5f, max gain %.3e mgc, max KE %.3e mgc\n",
                std::abs(r.R.col(2).z()), r.height/1e-3, r.maxGain/r.energyScale, r.maxKinetic/r.energyScale);
    EXPECT_GT(std::abs(r.R.col(2).z()), 0.999);          // symmetry axis vertical: face down
    EXPECT_NEAR(r.height/1e-3, 1.0, 0.02);
    EXPECT_LT(r.maxGain, 1e-6*r.energyScale);
    EXPECT_LT(r.maxKinetic, 1e-6*r.energyScale);
}


// The bed cylinder (eps1 = 1e-4: the exact cylinder path) lying and
// standing: dropped slightly tilted, it settles on its side / its face and
// stays at rest. Lying, the wall contact point is the middle of the
// contact line (a round-off axial tilt no longer moves it to an end).
TEST(Resting, BedCylinderLyingStaysLying)
{
    const Superquadric cyl(3.05e-3, 3.05e-3, 3.1e-3, 1e-4, 1.0);
    ASSERT_TRUE(cyl.isCylinder());
    const Eigen::Quaterniond q0
    (
        Eigen::AngleAxisd(0.03, Vector3d(0.2, 1, 0).normalized())
       *Eigen::AngleAxisd(0.5*3.14159265358979323846, Vector3d::UnitX())
    );
    const Result r = dropAndRest(cyl, q0, 60000, 40000, 0.05);
    std::printf("lying cylinder: |axis . z| = %.2e, height/r = %.5f, max gain %.3e mgr, max KE %.3e mgr\n",
                std::abs(r.R.col(2).z()), r.height/3.05e-3, r.maxGain/r.energyScale, r.maxKinetic/r.energyScale);
    EXPECT_LT(std::abs(r.R.col(2).z()), 1e-3);           // axis horizontal
    EXPECT_NEAR(r.height/3.05e-3, 1.0, 0.02);             // on its side
    EXPECT_LT(r.maxGain, 1e-6*r.energyScale);
    EXPECT_LT(r.maxKinetic, 1e-6*r.energyScale);
}


TEST(Resting, BedCylinderStandingStaysStanding)
{
    const Superquadric cyl(3.05e-3, 3.05e-3, 3.1e-3, 1e-4, 1.0);
    const Eigen::Quaterniond q0(Eigen::AngleAxisd(0.1, Vector3d(1, 0.3, 0).normalized()));
    const Result r = dropAndRest(cyl, q0, 60000, 40000, 0.05);
    std::printf("standing cylinder: |axis . z| = %.6f, height/c = %.5f, max gain %.3e mgr, max KE %.3e mgr\n",
                std::abs(r.R.col(2).z()), r.height/3.1e-3, r.maxGain/r.energyScale, r.maxKinetic/r.energyScale);
    EXPECT_GT(std::abs(r.R.col(2).z()), 0.999);           // face down
    EXPECT_NEAR(r.height/3.1e-3, 1.0, 0.02);
    EXPECT_LT(r.maxGain, 1e-6*r.energyScale);
    EXPECT_LT(r.maxKinetic, 1e-6*r.energyScale);
}
