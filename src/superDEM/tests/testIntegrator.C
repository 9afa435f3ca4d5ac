// Integrator: free asymmetric rigid body (energy, |L|), exact free fall,
// fixed and prescribed particles, buoyancy and external loads.

#include "superDEM/DemSolver.H"
#include "superDEM/Integrator.H"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace superDEM;
using Eigen::Vector3d;

namespace
{

//- Reference Euler equations for body angular velocity, RK4
Vector3d eulerRK4(Vector3d w, const Vector3d& I, double dt, int n)
{
    auto f = [&I](const Vector3d& w)
    {
        const Vector3d L = I.cwiseProduct(w);
        return Vector3d(L.cross(w).cwiseQuotient(I));
    };
    for (int k = 0; k < n; ++k)
    {
        const Vector3d k1 = f(w), k2 = f(w + 0.5*dt*k1), k3 = f(w + 0.5*dt*k2), k4 = f(w + dt*k3);
        w += dt/6.0*(k1 + 2*k2 + 2*k3 + k4);
    }
    return w;
}

ParticleSystem oneParticle(const Superquadric& s, MotionMode mode = MotionMode::Free)
{
    ParticleSystem ps;
    const int sh = ps.addShape(s);
    const int m = ps.materials().addMaterial(Material(1000.0, 1e7, 0.3));
    ps.materials().setPair(m, m, 0.5, 0.4);
    ps.addParticle(sh, m, Vector3d(0, 0, 1), Eigen::Quaterniond::Identity(),
                   Vector3d(1, 0, 2), Vector3d::Zero(), mode);
    return ps;
}

} // anonymous namespace


TEST(Integrator, FreeAsymmetricBodyConservesEnergyAndMomentum)
{
    ParticleState p;
    const Vector3d I(1.0, 2.0, 3.0);
    const Vector3d w0(0.01, 1.0, 0.01);   // near the unstable intermediate axis
    Eigen::Quaterniond q0(Eigen::AngleAxisd(0.3, Vector3d(1, 2, 3).normalized()));
    p.append(0, 0, 1.0, I, Vector3d::Zero(), q0, Vector3d::Zero(),
             rotationMatrix(q0)*w0, MotionMode::Free);

    auto energy = [&]()
    {
        const Vector3d wb = rotationMatrix(p.orientation[0]).transpose()*p.omega[0];
        return 0.5*wb.dot(I.cwiseProduct(wb));
    };
    auto angMom = [&]()
    {
        const Eigen::Matrix3d R = rotationMatrix(p.orientation[0]);
        return Vector3d(R*I.cwiseProduct(R.transpose()*p.omega[0]));
    };
    const double E0 = energy();
    const Vector3d L0 = angMom();
    const double dt = 0.01;   // |omega| dt ~ 0.01
    double maxE = 0.0, maxL = 0.0, maxLvec = 0.0, minWy = 1.0;
    for (int k = 0; k < 10000; ++k)
    {
        Integrator::kick(p, 0, Vector3d::Zero(), Vector3d::Zero(), 0.5*dt);
        Integrator::drift(p, 0, dt);
        Integrator::kick(p, 0, Vector3d::Zero(), Vector3d::Zero(), 0.5*dt);
        maxE = std::max(maxE, std::abs(energy()/E0 - 1.0));
        maxL = std::max(maxL, std::abs(angMom().norm()/L0.norm() - 1.0));
        maxLvec = std::max(maxLvec, (angMom() - L0).norm()/L0.norm());
        const Vector3d wb = rotationMatrix(p.orientation[0]).transpose()*p.omega[0];
        minWy = std::min(minWy, wb.y());
        EXPECT_NEAR(p.orientation[0].norm(), 1.0, 1e-14);
    }
    RecordProperty("maxEnergyDrift", std::to_string(maxE));
    RecordProperty("maxAngularMomentumDrift", std::to_string(maxL));
    std::printf("free body: max |dE/E| = %.3e, max |d|L|/|L|| = %.3e, "
                "max |dL|/|L| (vector) = %.3e\n", maxE, maxL, maxLvec);
    EXPECT_LE(maxE, 1e-6);
    EXPECT_LE(maxL, 1e-6);
    EXPECT_LE(maxLvec, 1e-3);
    // the body really tumbles (intermediate-axis flip), so the test is not trivial
    EXPECT_LT(minWy, -0.9);

    // accuracy against a fine RK4 reference at t = 5
    ParticleState r;
    r.append(0, 0, 1.0, I, Vector3d::Zero(), q0, Vector3d::Zero(), rotationMatrix(q0)*w0,
             MotionMode::Free);
    for (int k = 0; k < 500; ++k) Integrator::drift(r, 0, dt);
    const Vector3d wb = rotationMatrix(r.orientation[0]).transpose()*r.omega[0];
    const Vector3d wRef = eulerRK4(w0, I, 1e-4, 50000);
    EXPECT_LT((wb - wRef).norm(), 1e-3);
}


