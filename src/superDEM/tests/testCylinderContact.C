// Exact cylinder contacts (Superquadric::isCylinder, CylinderContact.C):
// analytic depths, normals and contact points against a plane and between
// two cylinders, the two faults of the generic path on cylinders (stale
// warm start at a flat contact, round-off in a lying cylinder's
// orientation), agreement with a brute-force minimum and with the generic
// superquadric path where that one is accurate.

#include "superDEM/NarrowPhase.H"
#include "../src/CylinderContactDetail.H"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <algorithm>
#include <random>
#include <utility>
#include <vector>

using namespace superDEM;
using Eigen::Vector3d;
using Eigen::Matrix3d;

namespace
{

// The bed's cylinder: d = 6.1 mm, L = 6.2 mm, eps1 = 1e-4
const double r = 3.05e-3, l = 3.1e-3;
const double pi = 3.14159265358979323846;

Superquadric bedCylinder() { return Superquadric(r, r, l, 1e-4, 1.0); }

//- The narrow phase iterated to 1e-9 of the body size (the default stops
//  at 1e-6): the tests of the exactness of a path, to round-off
NarrowPhaseSettings tightSettings()
{
    NarrowPhaseSettings s;
    s.tolerance = 1e-9;
    return s;
}
const NarrowPhaseSettings tight = tightSettings();

//- A rotation from a normalised quaternion of four normal draws
Matrix3d randomRotation(std::mt19937_64& gen, std::normal_distribution<double>& N)
{
    return Eigen::Quaterniond(Eigen::Vector4d(N(gen), N(gen), N(gen), N(gen)).normalized()).toRotationMatrix();
}

//- Distance along unit dir at which B, moved there, just touches A (60
//  bisections of [0, 4 bounding radii] on the touching flag)
double touchingDistance
(
    const BodyPose& A,
    const BodyPose& B,
    const Vector3d& dir,
    const NarrowPhaseSettings& s
)
{
    BodyPose moved = B;
    double lo = 0.0, hi = 4*B.shape->boundingRadius();
    for (int b = 0; b < 60; ++b)
    {
        const double mid = 0.5*(lo + hi);
        moved.position = mid*dir;
        (cylinderCylinder(A, moved, nullptr, s).touching ? lo : hi) = mid;
    }
    return lo;
}

//- Body z -> world x, exact entries
Matrix3d axisToX()
{
    Matrix3d R;
    R << 0, 0, 1,
         0, 1, 0,
        -1, 0, 0;
    return R;
}

//- Body z -> world y, exact entries
Matrix3d axisToY()
{
    Matrix3d R;
    R << 1, 0, 0,
         0, 0, 1,
         0, -1, 0;
    return R;
}

//- Closed-form centred support function of a cylinder
double cylinderSupport(const BodyPose& P, const Vector3d& n)
{
    const Vector3d u = P.rotation.col(2);
    const double an = u.dot(n);
    return P.shape->c()*std::abs(an) + P.shape->a()*(n - an*u).norm();
}

//- Projected overlap of two cylinders along unit n
double depthAlong(const BodyPose& A, const BodyPose& B, const Vector3d& n)
{
    return cylinderSupport(A, n) + cylinderSupport(B, n) - n.dot(B.position - A.position);
}

//- Minimum of the depth function along the great circle perpendicular
//  to pole: 20 000 samples, then golden-section refinement of the best
double circleBruteForce(const BodyPose& A, const BodyPose& B, const Vector3d& pole, Vector3d& best)
{
    const Vector3d e1 = pole.unitOrthogonal(), e2 = pole.cross(e1);
    auto at = [&](double t) { return Vector3d(std::cos(t)*e1 + std::sin(t)*e2); };
    const int n = 20000;
    double tBest = 0.0, fBest = 1e300;
    for (int k = 0; k < n; ++k)
    {
        const double t = 2*pi*k/n, f = depthAlong(A, B, at(t));
        if (f < fBest) { fBest = f; tBest = t; }
    }
    double lo = tBest - 2*pi/n, hi = tBest + 2*pi/n;
    const double g = 0.5*(std::sqrt(5.0) - 1);
    for (int k = 0; k < 100; ++k)
    {
        const double a = hi - g*(hi - lo), b = lo + g*(hi - lo);
        (depthAlong(A, B, at(a)) < depthAlong(A, B, at(b)) ? hi : lo) = (depthAlong(A, B, at(a)) < depthAlong(A, B, at(b)) ? b : a);
    }
    best = at(0.5*(lo + hi));
    return std::min(fBest, depthAlong(A, B, best));
}


//- Penetration depth by brute force, independent of the method under
//  test: the exact axis and crossed-axis directions, dense sampling of the
//  two great circles perpendicular to the axes (where the depth function
//  has its ridges), and 50 000 random directions refined by a random
//  search with a shrinking radius around the 8 best (the smooth part)
double bruteForceDepth(const BodyPose& A, const BodyPose& B, Vector3d& bestNormal)
{
    const Vector3d uA = A.rotation.col(2), uB = B.rotation.col(2);
    double best = 1e300;
    auto take = [&](const Vector3d& n, double f) { if (f < best) { best = f; bestNormal = n; } };
    std::vector<Vector3d> axes = {uA, -uA, uB, -uB};
    if (uA.cross(uB).norm() > 1e-9)
    {
        axes.push_back(uA.cross(uB).normalized());
        axes.push_back(-uA.cross(uB).normalized());
    }
    for (const Vector3d& n : axes) take(n, depthAlong(A, B, n));
    for (const Vector3d& pole : {uA, uB})
    {
        Vector3d n;
        const double f = circleBruteForce(A, B, pole, n);
        take(n, f);
    }

    std::mt19937_64 gen(7);
    std::normal_distribution<double> N(0.0, 1.0);
    std::vector<std::pair<double, Vector3d> > seeds;
    for (int k = 0; k < 50000; ++k)
    {
        const Vector3d n = Vector3d(N(gen), N(gen), N(gen)).normalized();
        seeds.push_back(std::make_pair(depthAlong(A, B, n), n));
    }
    std::partial_sort
    (
        seeds.begin(), seeds.begin() + 8, seeds.end(),
        [](const std::pair<double, Vector3d>& a, const std::pair<double, Vector3d>& b)
        { return a.first < b.first; }
    );
    for (int s = 0; s < 8; ++s)
    {
        Vector3d n = seeds[s].second;
        double f = seeds[s].first;
        double radius = 0.03;
        for (int k = 0; k < 4000; ++k)
        {
            const Vector3d m = (n + radius*Vector3d(N(gen), N(gen), N(gen))).normalized();
            const double fm = depthAlong(A, B, m);
            if (fm < f) { f = fm; n = m; }
            else radius = std::max(1e-12, 0.998*radius);
        }
        take(n, f);
    }
    return best;
}


//- Centroid of the part of a cylinder below z = 0, by a fine midpoint
//  grid over the cylinder's body coordinates
Vector3d gridCentroidBelowFloor(const BodyPose& P, int n)
{
    const double a = P.shape->a(), c = P.shape->c();
    Vector3d sum = Vector3d::Zero();
    double vol = 0.0;
    for (int i = 0; i < n; ++i)
    {
        const double z = -c + (i + 0.5)*2*c/n;
        for (int j = 0; j < n; ++j)
        {
            const double x = -a + (j + 0.5)*2*a/n;
            for (int k = 0; k < n; ++k)
            {
                const double y = -a + (k + 0.5)*2*a/n;
                if (x*x + y*y > a*a) continue;
                const Vector3d X = P.position + P.rotation*Vector3d(x, y, z);
                if (X.z() >= 0.0) continue;
                sum += X;
                vol += 1.0;
            }
        }
    }
    return sum/vol;
}

} // anonymous namespace


