// Narrow phase: exact sphere cases, analytic ellipsoid overlaps, plane
// contacts via the support function, warm start, and a brute-force check
// of the penetration depth for general orientations.

#include "superDEM/NarrowPhase.H"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <random>

using namespace superDEM;
using Eigen::Vector3d;
using Eigen::Matrix3d;

TEST(NarrowPhase, SphereSphereAndSpherePlaneExact)
{
    const Vector3d xA(0.1, -0.2, 0.3), dir = Vector3d(1, 2, -0.5).normalized();
    const double rA = 0.004, rB = 0.0025, d = 0.006;
    const Vector3d xB = xA + d*dir;
    const ContactGeometry g = sphereSphere(xA, rA, xB, rB);
    EXPECT_TRUE(g.touching);
    EXPECT_NEAR(g.overlap/(rA + rB - d), 1.0, 1e-12);
    EXPECT_NEAR((g.normal - dir).norm(), 0.0, 1e-14);
    EXPECT_NEAR((g.point - (xA + (rA - 0.5*(rA + rB - d))*dir)).norm(), 0.0, 1e-15);
    EXPECT_FALSE(sphereSphere(xA, rA, xA + 0.0066*dir, rB).touching);

    // through the general entry point (sphere fast path) the same numbers
    const Superquadric sA = Superquadric::sphere(rA), sB = Superquadric::sphere(rB);
    const ContactGeometry h = bodyBody(BodyPose(sA, xA), BodyPose(sB, xB));
    EXPECT_DOUBLE_EQ(h.overlap, g.overlap);

    const PlaneWall w(Vector3d(0, 0, 0.1), Vector3d(0, 1, 1));
    const Vector3d xs = Vector3d(0.3, 0, 0.1) + 0.003*w.normal;
    const ContactGeometry p = spherePlane(xs, rA, w);
    EXPECT_NEAR(p.overlap/0.001, 1.0, 1e-12);
    EXPECT_NEAR((p.normal + w.normal).norm(), 0.0, 1e-14);
    EXPECT_NEAR(w.signedDistance(p.point), -0.0005, 1e-15);
    // general superquadric path reproduces it for a sphere-shaped superquadric
    const Superquadric almost(rA, rA, rA, 1.0, 1.0 - 1e-15);
    const ContactGeometry q = bodyPlane(BodyPose(almost, xs), w);
    EXPECT_NEAR(q.overlap/0.001, 1.0, 1e-9);
}


TEST(NarrowPhase, AlignedEllipsoidsAnalyticOverlap)
{
    const Superquadric A(0.003, 0.002, 0.005, 1.0, 1.0);
    const Superquadric B(0.001, 0.004, 0.0015, 1.0, 1.0);
    const Matrix3d RA = Eigen::AngleAxisd(0.7, Vector3d(1, -1, 2).normalized()).toRotationMatrix();
    const Matrix3d RB = Eigen::AngleAxisd(-1.2, Vector3d(0.3, 1, 0.1).normalized()).toRotationMatrix();
    int tested = 0;
    for (int ka = 0; ka < 3; ++ka)
    {
        for (int kb = 0; kb < 3; ++kb)
        {
            // Rotate B so that its axis kb is parallel to A's axis ka
            const Vector3d axisW = RA.col(ka);
            const Matrix3d align = Eigen::Quaterniond::FromTwoVectors(RB.col(kb), axisW).toRotationMatrix();
            const Matrix3d RBa = align*RB;
            const double hA = A.halfExtents()[ka], hB = B.halfExtents()[kb];
            for (double frac : {0.999, 0.99, 0.9, 0.7})
            {
                const double dist = frac*(hA + hB);
                const Vector3d xA(0.01, 0.02, -0.03);
                const ContactGeometry g = bodyBody
                (
                    BodyPose(A, xA, RA), BodyPose(B, xA + dist*axisW, RBa)
                );
                ASSERT_TRUE(g.touching);
                EXPECT_NEAR(g.overlap/(hA + hB - dist), 1.0, 1e-9) << ka << kb << frac;
                EXPECT_NEAR((g.normal - axisW).norm(), 0.0, 1e-9);
                ++tested;
            }
            const ContactGeometry s = bodyBody
            (
                BodyPose(A, Vector3d::Zero(), RA), BodyPose(B, 1.01*(hA + hB)*axisW, RBa)
            );
            EXPECT_FALSE(s.touching);
        }
    }
    EXPECT_EQ(tested, 36);

    // Blocky bodies face to face: same rule, superquadric support is exact
    const Superquadric cyl(0.003, 0.003, 0.006, 1e-4, 1.0), cube(0.002, 0.002, 0.002, 0.1, 0.1);
    const ContactGeometry c = bodyBody
    (
        BodyPose(cyl, Vector3d::Zero()), BodyPose(cube, Vector3d(0, 0, 0.0079))
    );
    EXPECT_TRUE(c.touching);
    EXPECT_NEAR(c.overlap/0.0001, 1.0, 1e-6);
}


