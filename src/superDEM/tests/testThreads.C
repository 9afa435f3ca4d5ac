// DemSolver threads: a mixed pour (spheres, exact cylinders, ellipsoids)
// gives the same bits with 1 and 2 threads (parallel detection into a
// per-pair list, serial history, law and force sums).

#include "superDEM/DemSolver.H"
#include "superDEM/Insertion.H"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

using namespace superDEM;
using Eigen::Vector3d;

namespace
{

const Vector3d lo(0, 0, 0), hi(0.03, 0.03, 0.06);

//- The pours' box [lo, hi] with walls of their one material (returned)
int boxOfOneMaterial(ParticleSystem& ps)
{
    const int mat = ps.materials().addMaterial(Material(708.5, 1e7, 0.3));
    ps.materials().setPair(mat, mat, 0.5, 0.4, 0.05);
    ps.addBoxWalls(lo, hi, mat);
    return mat;
}

DemSolver pour(int threads, int steps, std::size_t& contactsSeen, double& maxOverlap)
{
    DemSolver dem;
    dem.setThreads(threads);
    ParticleSystem& ps = dem.system();
    const int mat = boxOfOneMaterial(ps);
    Insertion ins(3);
    ParticleTemplate t;
    t.material = mat;
    t.randomOrientation = true;
    t.shape = ps.addShape(Superquadric(3.05e-3, 3.05e-3, 3.1e-3, 1e-4, 1.0));
    ins.randomSequential(ps, t, lo, Vector3d(0.03, 0.03, 0.02), 60, 2000);
    t.shape = ps.addShape(Superquadric::sphere(2.5e-3));
    ins.randomSequential(ps, t, Vector3d(0, 0, 0.02), Vector3d(0.03, 0.03, 0.035), 40, 2000);
    t.shape = ps.addShape(Superquadric(2e-3, 3e-3, 4e-3, 1.0, 1.0));
    ins.randomSequential(ps, t, Vector3d(0, 0, 0.035), hi, 30, 2000);
    // strong gravity: the bodies land and pile up within the 3000 steps
    dem.setGravity(Vector3d(0, 0, -100.0));
    const double dt = dem.recommendedTimeStep(1.0);
    contactsSeen = 0;
    maxOverlap = 0.0;
    for (int k = 0; k < steps; ++k)
    {
        dem.advance(dt, 1);
        contactsSeen += dem.statistics().particleContacts;
        maxOverlap = std::max(maxOverlap, dem.statistics().maxRelativeOverlap);
    }
    return dem;
}

} // anonymous namespace


TEST(Threads, SameBitsWithOneAndTwoThreads)
{
    std::size_t seenA = 0, seenB = 0;
    double overlapA = 0.0, overlapB = 0.0;
    const DemSolver a = pour(1, 3000, seenA, overlapA), b = pour(2, 3000, seenB, overlapB);
    EXPECT_EQ(a.threads(), 1);
    const ParticleState& pa = a.system().particles();
    const ParticleState& pb = b.system().particles();
    ASSERT_EQ(pa.size(), pb.size());
    ASSERT_GT(pa.size(), 80u);
    for (std::size_t i = 0; i < pa.size(); ++i)
    {
        EXPECT_EQ(pa.position[i], pb.position[i]) << i;
        EXPECT_EQ(pa.velocity[i], pb.velocity[i]) << i;
        EXPECT_EQ(pa.orientation[i].coeffs(), pb.orientation[i].coeffs()) << i;
    }
    EXPECT_EQ(seenA, seenB);
    EXPECT_GT(seenA, 1000u);   // contact-step count over the pour
    EXPECT_EQ(overlapA, overlapB);
    // a sane pour: overlaps stay small (E = 1e7 Pa, impacts < 1 m/s) and
    // everything stays in the box
    std::printf("pour: %zu contact-steps, largest overlap %.3f of the smallest half-length\n",
                seenA, overlapA);
    EXPECT_LT(overlapA, 0.1);
    for (std::size_t i = 0; i < pa.size(); ++i)
    {
        ASSERT_TRUE(pa.position[i].allFinite());
        EXPECT_TRUE((pa.position[i].array() > 0.0).all() && (pa.position[i].array() < Eigen::Array3d(0.03, 0.03, 0.06)).all()) << i;
    }
}


