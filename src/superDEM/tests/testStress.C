// Stress: extreme shapes hitting a wall and each other at 10 m/s with the
// reported time step, and a mixed 1000-particle pour into a box.

#include "superDEM/DemSolver.H"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <stdexcept>

using namespace superDEM;
using Eigen::Vector3d;

TEST(Stress, ExtremeShapesHitWallAt10mps)
{
    const double epss[] = {1e-4, 0.1, 0.5, 1.0, 2.0};
    const double ars[] = {1.0, 3.0, 10.0};
    std::mt19937 gen(1);
    std::normal_distribution<double> nd;
    double worstOverlap = 0.0;
    int cases = 0;
    for (double e : epss)
    {
        for (double ar : ars)
        {
            for (int variant = 0; variant < 2; ++variant)
            {
                const double c = 3.6e-3, a = c/ar;
                const Superquadric s(a, a, c, e, variant == 0 ? e : 1.0);
                DemSolver dem;
                ParticleSystem& ps = dem.system();
                const int sh = ps.addShape(s);
                const int m = ps.materials().addMaterial(Material(708.5, 1e7, 0.3));
                ps.materials().setPair(m, m, 0.5, 0.3);
                ps.addWall(PlaneWall(Vector3d::Zero(), Vector3d::UnitZ(), m));
                const Eigen::Quaterniond q(nd(gen), nd(gen), nd(gen), nd(gen));
                ps.addParticle(sh, m, Vector3d(0, 0, s.boundingRadius() + 1e-4), q.normalized(),
                               Vector3d(1.0, 0.0, -10.0), Vector3d(nd(gen), nd(gen), nd(gen)));
                const double dt = dem.recommendedTimeStep(10.0);
                bool touched = false, released = false;
                for (int k = 0; k < 20000 && !released; ++k)
                {
                    dem.advance(dt, 1);
                    const Vector3d& x = ps.particles().position[0];
                    ASSERT_TRUE(x.allFinite() && ps.particles().velocity[0].allFinite()) << e << " " << ar;
                    // the centre never crosses the wall
                    ASSERT_GT(x.z(), 0.0) << "tunnelled: eps " << e << " AR " << ar;
                    worstOverlap = std::max(worstOverlap, dem.statistics().maxRelativeOverlap);
                    const bool c2 = dem.statistics().wallContacts > 0;
                    touched = touched || c2;
                    if (touched && !c2 && ps.particles().velocity[0].z() > 0.0) released = true;
                }
                EXPECT_TRUE(released) << "eps " << e << " AR " << ar;
                EXPECT_GT(ps.particles().velocity[0].z(), 0.0);
                ++cases;
            }
        }
    }
    std::printf("wall impacts at 10 m/s: %d cases, worst overlap / min half-length = %.3f\n",
                cases, worstOverlap);
    EXPECT_EQ(cases, 30);
}


TEST(Stress, SuperquadricPairsHeadOnAt10mps)
{
    const Superquadric shapes[] =
    {
        Superquadric(1.2e-3, 1.2e-3, 3.6e-3, 0.1, 1.0),
        Superquadric(3.6e-3, 2.0e-3, 1.0e-3, 1.0, 1.0),
        Superquadric(2.0e-3, 2.0e-3, 2.0e-3, 1e-4, 1e-4),
        Superquadric(2.5e-3, 2.5e-3, 2.5e-3, 2.0, 2.0),
        Superquadric::sphere(2.0e-3),
    };
    std::mt19937 gen(2);
    std::normal_distribution<double> nd;
    int cases = 0;
    for (int i = 0; i < 5; ++i)
    {
        for (int j = i; j < 5; ++j)
        {
            DemSolver dem;
            ParticleSystem& ps = dem.system();
            const int si = ps.addShape(shapes[i]), sj = ps.addShape(shapes[j]);
            const int m = ps.materials().addMaterial(Material(708.5, 1e7, 0.3));
            ps.materials().setPair(m, m, 0.5, 0.4);
            const double gap = shapes[i].boundingRadius() + shapes[j].boundingRadius() + 1e-4;
            ps.addParticle(si, m, Vector3d(0, 0, 0),
                           Eigen::Quaterniond(nd(gen), nd(gen), nd(gen), nd(gen)).normalized(),
                           Vector3d(5.0, 0.2, 0.0));
            ps.addParticle(sj, m, Vector3d(gap, 0.3e-3, 0),
                           Eigen::Quaterniond(nd(gen), nd(gen), nd(gen), nd(gen)).normalized(),
                           Vector3d(-5.0, 0.0, 0.1));
            const double p0 = ps.linearMomentum().norm();
            const double E0 = ps.kineticEnergy();
            const double dt = dem.recommendedTimeStep(10.0);
            bool touched = false, released = false;
            for (int k = 0; k < 20000 && !released; ++k)
            {
                dem.advance(dt, 1);
                for (int q = 0; q < 2; ++q)
                {
                    ASSERT_TRUE(ps.particles().position[q].allFinite()) << i << " " << j;
                    ASSERT_TRUE(ps.particles().omega[q].allFinite()) << i << " " << j;
                }
                const bool c = dem.statistics().particleContacts > 0;
                touched = touched || c;
                const double vRel = ps.particles().velocity[1].x() - ps.particles().velocity[0].x();
                if (touched && !c && vRel > 0.0) released = true;
            }
            EXPECT_TRUE(touched && released) << i << " " << j;
            // momentum conserved, energy not created
            EXPECT_NEAR((ps.linearMomentum()).norm(), p0, 1e-9*p0 + 1e-12) << i << " " << j;
            EXPECT_LE(ps.kineticEnergy(), E0*(1.0 + 1e-9)) << i << " " << j;
            // the bodies did not pass through each other
            EXPECT_GT(ps.particles().position[1].x() - ps.particles().position[0].x(), 0.0);
            ++cases;
        }
    }
    EXPECT_EQ(cases, 15);
}