TEST(NarrowPhase, GeneralOrientationMatchesBruteForceDepth)
{
    std::mt19937 gen(21);
    std::normal_distribution<double> nd;
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const Superquadric shapes[] =
    {
        Superquadric(0.003, 0.002, 0.005, 1.0, 1.0),
        Superquadric(0.002, 0.002, 0.004, 0.5, 1.0),
        Superquadric(0.003, 0.0025, 0.002, 1.5, 0.8),
        Superquadric::sphere(0.0025),
    };
    int converged = 0, cases = 0;
    for (int k = 0; k < 60; ++k)
    {
        const Superquadric& a = shapes[k % 4];
        const Superquadric& b = shapes[(k/4) % 3];
        const Matrix3d RA = Eigen::Quaterniond(nd(gen), nd(gen), nd(gen), nd(gen)).normalized().toRotationMatrix();
        const Matrix3d RB = Eigen::Quaterniond(nd(gen), nd(gen), nd(gen), nd(gen)).normalized().toRotationMatrix();
        const BodyPose A(a, Vector3d::Zero(), RA);
        const Vector3d dir = Vector3d(nd(gen), nd(gen), nd(gen)).normalized();
        // place B so that its support along -dir touches A's support + some overlap
        const double gap = A.supportPoint(dir).dot(dir) + b.support(-(RB.transpose()*dir))
                           - (0.2 + 0.3*u(gen))*0.002;
        const BodyPose B(b, gap*dir, RB);
        const ContactGeometry g = bodyBody(A, B);
        // brute force: min over many directions of the projected overlap
        double best = 1e300;
        Vector3d bestN = dir;
        for (int m = 0; m < 20000; ++m)
        {
            const Vector3d n = Vector3d(nd(gen), nd(gen), nd(gen)).normalized();
            const double v = projectedOverlap(A, B, n);
            if (v < best) { best = v; bestN = n; }
        }
        for (int m = 0; m < 20000; ++m)
        {
            const Vector3d n = (bestN + 0.02*(1.0 - m/20000.0)*Vector3d(nd(gen), nd(gen), nd(gen))).normalized();
            const double v = projectedOverlap(A, B, n);
            if (v < best) { best = v; bestN = n; }
        }
        if (best <= 0.0) { EXPECT_FALSE(g.touching && g.overlap > 1e-9); continue; }
        ++cases;
        ASSERT_TRUE(g.touching) << k;
        if (g.converged) ++converged;
        EXPECT_LE(g.overlap, best*(1.0 + 1e-9) + 1e-15) << k;   // it is a minimum...
        EXPECT_GE(g.overlap, best - 1e-7*0.002) << k;           // ...and not worse than sampling
        // common-normal condition: the deepest points lie on the normal line
        const Vector3d G = A.supportPoint(g.normal) - B.supportPoint(-g.normal);
        EXPECT_LT((G - G.dot(g.normal)*g.normal).norm(), 1e-5*0.002);

        // warm start from the converged normal after a small move
        const BodyPose B2(b, B.position + 1e-5*Vector3d(nd(gen), nd(gen), nd(gen)), RB);
        const ContactGeometry cold = bodyBody(A, B2);
        const ContactGeometry warm = bodyBody(A, B2, &g.normal);
        EXPECT_NEAR(warm.overlap, cold.overlap, 1e-12);
        EXPECT_LE(warm.iterations, 8);
        EXPECT_TRUE(warm.converged);
    }
    EXPECT_GT(cases, 30);
    EXPECT_EQ(converged, cases);
}


TEST(NarrowPhase, SuperquadricPlaneDepthAndFlatContactPoint)
{
    // rotated ellipsoid: support h(n) = sqrt(n^T R diag(a^2,b^2,c^2) R^T n)
    const Superquadric e(0.003, 0.002, 0.005, 1.0, 1.0);
    const Matrix3d R = Eigen::AngleAxisd(0.9, Vector3d(1, 2, 3).normalized()).toRotationMatrix();
    const PlaneWall w(Vector3d(0, 0, 0), Vector3d(0, 0, 1));
    const Vector3d d = R.transpose()*Vector3d(0, 0, -1);
    const double h = std::sqrt(d.cwiseProduct(d).dot(Vector3d(9e-6, 4e-6, 25e-6)));
    const Vector3d x(0.1, 0.2, h - 1e-4);
    const ContactGeometry g = bodyPlane(BodyPose(e, x, R), w);
    EXPECT_TRUE(g.touching);
    EXPECT_NEAR(g.overlap/1e-4, 1.0, 1e-9);
    EXPECT_NEAR(g.point.z(), -0.5e-4, 1e-15);

    // flat disc (eps1 = 0.01) lying on its face: contact point at the face centre
    const Superquadric disc(0.003, 0.003, 0.001, 0.01, 1.0);
    const ContactGeometry f = bodyPlane(BodyPose(disc, Vector3d(0.05, 0.0, 0.001 - 2e-5)), w);
    EXPECT_TRUE(f.touching);
    EXPECT_NEAR(f.overlap/2e-5, 1.0, 1e-9);
    EXPECT_NEAR(f.point.x(), 0.05, 1e-7);
    EXPECT_NEAR(f.point.y(), 0.0, 1e-7);
    // slightly tilted: the point moves to the low side, continuously
    const Matrix3d tilt = Eigen::AngleAxisd(1e-3, Vector3d::UnitY()).toRotationMatrix();
    const ContactGeometry t = bodyPlane(BodyPose(disc, Vector3d(0.05, 0.0, 0.001), tilt), w);
    EXPECT_TRUE(t.touching);
    EXPECT_GT(t.point.x(), 0.05);
    EXPECT_LT(t.point.x(), 0.05 + 0.003);
}