TEST(CylinderContact, ShapeIsCylinderAndVolumeMatches)
{
    const Superquadric cyl = bedCylinder();
    EXPECT_TRUE(cyl.isCylinder());
    EXPECT_FALSE(Superquadric(r, r, l, 0.05, 1.0).isCylinder());   // the disc of testResting
    EXPECT_FALSE(Superquadric(r, 1.01*r, l, 1e-4, 1.0).isCylinder());
    EXPECT_FALSE(Superquadric(r, r, l, 1e-4, 0.9).isCylinder());
    EXPECT_TRUE(Superquadric(r, r, l, Superquadric::cylinderEps1Limit(), 1.0).isCylinder());
    // the solver keeps the superquadric's volume and inertia: within 1e-4
    // of the true cylinder's at eps1 = 1e-4, 1e-3 at the limit
    const double V = 2*pi*r*r*l;
    const Vector3d I(V*(r*r/4 + l*l/3), V*(r*r/4 + l*l/3), V*r*r/2);
    EXPECT_NEAR(cyl.volume()/V, 1.0, 1e-4);
    EXPECT_NEAR((cyl.inertiaPerDensity().cwiseQuotient(I) - Vector3d::Ones()).cwiseAbs().maxCoeff(), 0.0, 1e-4);
    const Superquadric edge(r, r, l, Superquadric::cylinderEps1Limit(), 1.0);
    EXPECT_NEAR(edge.volume()/V, 1.0, 1e-3);
    std::printf("volume/(2 pi r^2 l) - 1: eps1 = 1e-4: %.2e, eps1 = 1e-3: %.2e\n",
                cyl.volume()/V - 1.0, edge.volume()/V - 1.0);
}