TEST(Stress, MixedPourIntoBox)
{
    DemSolver dem;
    ParticleSystem& ps = dem.system();
    const int sphere = ps.addShape(Superquadric::sphere(2.0e-3));
    const int cyl = ps.addShape(Superquadric(1.5e-3, 1.5e-3, 2.0e-3, 0.1, 1.0));
    const int ell = ps.addShape(Superquadric(1.0e-3, 1.5e-3, 2.5e-3, 1.0, 1.0));
    const int m = ps.materials().addMaterial(Material(772.5, 1e7, 0.3));
    const int w = ps.materials().addMaterial(Material(2500.0, 1e7, 0.3));
    ps.materials().setPair(m, m, 0.5, 0.4);
    ps.materials().setPair(m, w, 0.5, 0.3);
    const Vector3d lo(0, 0, 0), hi(0.06, 0.06, 0.1);
    ps.addBoxWalls(lo, hi, w);

    std::mt19937 gen(3);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    int n = 0;
    for (int k = 0; k < 10 && n < 1000; ++k)
        for (int j = 0; j < 10 && n < 1000; ++j)
            for (int i = 0; i < 10 && n < 1000; ++i, ++n)
            {
                const Vector3d x(0.004 + 0.0053*i, 0.004 + 0.0053*j, 0.004 + 0.0053*k);
                const int shape = (n % 10 == 3) ? cyl : (n % 10 == 7) ? ell : sphere;
                ps.addParticle(shape, m, x,
                               Eigen::Quaterniond(u(gen), u(gen), u(gen), u(gen)).normalized(),
                               1.0*Vector3d(u(gen), u(gen), u(gen)));
            }
    ASSERT_EQ(ps.size(), 1000u);
    dem.setGravity(Vector3d(0, 0, -9.81));
    const double dt = dem.recommendedTimeStep(1.0);
    const double E0 = ps.kineticEnergy() + dem.potentialEnergy();
    std::size_t maxContacts = 0;
    for (int s = 0; s < 25; ++s)
    {
        dem.advance(dt, 100);
        maxContacts = std::max(maxContacts, dem.statistics().particleContacts);
        // mechanical energy (without the stored elastic part) never grows
        EXPECT_LE(ps.kineticEnergy() + dem.potentialEnergy(), E0 + 1e-9);
    }
    int nan = 0, outside = 0;
    for (std::size_t i = 0; i < ps.size(); ++i)
    {
        const Vector3d& x = ps.particles().position[i];
        if (!x.allFinite() || !ps.particles().velocity[i].allFinite()
            || !ps.particles().orientation[i].coeffs().allFinite()) ++nan;
        if ((x - lo).minCoeff() < 0.0 || (hi - x).minCoeff() < 0.0) ++outside;
    }
    std::printf("pour: %zu particles, %.4f s in %d steps, max particle contacts %zu, "
                "non-converged narrow phases %zu, NaN %d, outside %d\n",
                ps.size(), dem.time(), 2500, maxContacts, dem.statistics().notConverged, nan, outside);
    EXPECT_EQ(nan, 0);
    EXPECT_EQ(outside, 0);
    EXPECT_GT(maxContacts, 50u);   // the pour really collides
}


TEST(Stress, InvalidInputsThrow)
{
    EXPECT_THROW(Superquadric(1, 1, 1, 0.0, 1.0), std::invalid_argument);
    EXPECT_THROW(Superquadric(1, 1, 1, 1.0, 2.5), std::invalid_argument);
    EXPECT_THROW(Superquadric(-1, 1, 1, 1.0, 1.0), std::invalid_argument);
    EXPECT_THROW(Superquadric(1, 0, 1, 1.0, 1.0), std::invalid_argument);
    MaterialTable mt;
    EXPECT_THROW(mt.addMaterial(Material(0.0, 1e7, 0.3)), std::invalid_argument);
    EXPECT_THROW(mt.addMaterial(Material(-5.0, 1e7, 0.3)), std::invalid_argument);
    DemSolver dem;
    EXPECT_THROW(dem.advance(-1e-5, 1), std::invalid_argument);
    EXPECT_THROW(dem.advance(NAN, 1), std::invalid_argument);
    EXPECT_THROW(dem.setExternalForceTorque(0, Vector3d::Zero(), Vector3d::Zero()), std::out_of_range);
    EXPECT_THROW(dem.timeStep(1.0), std::logic_error);
    // a particle pair without pair properties is reported, not silently used
    ParticleSystem& ps = dem.system();
    const int s = ps.addShape(Superquadric::sphere(1e-3));
    const int m = ps.materials().addMaterial(Material(1000.0, 1e7, 0.3));
    ps.addParticle(s, m, Vector3d::Zero());
    ps.addParticle(s, m, Vector3d(1.5e-3, 0, 0));
    EXPECT_THROW(dem.advance(1e-6, 1), std::out_of_range);
}