// The bed's cylinder (a = b = 3.05 mm, c = 3.1 mm, eps1 = 1e-4, eps2 = 1)
// in hand-computed configurations: side by side, end to end, crossed (side
// on end face), and on a plane lying and standing. Cold and warm starts
// must give the analytic overlap and normal.
TEST(NarrowPhase, BedCylinderHandComputedContacts)
{
    const double a = 3.05e-3, c = 3.1e-3, dl = 2e-5;
    const Superquadric cyl(a, a, c, 1e-4, 1.0);
    const Matrix3d I = Matrix3d::Identity();
    // quarter turn about y (body z -> world x), exact entries: with eps1 =
    // 1e-4 a round-off axial component of 1e-16 already moves the support
    // point of the side most of the way to the rim (r^(q-1), q-1 = 5e-5)
    Matrix3d toX;
    toX << 0, 0, 1,
           0, 1, 0,
          -1, 0, 0;
    const Vector3d x0(0.01, 0.02, 0.03);

    struct Case { Vector3d offset; Matrix3d RB; Vector3d normal; double hA; };
    const Case cases[] =
    {
        {Vector3d(2*a - dl, 0, 0), I, Vector3d::UnitX(), a},      // side by side
        {Vector3d(0, 0, 2*c - dl), I, Vector3d::UnitZ(), c},      // end to end
        {Vector3d(0, 0, c + a - dl), toX, Vector3d::UnitZ(), c},  // crossed
        {Vector3d(0, -(2*a - dl), 0), toX, -Vector3d::UnitY(), a} // crossed sides
    };
    for (const Case& k : cases)
    {
        const BodyPose A(cyl, x0, I), B(cyl, x0 + k.offset, k.RB);
        const ContactGeometry g = bodyBody(A, B);
        ASSERT_TRUE(g.touching);
        EXPECT_NEAR(g.overlap, dl, 1e-3*dl);
        EXPECT_NEAR((g.normal - k.normal).norm(), 0.0, 1e-6);
        // contact point in the overlap layer, on the centre line's plane
        EXPECT_NEAR((g.point - x0).dot(k.normal), k.hA - 0.5*dl, 1e-3*dl);
        // warm start from the converged normal (resting contact)
        const Vector3d w = g.normal;
        const ContactGeometry h = bodyBody(A, B, &w);
        ASSERT_TRUE(h.touching);
        EXPECT_NEAR(h.overlap, dl, 1e-3*dl);
        EXPECT_NEAR((h.normal - k.normal).norm(), 0.0, 1e-6);
    }

    // separated by 1e-5 along the side: no contact, cold and warm
    {
        const BodyPose A(cyl, x0, I), B(cyl, x0 + Vector3d(2*a + 1e-5, 0, 0), I);
        EXPECT_FALSE(bodyBody(A, B).touching);
        const Vector3d w = Vector3d::UnitX();
        EXPECT_FALSE(bodyBody(A, B, &w).touching);
    }

    // on the plane z = 0: lying (axis along x) and standing; the contact
    // point is below the centre, half-way into the overlap
    const PlaneWall floor(Vector3d(0, 0, 0), Vector3d(0, 0, 1));
    const ContactGeometry lying = bodyPlane(BodyPose(cyl, Vector3d(0.01, 0.02, a - dl), toX), floor);
    ASSERT_TRUE(lying.touching);
    EXPECT_NEAR(lying.overlap, dl, 1e-12);
    EXPECT_NEAR((lying.normal + Vector3d::UnitZ()).norm(), 0.0, 1e-15);
    EXPECT_NEAR(lying.point.x(), 0.01, 1e-7);
    EXPECT_NEAR(lying.point.y(), 0.02, 1e-7);
    EXPECT_NEAR(lying.point.z(), -0.5*dl, 1e-12);
    const ContactGeometry standing = bodyPlane(BodyPose(cyl, Vector3d(0.01, 0.02, c - dl), I), floor);
    ASSERT_TRUE(standing.touching);
    EXPECT_NEAR(standing.overlap, dl, 1e-12);
    EXPECT_NEAR(standing.point.x(), 0.01, 1e-7);
    EXPECT_NEAR(standing.point.y(), 0.02, 1e-7);
    EXPECT_NEAR(standing.point.z(), -0.5*dl, 1e-12);
}