TEST(CylinderContact, PlaneStandingLyingTiltedAnalytic)
{
    const Superquadric cyl = bedCylinder();
    const PlaneWall floor(Vector3d::Zero(), Vector3d::UnitZ());
    const double dl = 2e-5;

    // standing: depth dl, point under the axis, half-way into the overlap
    const ContactGeometry s = bodyPlane(BodyPose(cyl, Vector3d(0.01, 0.02, l - dl)), floor);
    ASSERT_TRUE(s.touching);
    EXPECT_NEAR(s.overlap, dl, 1e-15);
    EXPECT_NEAR((s.normal + Vector3d::UnitZ()).norm(), 0.0, 1e-15);
    EXPECT_NEAR((s.point - Vector3d(0.01, 0.02, -0.5*dl)).norm(), 0.0, 1e-15);

    // lying along x, rotated about its own axis by any angle: the point is
    // under the centre whatever the rotation
    for (double spin : {0.0, 0.3, 1.1, 2.5})
    {
        const Matrix3d R = axisToX()*Eigen::AngleAxisd(spin, Vector3d::UnitZ()).toRotationMatrix();
        const ContactGeometry g = bodyPlane(BodyPose(cyl, Vector3d(0.01, 0.02, r - dl), R), floor);
        ASSERT_TRUE(g.touching);
        EXPECT_NEAR(g.overlap, dl, 1e-15);
        EXPECT_NEAR((g.point - Vector3d(0.01, 0.02, -0.5*dl)).norm(), 0.0, 1e-12) << spin;
    }

    // tilted by theta from standing: depth = l cos(theta) + r sin(theta) - z
    for (double theta : {1e-3, 0.1, 0.5, 0.9, 1.4})
    {
        const Matrix3d R = Eigen::AngleAxisd(theta, Vector3d::UnitY()).toRotationMatrix();
        const double z = l*std::cos(theta) + r*std::sin(theta) - dl;
        const BodyPose P(cyl, Vector3d(0.01, 0.02, z), R);
        const ContactGeometry g = bodyPlane(P, floor);
        ASSERT_TRUE(g.touching);
        EXPECT_NEAR(g.overlap, dl, 1e-15) << theta;
        EXPECT_NEAR(g.point.z(), -0.5*dl, 1e-15);
        // the point is the centroid of the overlap volume: compare with a
        // grid integration (grid step 1/400 of the size; the overlap is
        // resolved for the large overlaps below only)
        EXPECT_NEAR(g.point.y(), 0.02, 1e-15);
        // low side of a tilt about +y is +x (the lowest rim point); once
        // the depth across the face (2 r sin theta) is well above the
        // overlap, only a small region next to the rim point is in
        const double rimX = 0.01 + r*std::cos(theta) - l*std::sin(theta);
        if (2*r*std::sin(theta) > 10*dl)
        {
            EXPECT_NEAR(g.point.x(), rimX, 2*std::sqrt(2*r*dl) + 1e-12) << theta;
        }
        else
        {
            EXPECT_GT(g.point.x(), 0.01 + 1e-9);
            EXPECT_LT(g.point.x(), rimX);
        }
    }

    // larger overlaps: the centroid against a grid integration of the
    // part below the floor (standing tilted with part of the face in,
    // tilted 45 degrees, lying tilted with one end deeper)
    struct Case { Matrix3d R; double depth; };
    const Case cases[] =
    {
        {Eigen::AngleAxisd(0.02, Vector3d::UnitY()).toRotationMatrix(), 2e-4},
        {Eigen::AngleAxisd(0.785, Vector3d(1, 1, 0).normalized()).toRotationMatrix(), 6e-4},
        {axisToX()*Eigen::AngleAxisd(0.03, Vector3d::UnitY()).toRotationMatrix(), 4e-4}
    };
    for (const Case& k : cases)
    {
        const Vector3d u = k.R.col(2);
        const double reach = l*std::abs(u.z()) + r*std::sqrt(1 - u.z()*u.z());
        const BodyPose P(cyl, Vector3d(0.01, 0.02, reach - k.depth), k.R);
        const ContactGeometry g = bodyPlane(P, floor);
        ASSERT_TRUE(g.touching);
        EXPECT_NEAR(g.overlap, k.depth, 1e-15);
        const Vector3d ref = gridCentroidBelowFloor(P, 400);
        EXPECT_NEAR(g.point.x(), ref.x(), 2e-3*r);
        EXPECT_NEAR(g.point.y(), ref.y(), 2e-3*r);
    }

    // separated: negative overlap = minus the gap
    const ContactGeometry f = bodyPlane(BodyPose(cyl, Vector3d(0, 0, l + 1e-5)), floor);
    EXPECT_FALSE(f.touching);
    EXPECT_NEAR(f.overlap, -1e-5, 1e-15);
}


// Fault (b) of the generic path: a round-off axial component (1e-16) of a
// lying cylinder's axis moved the support point to an end rim, and the
// contact point 0.39 mm off the middle of the contact line.
TEST(CylinderContact, LyingCylinderOrientationNoiseKeepsPointCentred)
{
    const Superquadric cyl = bedCylinder();
    const PlaneWall floor(Vector3d::Zero(), Vector3d::UnitZ());
    const Vector3d x(0.01, 0.02, r - 2e-5);
    for (double noise : {1e-16, -1e-16, 3e-15, 1e-13})
    {
        // axis along y with a tiny z component
        const Matrix3d R = Eigen::AngleAxisd(noise, Vector3d::UnitX()).toRotationMatrix()*axisToY();
        ASSERT_NEAR(std::abs(R.col(2).z()), std::abs(std::sin(noise)), 1e-20);
        const ContactGeometry g = bodyPlane(BodyPose(cyl, x, R), floor);
        ASSERT_TRUE(g.touching);
        EXPECT_NEAR(g.point.x(), x.x(), 1e-9) << noise;
        EXPECT_NEAR(g.point.y(), x.y(), 1e-9) << noise;   // middle of the line
        EXPECT_NEAR(g.overlap, 2e-5, 1e-15);
    }
}