TEST(Integrator, FreeFallIsExact)
{
    DemSolver dem(oneParticle(Superquadric::sphere(0.01)));
    dem.setGravity(Vector3d(0, 0, -9.81));
    const double dt = 1e-3;
    dem.advance(dt, 1000);
    const double t = dem.time();
    EXPECT_NEAR(t, 1.0, 1e-12);
    const Vector3d xExact(t, 0, 1 + 2*t - 0.5*9.81*t*t);
    EXPECT_NEAR((dem.system().particles().position[0] - xExact).norm(), 0.0, 1e-11);
    EXPECT_NEAR(dem.system().particles().velocity[0].z(), 2 - 9.81*t, 1e-11);
}


TEST(Integrator, BuoyancyAndExternalLoads)
{
    DemSolver dem(oneParticle(Superquadric(0.01, 0.02, 0.03, 0.5, 1.0)));
    dem.setGravity(Vector3d(0, 0, -10.0));
    dem.setFluidDensity(500.0);   // half the particle density
    const double m = dem.system().particles().mass[0];
    dem.setExternalForceTorque(0, Vector3d(2.0*m, 0, 0), Vector3d::Zero());
    dem.advance(1e-3, 100);
    const double t = 0.1;
    const Vector3d& x = dem.system().particles().position[0];
    EXPECT_NEAR(x.x(), t + 0.5*2.0*t*t, 1e-12);
    EXPECT_NEAR(x.z(), 1 + 2*t - 0.5*5.0*t*t, 1e-12);
    // an external torque about a principal axis gives omega = T t / I
    dem.clearExternalLoads();
    dem.setFluidDensity(0.0);
    dem.setGravity(Vector3d::Zero());
    const double Izz = dem.system().particles().inertia[0].z();
    dem.setExternalForceTorque(0, Vector3d::Zero(), Vector3d(0, 0, 3.0*Izz));
    dem.advance(1e-3, 100);
    EXPECT_NEAR(dem.system().particles().omega[0].z(), 0.3, 1e-12);
    EXPECT_THROW(dem.advance(0.0, 1), std::invalid_argument);
    EXPECT_THROW(dem.advance(1e-3, 0), std::invalid_argument);
    EXPECT_THROW(dem.setFluidDensity(-1.0), std::invalid_argument);
}


TEST(Integrator, FixedAndPrescribedParticles)
{
    ParticleSystem ps;
    const int sh = ps.addShape(Superquadric::sphere(0.01));
    const int m = ps.materials().addMaterial(Material(1000.0, 1e7, 0.3));
    ps.materials().setPair(m, m, 0.5, 0.4);
    // fixed particle hit by a free one
    ps.addParticle(sh, m, Vector3d(0, 0, 0), Eigen::Quaterniond::Identity(),
                   Vector3d(5, 0, 0), Vector3d(1, 0, 0), MotionMode::Fixed);
    ps.addParticle(sh, m, Vector3d(0, 0, 0.0195), Eigen::Quaterniond::Identity(),
                   Vector3d(0, 0, -0.5), Vector3d::Zero(), MotionMode::Free);
    // prescribed particle far away
    const Vector3d vP(0.1, -0.2, 0.3), wP(0, 0, 2.0);
    ps.addParticle(sh, m, Vector3d(1, 1, 1), Eigen::Quaterniond::Identity(),
                   vP, wP, MotionMode::Prescribed);
    DemSolver dem(ps);
    dem.setGravity(Vector3d(0, 0, -9.81));
    dem.advance(1e-5, 2000);
    const ParticleState& p = dem.system().particles();
    EXPECT_EQ(p.position[0], Vector3d(0, 0, 0));
    EXPECT_EQ(p.velocity[0], Vector3d::Zero());
    EXPECT_EQ(p.orientation[0].coeffs(), Eigen::Quaterniond::Identity().coeffs());
    EXPECT_GT(p.velocity[1].z(), 0.0);   // bounced off the fixed particle
    const double t = dem.time();
    EXPECT_NEAR((p.position[2] - (Vector3d(1, 1, 1) + vP*t)).norm(), 0.0, 1e-12);
    const Eigen::Quaterniond qExact(Eigen::AngleAxisd(2.0*t, Vector3d::UnitZ()));
    EXPECT_NEAR(p.orientation[2].angularDistance(qExact), 0.0, 1e-10);
    EXPECT_EQ(p.velocity[2], vP);
    EXPECT_EQ(p.omega[2], wP);
}


