// Particle data, rotation matrix (paper eq. 2.12) and material table.

#include "superDEM/ParticleSystem.H"

#include <gtest/gtest.h>

#include <random>
#include <stdexcept>

using namespace superDEM;
using Eigen::Vector3d;

TEST(ParticleSystem, RotationMatrixIsEquation2_12)
{
    std::mt19937 gen(11);
    std::normal_distribution<double> nd;
    for (int k = 0; k < 50; ++k)
    {
        Eigen::Quaterniond q(nd(gen), nd(gen), nd(gen), nd(gen));
        q.normalize();
        const double q0 = q.w(), q1 = q.x(), q2 = q.y(), q3 = q.z();
        // eq. 2.12 written out element by element
        double Q[3][3];
        Q[0][0] = 1 - 2*(q2*q2 + q3*q3); Q[0][1] = 2*(q1*q2 - q0*q3); Q[0][2] = 2*(q0*q2 + q1*q3);
        Q[1][0] = 2*(q0*q3 + q1*q2); Q[1][1] = 1 - 2*(q1*q1 + q3*q3); Q[1][2] = 2*(-q0*q1 + q2*q3);
        Q[2][0] = 2*(-q0*q2 + q1*q3); Q[2][1] = 2*(q0*q1 + q2*q3); Q[2][2] = 1 - 2*(q1*q1 + q2*q2);
        const Eigen::Matrix3d R = rotationMatrix(q);
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j)
                EXPECT_NEAR(R(i, j), Q[i][j], 1e-15);
        // independent check: R v = q v q^-1, orthonormal, det +1
        const Vector3d v(nd(gen), nd(gen), nd(gen));
        const Eigen::Quaterniond pv(0.0, v.x(), v.y(), v.z());
        const Eigen::Quaterniond rv = q*pv*q.conjugate();
        EXPECT_NEAR((R*v - rv.vec()).norm(), 0.0, 1e-14*v.norm());
        EXPECT_NEAR((R*R.transpose() - Eigen::Matrix3d::Identity()).norm(), 0.0, 1e-14);
        EXPECT_NEAR(R.determinant(), 1.0, 1e-14);
        // unnormalised input is normalised first
        Eigen::Quaterniond q2x(2.0*q.w(), 2.0*q.x(), 2.0*q.y(), 2.0*q.z());
        EXPECT_NEAR((rotationMatrix(q2x) - R).norm(), 0.0, 1e-14);
    }
}

TEST(ParticleSystem, MassInertiaAndContainers)
{
    ParticleSystem ps;
    const int s = ps.addShape(Superquadric(0.0437, 0.0437, 0.0655, 1.0, 1.0));
    const int m = ps.materials().addMaterial(Material(1000.0, 1e7, 0.3));
    const std::size_t i = ps.addParticle(s, m, Vector3d(1, 2, 3));
    EXPECT_EQ(i, 0u);
    EXPECT_NEAR(ps.particles().mass[0]/(1000.0*5.239535e-4), 1.0, 1e-6);
    EXPECT_NEAR(ps.particles().inertia[0].x()/(1000.0*6.496961e-7), 1.0, 1e-6);
    EXPECT_NEAR(ps.particles().inertia[0].z()/(1000.0*4.002355e-7), 1.0, 1e-6);
    EXPECT_THROW(ps.addParticle(5, m, Vector3d::Zero()), std::out_of_range);
    EXPECT_THROW(ps.addParticle(s, 3, Vector3d::Zero()), std::out_of_range);
    EXPECT_THROW(ps.addParticle(s, m, Vector3d(NAN, 0, 0)), std::invalid_argument);

    ps.addBoxWalls(Vector3d::Zero(), Vector3d(1, 2, 3), m);
    ASSERT_EQ(ps.walls().size(), 6u);
    // every wall normal points into the box: the centre is on the inside
    for (const PlaneWall& w : ps.walls()) EXPECT_GT(w.signedDistance(Vector3d(0.5, 1, 1.5)), 0.0);
    EXPECT_THROW(boxWalls(Vector3d::Zero(), Vector3d(1, 0, 1), m), std::invalid_argument);
    EXPECT_THROW(PlaneWall(Vector3d::Zero(), Vector3d::Zero(), m), std::invalid_argument);
}

TEST(MaterialTable, SymmetricPairsAndValidation)
{
    MaterialTable mt;
    const int a = mt.addMaterial(Material(772.5, 1e7, 0.3));
    const int b = mt.addMaterial(Material(2500.0, 2e7, 0.25));
    mt.setPair(a, a, 0.5, 0.4);
    mt.setPair(b, a, 0.9, 0.3);
    EXPECT_DOUBLE_EQ(mt.pair(a, b).restitution, 0.9);
    EXPECT_DOUBLE_EQ(mt.pair(b, a).friction, 0.3);
    EXPECT_THROW(mt.pair(b, b), std::out_of_range);
    EXPECT_THROW(mt.setPair(a, b, 0.0, 0.3), std::invalid_argument);
    EXPECT_THROW(mt.setPair(a, b, 1.1, 0.3), std::invalid_argument);
    EXPECT_THROW(mt.setPair(a, b, 0.5, -0.1), std::invalid_argument);
    EXPECT_THROW(mt.addMaterial(Material(0.0, 1e7, 0.3)), std::invalid_argument);
    EXPECT_THROW(mt.addMaterial(Material(-1.0, 1e7, 0.3)), std::invalid_argument);
    EXPECT_THROW(mt.addMaterial(Material(1000.0, 0.0, 0.3)), std::invalid_argument);
    EXPECT_THROW(mt.addMaterial(Material(1000.0, 1e7, 0.5)), std::invalid_argument);

    // derived quantities
    const Material& ma = mt.material(a);
    EXPECT_NEAR(effectiveYoungsModulus(ma, ma), 1e7/(2.0*(1.0 - 0.09)), 1e-6);
    EXPECT_NEAR(effectiveShearModulus(ma, ma), 1e7/(4.0*1.7*1.3), 1e-6);
    EXPECT_DOUBLE_EQ(effectiveRadius(2.0, 2.0), 1.0);
    EXPECT_DOUBLE_EQ(effectiveRadius(2.0, -1.0), 2.0);
    EXPECT_DOUBLE_EQ(effectiveMass(3.0, -1.0), 3.0);
    EXPECT_NEAR(dampingRatioFromRestitution(0.5), std::log(0.5)/std::sqrt(std::log(0.5)*std::log(0.5) + M_PI*M_PI), 1e-15);
    EXPECT_DOUBLE_EQ(dampingRatioFromRestitution(1.0), 0.0);
}