TEST(CylinderContact, PairAnalyticConfigurations)
{
    const Superquadric cyl = bedCylinder();
    const Vector3d x0(0.01, 0.02, 0.03);
    const double dl = 2e-5;

    // coaxial stacked, face on face, with a lateral offset: normal z,
    // point in the middle of the overlap of the two discs
    for (double off : {0.0, 1e-3, 4e-3})
    {
        const BodyPose A(cyl, x0), B(cyl, x0 + Vector3d(off, 0, 2*l - dl));
        const ContactGeometry g = bodyBody(A, B);
        ASSERT_TRUE(g.touching);
        EXPECT_NEAR(g.overlap, dl, 1e-15);
        EXPECT_NEAR((g.normal - Vector3d::UnitZ()).norm(), 0.0, 1e-15);
        EXPECT_NEAR((g.point - (x0 + Vector3d(0.5*off, 0, l - 0.5*dl))).norm(), 0.0, 1e-15) << off;
    }

    // parallel side by side, axially offset: normal along the centre line
    // in the plane perpendicular to the axes, point in the middle of the
    // overlapping length
    for (double dz : {0.0, 2e-3})
    {
        const Vector3d off = Vector3d(2*r - dl, 0, dz);
        const BodyPose A(cyl, x0), B(cyl, x0 + off);
        const ContactGeometry g = bodyBody(A, B);
        ASSERT_TRUE(g.touching);
        EXPECT_NEAR(g.overlap, dl, 1e-15);
        EXPECT_NEAR((g.normal - Vector3d::UnitX()).norm(), 0.0, 1e-15);
        EXPECT_NEAR((g.point - (x0 + Vector3d(r - 0.5*dl, 0, 0.5*dz))).norm(), 0.0, 1e-15);
    }
    // in-plane diagonal centre line: depth 2r - |d|
    {
        const Vector3d dir = Vector3d(1, 2, 0).normalized();
        const BodyPose A(cyl, x0), B(cyl, x0 + (2*r - dl)*dir);
        const ContactGeometry g = bodyBody(A, B);
        EXPECT_NEAR(g.overlap, dl, 1e-15);
        EXPECT_NEAR((g.normal - dir).norm(), 0.0, 1e-12);
    }

    // crossed lying cylinders (axes x and y), B on top, crossing off the
    // centres: normal z, depth 2r - dz, point at the crossing
    {
        const BodyPose A(cyl, x0, axisToX());
        const BodyPose B(cyl, x0 + Vector3d(1.5e-3, -1e-3, 2*r - dl), axisToY());
        const ContactGeometry g = bodyBody(A, B);
        ASSERT_TRUE(g.touching);
        EXPECT_NEAR(g.overlap, dl, 1e-15);
        EXPECT_NEAR((g.normal - Vector3d::UnitZ()).norm(), 0.0, 1e-15);
        EXPECT_NEAR((g.point - (x0 + Vector3d(1.5e-3, 0, r - 0.5*dl))).norm(), 0.0, 1e-12);
        // skewed by 30 degrees: the same depth and normal
        const Matrix3d skew = Eigen::AngleAxisd(0.5236, Vector3d::UnitZ()).toRotationMatrix()*axisToY();
        const ContactGeometry h = bodyBody(A, BodyPose(cyl, B.position, skew));
        EXPECT_NEAR(h.overlap, dl, 1e-15);
        EXPECT_NEAR((h.normal - Vector3d::UnitZ()).norm(), 0.0, 1e-12);
    }

    // rim on face: B tilted by theta about y stands on A's top face with
    // its lowest rim point; depth = l - (zB - l cos - r sin) relative to A
    for (double theta : {0.05, 0.4, 1.0})
    {
        const Matrix3d R = Eigen::AngleAxisd(theta, Vector3d::UnitY()).toRotationMatrix();
        const double reach = l*std::cos(theta) + r*std::sin(theta);
        const Vector3d xB = x0 + Vector3d(-1e-3, 0.5e-3, l + reach - dl);
        const BodyPose A(cyl, x0), B(cyl, xB, R);
        const ContactGeometry g = bodyBody(A, B);
        ASSERT_TRUE(g.touching);
        EXPECT_NEAR(g.overlap, dl, 1e-15) << theta;
        EXPECT_NEAR((g.normal - Vector3d::UnitZ()).norm(), 0.0, 1e-15);
        // near B's lowest rim point (x: -r cos + ... on the +x side of a
        // tilt about +y), on A's face plane shifted by -dl/2
        const Vector3d rim = xB + R*Vector3d(r, 0, -l);
        EXPECT_NEAR(g.point.z(), x0.z() + l - 0.5*dl, 1e-15);
        EXPECT_LT((g.point - rim).head<2>().norm(), 2*std::sqrt(2*r*dl/std::sin(theta)));
        // the same with the roles swapped: the normal flips
        const ContactGeometry h = bodyBody(B, A);
        EXPECT_NEAR(h.overlap, dl, 1e-15);
        EXPECT_NEAR((h.normal + Vector3d::UnitZ()).norm(), 0.0, 1e-15);
        EXPECT_NEAR((h.point - g.point).norm(), 0.0, 1e-12);
    }

    // rim on side: B tilted about y leans with its rim on A's side
    {
        const double theta = 0.6;
        const Matrix3d R = Eigen::AngleAxisd(theta, Vector3d::UnitY()).toRotationMatrix();
        const double reach = l*std::sin(theta) + r*std::cos(theta);   // along -x
        const BodyPose A(cyl, x0), B(cyl, x0 + Vector3d(r + reach - dl, 0, 0.5e-3), R);
        const ContactGeometry g = bodyBody(A, B);
        ASSERT_TRUE(g.touching);
        EXPECT_NEAR(g.overlap, dl, 1e-15);
        EXPECT_NEAR((g.normal - Vector3d::UnitX()).norm(), 0.0, 1e-12);
    }

    // just apart in every configuration above: no contact, negative depth
    {
        const BodyPose A(cyl, x0), B(cyl, x0 + Vector3d(0, 0, 2*l + 1e-6));
        EXPECT_FALSE(bodyBody(A, B).touching);
        const BodyPose C(cyl, x0 + Vector3d(2*r + 1e-6, 0, 0));
        EXPECT_FALSE(bodyBody(A, C).touching);
        const BodyPose D(cyl, x0, axisToX()), E(cyl, x0 + Vector3d(0, 0, 2*r + 1e-6), axisToY());
        const ContactGeometry g = bodyBody(D, E);
        EXPECT_FALSE(g.touching);
        EXPECT_NEAR(g.overlap, -1e-6, 1e-15);
    }
}