// The overloads that take the rotation matrix (DemSolver::advance computes
// one per particle and step for the kick and the drift) give the same bits
// as the plain ones, and the drift returns the rotation of the new
// orientation
TEST(Integrator, RotationOverloadsGiveTheSameBits)
{
    ParticleSystem ps;
    const int rod = ps.addShape(Superquadric(3.05e-3, 3.05e-3, 3.1e-3, 1e-4, 1.0));
    const int box = ps.addShape(Superquadric(0.01, 0.02, 0.03, 0.5, 0.8));
    const int ball = ps.addShape(Superquadric::sphere(0.01));
    const int m = ps.materials().addMaterial(Material(1000.0, 1e7, 0.3));
    ps.materials().setPair(m, m, 0.5, 0.4);
    const Eigen::Quaterniond q(Eigen::AngleAxisd(0.7, Vector3d(1, 2, 3).normalized()));
    const Vector3d v(0.1, -0.2, 0.3), w(3.0, -1.0, 2.0);
    ps.addParticle(rod, m, Vector3d::Zero(), q, v, w);
    ps.addParticle(box, m, Vector3d::Zero(), q, v, w);
    ps.addParticle(ball, m, Vector3d::Zero(), q, v, w);
    ps.addParticle(box, m, Vector3d::Zero(), q, v, w, MotionMode::Prescribed);
    ParticleState plain = ps.particles(), reuse = ps.particles();
    const Vector3d F(1e-3, 2e-3, -3e-3), T(2e-6, -1e-6, 5e-7);
    const double dt = 1e-4;
    for (std::size_t i = 0; i < plain.size(); ++i)
    {
        for (int s = 0; s < 20; ++s)
        {
            Integrator::kick(plain, i, F, T, 0.5*dt);
            Integrator::drift(plain, i, dt);
            Integrator::kick(plain, i, F, T, 0.5*dt);

            Eigen::Matrix3d R = rotationMatrix(reuse.orientation[i]);
            Integrator::kick(reuse, i, F, T, 0.5*dt, R);
            Integrator::drift(reuse, i, dt, R);
            EXPECT_EQ(R, rotationMatrix(reuse.orientation[i])) << i;
            Integrator::kick(reuse, i, F, T, 0.5*dt, R);
        }
        EXPECT_EQ(plain.position[i], reuse.position[i]) << i;
        EXPECT_EQ(plain.velocity[i], reuse.velocity[i]) << i;
        EXPECT_EQ(plain.omega[i], reuse.omega[i]) << i;
        EXPECT_EQ(plain.orientation[i].coeffs(), reuse.orientation[i].coeffs()) << i;
    }
}


// DemSolver::advance runs the inlined kick/drift kernels
// (IntegratorKernels.H): the same bits as the exported Integrator
// functions, for free anisotropic bodies without contacts
TEST(Integrator, AdvanceMatchesExportedKernels)
{
    DemSolver dem;
    ParticleSystem& ps = dem.system();
    const int rod = ps.addShape(Superquadric(3.05e-3, 3.05e-3, 3.1e-3, 1e-4, 1.0));
    const int box = ps.addShape(Superquadric(0.01, 0.02, 0.03, 0.5, 0.8));
    const int m = ps.materials().addMaterial(Material(1000.0, 1e7, 0.3));
    ps.materials().setPair(m, m, 0.5, 0.4);
    std::mt19937_64 gen(5);
    std::normal_distribution<double> N(0.0, 1.0);
    for (int k = 0; k < 10; ++k)
    {
        const Eigen::Quaterniond q(Eigen::Vector4d(N(gen), N(gen), N(gen), N(gen)).normalized());
        ps.addParticle
        (
            k % 2 ? rod : box, m, Vector3d(0.2*k, 0, 0), q,
            Vector3d(N(gen), N(gen), N(gen)), 10.0*Vector3d(N(gen), N(gen), N(gen))
        );
    }
    const Vector3d g(0, 0, -9.81);
    dem.setGravity(g);
    ParticleState plain = ps.particles();
    const double dt = 1e-4;
    for (int s = 0; s < 50; ++s)
    {
        dem.advance(dt, 1);
        for (std::size_t i = 0; i < plain.size(); ++i)
        {
            // the total load as DemSolver makes it (no contacts)
            const Vector3d F = Vector3d::Zero() + Vector3d::Zero() + (plain.mass[i] - 0.0)*g;
            const Vector3d T = Vector3d::Zero();
            Integrator::kick(plain, i, F, T, 0.5*dt);
            Integrator::drift(plain, i, dt);
            Integrator::kick(plain, i, F, T, 0.5*dt);
        }
    }
    const ParticleState& p = dem.system().particles();
    for (std::size_t i = 0; i < plain.size(); ++i)
    {
        EXPECT_EQ(plain.position[i], p.position[i]) << i;
        EXPECT_EQ(plain.velocity[i], p.velocity[i]) << i;
        EXPECT_EQ(plain.omega[i], p.omega[i]) << i;
        EXPECT_EQ(plain.orientation[i].coeffs(), p.orientation[i].coeffs()) << i;
    }
}