// All spheres: the sphere pairs and walls are queued with threads and
// finished in the serial order, as in the one-thread pass
TEST(Threads, SameBitsWithOneAndTwoThreadsSpheresOnly)
{
    auto run = [](int threads, std::size_t& seen)
    {
        DemSolver dem;
        dem.setThreads(threads);
        ParticleSystem& ps = dem.system();
        const int mat = ps.materials().addMaterial(Material(772.5, 1e7, 0.3));
        ps.materials().setPair(mat, mat, 0.5, 0.4, 0.02);
        const Vector3d lo(0, 0, 0), hi(0.03, 0.03, 0.04);
        ps.addBoxWalls(lo, hi, mat);
        Insertion ins(5);
        ParticleTemplate t;
        t.material = mat;
        t.shape = ps.addShape(Superquadric::sphere(2.5e-3));
        ins.randomSequential(ps, t, lo, hi, 80, 2000);
        t.shape = ps.addShape(Superquadric::sphere(1.8e-3));
        ins.randomSequential(ps, t, lo, hi, 40, 2000);
        dem.setGravity(Vector3d(0, 0, -100.0));
        const double dt = dem.recommendedTimeStep(1.0);
        seen = 0;
        for (int k = 0; k < 2000; ++k)
        {
            dem.advance(dt, 1);
            seen += dem.statistics().particleContacts + dem.statistics().wallContacts;
        }
        return dem;
    };
    std::size_t seenA = 0, seenB = 0;
    const DemSolver a = run(1, seenA), b = run(2, seenB);
    const ParticleState& pa = a.system().particles();
    const ParticleState& pb = b.system().particles();
    ASSERT_EQ(pa.size(), pb.size());
    ASSERT_GT(pa.size(), 100u);
    for (std::size_t i = 0; i < pa.size(); ++i)
    {
        EXPECT_EQ(pa.position[i], pb.position[i]) << i;
        EXPECT_EQ(pa.velocity[i], pb.velocity[i]) << i;
        EXPECT_EQ(pa.omega[i], pb.omega[i]) << i;
        EXPECT_EQ(pa.orientation[i].coeffs(), pb.orientation[i].coeffs()) << i;
    }
    EXPECT_EQ(seenA, seenB);
    EXPECT_GT(seenA, 5000u);
    std::printf("sphere pour: %zu contact-steps\n", seenA);
}


// A bed of exact cylinders only: one thread takes the pairs straight to
// DemSolver::detectCylinderPair (no shape lookups) and builds the results
// in the tasks; two threads queue them through detectPair; an unused
// sphere shape in the system switches the one-thread fast dispatch off.
// All three give the same bits.
TEST(Threads, CylinderBedFastDispatchMatchesGeneralPaths)
{
    auto cylinderPour = [](int threads, bool extraShape, std::size_t& contactsSeen)
    {
        DemSolver dem;
        dem.setThreads(threads);
        ParticleSystem& ps = dem.system();
        const int mat = boxOfOneMaterial(ps);
        Insertion ins(11);
        ParticleTemplate t;
        t.material = mat;
        t.randomOrientation = true;
        t.shape = ps.addShape(Superquadric(3.05e-3, 3.05e-3, 3.1e-3, 1e-4, 1.0));
        if (extraShape) ps.addShape(Superquadric::sphere(2.5e-3));
        ins.randomSequential(ps, t, lo, Vector3d(0.03, 0.03, 0.055), 80, 5000);
        dem.setGravity(Vector3d(0, 0, -100.0));
        const double dt = dem.recommendedTimeStep(1.0);
        contactsSeen = 0;
        for (int k = 0; k < 1000; ++k)
        {
            dem.advance(dt, 1);
            contactsSeen += dem.statistics().particleContacts + dem.statistics().wallContacts;
        }
        return dem.system().particles();
    };
    std::size_t seenFast = 0, seenThreads = 0, seenGeneral = 0;
    const ParticleState fast = cylinderPour(1, false, seenFast);
    const ParticleState threads = cylinderPour(2, false, seenThreads);
    const ParticleState general = cylinderPour(1, true, seenGeneral);
    ASSERT_EQ(fast.size(), threads.size());
    ASSERT_EQ(fast.size(), general.size());
    ASSERT_GT(fast.size(), 30u);
    for (std::size_t i = 0; i < fast.size(); ++i)
    {
        EXPECT_EQ(fast.position[i], threads.position[i]) << i;
        EXPECT_EQ(fast.omega[i], threads.omega[i]) << i;
        EXPECT_EQ(fast.orientation[i].coeffs(), threads.orientation[i].coeffs()) << i;
        EXPECT_EQ(fast.position[i], general.position[i]) << i;
        EXPECT_EQ(fast.omega[i], general.omega[i]) << i;
        EXPECT_EQ(fast.orientation[i].coeffs(), general.orientation[i].coeffs()) << i;
    }
    EXPECT_EQ(seenFast, seenThreads);
    EXPECT_EQ(seenFast, seenGeneral);
    std::printf("cylinder pour: %zu particles, %zu contact-steps\n", fast.size(), seenFast);
    EXPECT_GT(seenFast, 200u);
}