// Fault (a) of the generic path: at a flat contact (side by side, face on
// face) a warm-start normal that is a little off the contact normal (last
// step's normal, before a small move or rotation) stopped the descent at
// a kink of the support function and overestimated the overlap by 30-70 %
// (face on face) and up to 4x (side by side). The exact path gives the
// analytic overlap and normal from any warm start.
TEST(CylinderContact, StaleWarmStartAtFlatContacts)
{
    const Superquadric cyl = bedCylinder();
    const Vector3d x0(0.01, 0.02, 0.03);
    const double dl = 2e-5;
    std::mt19937_64 gen(5);
    std::uniform_real_distribution<double> U(0.0, 2*pi);
    NarrowPhaseSettings generic;
    generic.exactCylinders = false;
    for (int config = 0; config < 2; ++config)
    {
        const bool side = config == 0;
        const Vector3d nTrue = side ? Vector3d::UnitX() : Vector3d::UnitZ();
        const Vector3d off = side ? Vector3d(2*r - dl, 0, 0) : Vector3d(0, 0, 2*l - dl);
        const BodyPose A(cyl, x0), B(cyl, x0 + off);
        for (double staleAngle : {1e-3, 1e-2, 3e-2, 1e-1})
        {
            double worstOld = 0.0;
            for (int k = 0; k < 50; ++k)
            {
                const Vector3d tilt = Eigen::AngleAxisd(U(gen), nTrue).toRotationMatrix()*nTrue.unitOrthogonal();
                const Vector3d warm = Eigen::AngleAxisd(staleAngle, tilt).toRotationMatrix()*nTrue;
                const ContactGeometry g = bodyBody(A, B, &warm);
                ASSERT_TRUE(g.touching);
                EXPECT_NEAR(g.overlap, dl, 1e-15) << side << " " << staleAngle;
                EXPECT_NEAR((g.normal - nTrue).norm(), 0.0, 1e-12);
                const ContactGeometry old = bodyBody(A, B, &warm, generic);
                worstOld = std::max(worstOld, old.overlap/dl - 1.0);
            }
            std::printf("%s, warm normal %.0e rad off: exact path exact; generic path overlap up to +%.0f %%\n",
                        side ? "side by side" : "face on face", staleAngle, 100*worstOld);
        }
    }

    // a moved and rotated pair, warm-started from the normal before the
    // move: the brute-force depth
    for (int k = 0; k < 6; ++k)
    {
        const Vector3d off = (k % 2 == 0) ? Vector3d(2*r - dl, 0, 0) : Vector3d(0, 0, 2*l - dl);
        const BodyPose A(cyl, x0);
        const ContactGeometry g0 = bodyBody(A, BodyPose(cyl, x0 + off));
        const Matrix3d R = Eigen::AngleAxisd(0.01*(k + 1), Vector3d(0.3, 1, 0.2).normalized()).toRotationMatrix();
        const BodyPose B(cyl, x0 + off + Vector3d(-2e-6, 1e-4*k, 3e-5), R);
        Vector3d nRef;
        const double ref = bruteForceDepth(A, B, nRef);
        const ContactGeometry g = bodyBody(A, B, &g0.normal);
        ASSERT_EQ(g.touching, ref > 0.0);
        EXPECT_LE(g.overlap, ref + 1e-15) << k;
        EXPECT_GE(g.overlap, ref - 1e-6*r) << k;
    }
}


// Random configurations: the depth is the brute-force minimum of the
// closed-form depth function (never above it, at most 1e-6 r below it),
// cold and warm-started after a small move; (also passed with 2 x 1000
// more cold cases, seeds 12 and 13);
// the generic superquadric path (eps1 = 1e-4) agrees where its supports
// are unique (rim against rim: the normal is well away from the axes and
// their perpendicular planes) to the superquadric rounding, 1e-4 r.
TEST(CylinderContact, RandomPairsMatchBruteForceAndGeneric)
{
    const Superquadric cyl = bedCylinder();
    std::mt19937_64 gen(11);
    std::normal_distribution<double> N(0.0, 1.0);
    NarrowPhaseSettings generic;
    generic.exactCylinders = false;
    int tested = 0, compared = 0, iterSum = 0, warmTested = 0, warmIterSum = 0;
    for (int k = 0; k < 400; ++k)
    {
        const Matrix3d RA = randomRotation(gen, N);
        const Matrix3d RB = randomRotation(gen, N);
        const Vector3d dir = Vector3d(N(gen), N(gen), N(gen)).normalized();
        const BodyPose A(cyl, Vector3d::Zero(), RA);
        // place B at touching distance along dir, then 2e-5 closer
        BodyPose B(cyl, Vector3d::Zero(), RB);
        B.position = (touchingDistance(A, B, dir, NarrowPhaseSettings()) - 2e-5)*dir;
        Vector3d nRef;
        const double ref = bruteForceDepth(A, B, nRef);
        const ContactGeometry g = bodyBody(A, B, nullptr, tight);
        EXPECT_EQ(g.touching, ref > 0.0) << k;
        if (!g.touching)
        {
            // a separating axis: negative projected overlap
            EXPECT_LT(depthAlong(A, B, g.normal), 0.0);
            continue;
        }
        // never above the brute-force minimum (an upper bound), and not
        // below it by more than its resolution
        EXPECT_LE(g.overlap, ref + 1e-15) << k;
        EXPECT_GE(g.overlap, ref - 1e-6*r) << k;
        if (g.overlap > ref + 1e-12)
        {
            std::printf("case %d: exact %.6e at n = (%.5f %.5f %.5f), brute force %.6e at (%.5f %.5f %.5f); "
                        "uA.n %.2e uB.n %.2e\n", k, g.overlap, g.normal.x(), g.normal.y(), g.normal.z(),
                        ref, nRef.x(), nRef.y(), nRef.z(), RA.col(2).dot(nRef), RB.col(2).dot(nRef));
        }
        EXPECT_NEAR(depthAlong(A, B, g.normal), g.overlap, 1e-15);
        iterSum += g.iterations;
        ++tested;

        // the next step: B moved by 1 um and turned by 1e-3 rad; warm
        // started from this normal, the same as cold and as brute force
        if (k < 150)
        {
            const Vector3d axis = Vector3d(N(gen), N(gen), N(gen)).normalized();
            const BodyPose B2
            (
                cyl, B.position + 1e-6*Vector3d(N(gen), N(gen), N(gen)).normalized(),
                Eigen::AngleAxisd(1e-3, axis).toRotationMatrix()*RB
            );
            Vector3d n2;
            const double ref2 = bruteForceDepth(A, B2, n2);
            const ContactGeometry w = bodyBody(A, B2, &g.normal, tight);
            const ContactGeometry c = bodyBody(A, B2, nullptr, tight);
            EXPECT_EQ(w.touching, ref2 > 0.0) << k;
            if (ref2 > 0.0)
            {
                EXPECT_LE(w.overlap, ref2 + 1e-15) << k;
                EXPECT_GE(w.overlap, ref2 - 1e-6*r) << k;
                EXPECT_NEAR(w.overlap, c.overlap, 1e-12*r) << k;
                warmIterSum += w.iterations;
                ++warmTested;
            }
        }

        const Vector3d uA = RA.col(2), uB = RB.col(2);
        const double margin = 0.05;
        const bool rimRim = std::abs(uA.dot(g.normal)) > margin && std::abs(uB.dot(g.normal)) > margin
            && (g.normal - uA.dot(g.normal)*uA).norm() > margin && (g.normal - uB.dot(g.normal)*uB).norm() > margin;
        if (!rimRim) continue;
        const ContactGeometry s = bodyBody(A, B, nullptr, generic);
        if (!s.converged) continue;
        EXPECT_NEAR(s.overlap, g.overlap, 1e-4*r) << k;
        EXPECT_NEAR((s.normal - g.normal).norm(), 0.0, 2e-2) << k;
        EXPECT_NEAR((s.point - g.point).norm(), 0.0, 1e-2*r) << k;
        ++compared;
    }
    std::printf("random pairs: %d against brute force, %d against the generic path, mean %.1f iterations; "
                "%d moved and warm-started, mean %.1f iterations\n",
                tested, compared, double(iterSum)/tested, warmTested, double(warmIterSum)/std::max(1, warmTested));
    EXPECT_GE(warmTested, 100);
    EXPECT_GE(compared, 30);
}


// Crossed lying cylinders warm-started from a normal tilted slightly off
// the crossing direction (on A's side circle, as after a small move): the
// circle search stops on the corner where it meets B's side, with the
// cold-start depth and normal, instead of halving its step against it
TEST(CylinderContact, CrossedSidesWarmStartEndsOnTheCorner)
{
    const Superquadric cyl = bedCylinder();
    const Vector3d x0(0.01, 0.02, 0.03);
    const double dl = 2e-5;
    const BodyPose A(cyl, x0, axisToX());
    for (double skew : {0.3, 0.9, 1.5707963})
    {
        const Matrix3d RB = Eigen::AngleAxisd(skew, Vector3d::UnitZ()).toRotationMatrix()*axisToX();
        const BodyPose B(cyl, x0 + Vector3d(1e-3, -5e-4, 2*r - dl), RB);
        const ContactGeometry cold = bodyBody(A, B);
        ASSERT_TRUE(cold.touching);
        EXPECT_NEAR(cold.overlap, dl, 1e-15);
        for (double tilt : {1e-6, 1e-5, 1e-4})
        {
            // rotate about A's axis: stays on A's side circle, off B's
            const Vector3d warm = Eigen::AngleAxisd(tilt, Vector3d::UnitX()).toRotationMatrix()*Vector3d::UnitZ();
            const ContactGeometry g = bodyBody(A, B, &warm);
            ASSERT_TRUE(g.touching) << skew << " " << tilt;
            EXPECT_NEAR(g.overlap, cold.overlap, 1e-15) << skew << " " << tilt;
            EXPECT_NEAR((g.normal - cold.normal).norm(), 0.0, 1e-12) << skew << " " << tilt;
            EXPECT_NEAR((g.point - cold.point).norm(), 0.0, 1e-12) << skew << " " << tilt;
            EXPECT_LE(g.iterations, 2) << skew << " " << tilt;
        }
    }
}


// Last step's crossing of the sides still optimal: the path skips following
// a side circle to it (cylinderCylinder) and must give what following it
// gives (detail::cylinderCylinderFullWarmPath) to round-off. Random crossed
// pairs (sides touching at random skews and offsets along the axes), and
// random pairs of any orientation, each moved and turned a little after
// the cold start and warm-started from its normal.
TEST(CylinderContact, FollowedCrossingMatchesFullWarmPath)
{
    const Superquadric cyl = bedCylinder();
    std::mt19937_64 gen(23);
    std::normal_distribution<double> N(0.0, 1.0);
    std::uniform_real_distribution<double> U(-1.0, 1.0);
    int compared = 0, skipped = 0;
    for (int k = 0; k < 2000; ++k)
    {
        const bool crossed = k < 1500;
        Matrix3d RA, RB;
        Vector3d xB;
        if (crossed)
        {
            // A along a random direction, B crossing it at a random skew,
            // their sides overlapping by up to 2 % of r
            RA = randomRotation(gen, N);
            const Vector3d uA = RA.col(2), e1 = uA.unitOrthogonal(), e2 = uA.cross(e1);
            const double phi = pi*U(gen);
            const Vector3d n = std::cos(phi)*e1 + std::sin(phi)*e2;   // side normal of A
            const double skew = (0.05 + 0.95*0.5*(1.0 + U(gen)))*0.5*pi;
            const Vector3d uB = Eigen::AngleAxisd(skew, n).toRotationMatrix()*uA;
            RB = Eigen::Quaterniond::FromTwoVectors(Vector3d::UnitZ(), uB).toRotationMatrix();
            const double overlap = 0.02*r*0.5*(1.0 + U(gen));
            xB = (2*r - overlap)*n + 0.8*l*U(gen)*uA + 0.8*l*U(gen)*uB;
        }
        else
        {
            RA = randomRotation(gen, N);
            RB = randomRotation(gen, N);
            xB = 1.6*r*Vector3d(N(gen), N(gen), N(gen)).normalized();
        }
        const BodyPose A(cyl, Vector3d::Zero(), RA);
        const BodyPose B(cyl, xB, RB);
        const ContactGeometry cold = cylinderCylinder(A, B);
        // the next step: B moved by up to 1 um and turned by up to 1e-4 rad
        const Vector3d turnAxis = Vector3d(N(gen), N(gen), N(gen)).normalized();
        const BodyPose B2
        (
            cyl, xB + 1e-6*0.5*(1.0 + U(gen))*Vector3d(N(gen), N(gen), N(gen)).normalized(),
            Eigen::AngleAxisd(1e-4*0.5*(1.0 + U(gen)), turnAxis).toRotationMatrix()*RB
        );
        const ContactGeometry fast = cylinderCylinder(A, B2, &cold.normal);
        const ContactGeometry full = detail::cylinderCylinderFullWarmPath(A, B2, &cold.normal);
        ASSERT_EQ(fast.touching, full.touching) << k;
        EXPECT_EQ(fast.converged, full.converged) << k;
        EXPECT_NEAR(fast.overlap, full.overlap, 1e-14*r) << k;
        EXPECT_NEAR((fast.normal - full.normal).norm(), 0.0, 1e-13) << k;
        EXPECT_NEAR((fast.point - full.point).norm(), 0.0, 1e-11*r) << k;
        ++compared;
        if (fast.iterations == 0 && full.iterations > 0) ++skipped;
    }
    std::printf("followed crossings: %d warm starts compared, %d took the shortcut\n", compared, skipped);
    EXPECT_GE(skipped, 500);
}


// The warm separating-axis exit (before the rest of the pair set-up) and a
// warm normal of squared norm 1 taken as it is: the separated result is the
// depth along the warm normal, and a warm normal off unit length by
// round-off gives the same result to round-off
TEST(CylinderContact, WarmSeparatedExitMatchesDepthAlongWarmNormal)
{
    const Superquadric cyl = bedCylinder();
    std::mt19937_64 gen(31);
    std::normal_distribution<double> N(0.0, 1.0);
    int separated = 0, asIs = 0;
    for (int k = 0; k < 2000; ++k)
    {
        const Matrix3d RA = randomRotation(gen, N);
        const Matrix3d RB = randomRotation(gen, N);
        const Vector3d xB = (1.6 + 1.6*std::abs(N(gen)))*r*Vector3d(N(gen), N(gen), N(gen)).normalized();
        const BodyPose A(cyl, Vector3d::Zero(), RA);
        const BodyPose B(cyl, xB, RB);
        // last step's normal: the cold result, tilted by up to ~0.05 rad
        const ContactGeometry cold = cylinderCylinder(A, B, nullptr, tight);
        const Vector3d warm = (cold.normal + 0.05*Vector3d(N(gen), N(gen), N(gen))).normalized();
        if (warm.squaredNorm() == 1.0) ++asIs;
        const ContactGeometry g = cylinderCylinder(A, B, &warm, tight);
        // off unit length by a few ulp: normalised inside
        const Vector3d offUnit = (1.0 + 4e-16)*warm;
        const ContactGeometry h = cylinderCylinder(A, B, &offUnit, tight);
        ASSERT_EQ(g.touching, h.touching) << k;
        EXPECT_NEAR(g.overlap, h.overlap, 1e-14*r) << k;
        EXPECT_NEAR((g.normal - h.normal).norm(), 0.0, 1e-12) << k;
        EXPECT_NEAR((g.point - h.point).norm(), 0.0, 1e-10*r) << k;
        const double along = depthAlong(A, B, warm.normalized());
        if (along < 0.0)
        {
            // separated along the warm normal: that is the result, at once
            ++separated;
            EXPECT_FALSE(cold.touching) << k;
            EXPECT_FALSE(g.touching) << k;
            EXPECT_EQ(g.iterations, 0) << k;
            EXPECT_NEAR(g.overlap, along, 1e-15*r) << k;
            EXPECT_NEAR((g.normal - warm.normalized()).norm(), 0.0, 1e-16) << k;
        }
        else if (g.touching)
        {
            // not separated there: the full path, which the cold start agrees with
            EXPECT_NEAR(g.overlap, cold.overlap, 1e-12*r) << k;
        }
    }
    std::printf("warm separated exits: %d of 2000 (%d warm normals of squared norm 1)\n", separated, asIs);
    EXPECT_GE(separated, 200);
}


// The default tolerance against the tight one, on bed-like warm starts
// (random touching pairs, then B moved by up to 1 um and turned by up to
// 1e-4 rad, as a step of the packed bed does): the overlap to 1e-10 of the
// radius (~1e-8 of a bed overlap of 2e-5 m) and the normal to 1e-5 rad,
// the errors that stopping the Newton iterations at 1e-6 of the body size
// allows (depth ~ gradient^2/curvature, normal ~ gradient/curvature)
TEST(CylinderContact, DefaultToleranceAgreesWithTight)
{
    const Superquadric cyl = bedCylinder();
    std::mt19937_64 gen(41);
    std::normal_distribution<double> N(0.0, 1.0);
    std::uniform_real_distribution<double> U(0.0, 1.0);
    double worstOverlap = 0.0, worstNormal = 0.0, worstPoint = 0.0;
    int compared = 0, fewer = 0;
    for (int k = 0; k < 600; ++k)
    {
        const Matrix3d RA = randomRotation(gen, N);
        const Matrix3d RB = randomRotation(gen, N);
        const Vector3d dir = Vector3d(N(gen), N(gen), N(gen)).normalized();
        const BodyPose A(cyl, Vector3d::Zero(), RA);
        BodyPose B(cyl, Vector3d::Zero(), RB);
        B.position = (touchingDistance(A, B, dir, tight) - 2e-5*U(gen))*dir;
        const ContactGeometry last = cylinderCylinder(A, B, nullptr, tight);
        const Vector3d axis = Vector3d(N(gen), N(gen), N(gen)).normalized();
        const BodyPose B2
        (
            cyl, B.position + 1e-6*U(gen)*Vector3d(N(gen), N(gen), N(gen)).normalized(),
            Eigen::AngleAxisd(1e-4*U(gen), axis).toRotationMatrix()*RB
        );
        const ContactGeometry t = cylinderCylinder(A, B2, &last.normal, tight);
        const ContactGeometry d = cylinderCylinder(A, B2, &last.normal);
        ASSERT_EQ(t.touching, d.touching) << k;
        if (!t.touching) continue;
        EXPECT_TRUE(d.converged) << k;
        EXPECT_LE(d.iterations, t.iterations) << k;
        worstOverlap = std::max(worstOverlap, std::abs(d.overlap - t.overlap));
        worstNormal = std::max(worstNormal, (d.normal - t.normal).norm());
        worstPoint = std::max(worstPoint, (d.point - t.point).norm());
        ++compared;
        if (d.iterations < t.iterations) ++fewer;
    }
    std::printf("default vs tight tolerance: %d warm contacts, %d with fewer iterations; worst overlap "
                "%.2e r, normal %.2e, point %.2e r\n",
                compared, fewer, worstOverlap/r, worstNormal, worstPoint/r);
    EXPECT_GE(compared, 400);
    EXPECT_GE(fewer, 10);
    EXPECT_LE(worstOverlap, 1e-10*r);
    EXPECT_LE(worstNormal, 1e-5);
    EXPECT_LE(worstPoint, 1e-4*r);
}


// Shallow circular segments (every relative sagitta q <= 0.1, 19 in 20
// of a bed's face and wall contacts) are summed by a series instead of the
// general path's asin and x - sin x: both against the segment in long
// double (x - sin x by its series where it cancels), on
// random sets of 8 sagittae linear in the Gauss coordinate as the overlap
// centroid makes them. The series is accurate to round-off; the general
// path loses up to ~1e-11 of the area of the shallowest segments to the
// cancellation, so the two agree to that.
TEST(CylinderContact, ShallowSegmentsMatchGeneralPath)
{
    std::mt19937_64 gen(37);
    std::uniform_real_distribution<double> U(0.0, 1.0);
    const double nodes[8] =
    {
        -0.9602898564975363, -0.7966664774136267, -0.5255324099163290, -0.1834346424956498,
         0.1834346424956498,  0.5255324099163290,  0.7966664774136267,  0.9602898564975363
    };
    double worstSeries = 0.0, worstGeneral = 0.0;
    for (int k = 0; k < 20000; ++k)
    {
        // sagittae from qHi at one end to qLo at the other, qHi spread
        // over decades down to 1e-8 (a lying side: nearly equal; a tilted
        // rim: down to 0)
        const double qHi = 0.1*std::pow(1e-7, U(gen));
        const double qLo = k % 2 ? 0.0 : qHi*U(gen);
        double q[8];
        for (int i = 0; i < 8; ++i) q[i] = 0.5*(qHi + qLo) - 0.5*(qHi - qLo)*nodes[i];
        double aS[8], mS[8], aG[8], mG[8];
        detail::circularSegments(r, q, true, aS, mS);
        detail::circularSegments(r, q, false, aG, mG);
        for (int i = 0; i < 8; ++i)
        {
            // x - sin x, x = 2 alpha, by its series below x = 0.05 (to x^13)
            const long double Q = q[i];
            const long double x = 4*std::asin(std::sqrt(Q/2)), x2 = x*x;
            const long double xMinusSin = x < 0.05L
              ? x*x2*(1.0L/6 - x2*(1.0L/120 - x2*(1.0L/5040 - x2*(1.0L/362880 - x2/39916800.0L))))
              : x - std::sin(x);
            const long double exact = 0.5L*r*r*xMinusSin;
            worstSeries = std::max(worstSeries, double(std::abs(aS[i] - exact)/exact));
            worstGeneral = std::max(worstGeneral, double(std::abs(aG[i] - aS[i])/exact));
            EXPECT_EQ(mS[i], mG[i]) << k;
        }
    }
    std::printf
    (
        "shallow segments: series vs long double %.2e, general path vs series %.2e\n",
        worstSeries, worstGeneral
    );
    EXPECT_LE(worstSeries, 1e-14);
    EXPECT_LE(worstGeneral, 1e-10);
}
