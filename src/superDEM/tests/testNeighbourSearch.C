// Linked-cell search vs brute force; oriented-box separating-axis test vs
// an independent corner-projection implementation.

#include "superDEM/BroadPhase.H"
#include "superDEM/NeighbourSearch.H"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <random>

using namespace superDEM;
using Eigen::Vector3d;

TEST(NeighbourSearch, EqualsBruteForce)
{
    std::mt19937 gen(5);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const int sizes[] = {0, 1, 2, 50, 400, 2000};
    for (int n : sizes)
    {
        for (int trial = 0; trial < 3; ++trial)
        {
            std::vector<Vector3d> x(n);
            std::vector<double> r(n);
            const double L = (trial == 2) ? 0.1 : 1.0;   // dense and sparse
            for (int i = 0; i < n; ++i)
            {
                x[i] = Vector3d(u(gen), u(gen)*0.5, u(gen)*2.0)*L;
                r[i] = 0.005 + 0.03*u(gen)*u(gen);         // polydisperse
            }
            if (n > 10) x[3] = x[2];                       // coincident centres
            NeighbourSearch ns;
            ns.build(x, r, trial == 1 ? 0.01 : 0.0);
            const auto ref = NeighbourSearch::bruteForce(x, r, trial == 1 ? 0.01 : 0.0);
            EXPECT_EQ(ns.pairs(), ref) << "n = " << n << " trial " << trial;
            if (n >= 400) { EXPECT_GT(ref.size(), 0u); }
        }
    }
    // a line of particles (degenerate bounding box)
    std::vector<Vector3d> x;
    std::vector<double> r;
    for (int i = 0; i < 100; ++i) { x.push_back(Vector3d(0.019*i, 0, 0)); r.push_back(0.01); }
    NeighbourSearch ns;
    ns.build(x, r);
    EXPECT_EQ(ns.pairs().size(), 99u);
    EXPECT_EQ(ns.pairs(), NeighbourSearch::bruteForce(x, r));
}


namespace
{

//- Reference: project the 8 corners of each box on each of the 15 axes
bool overlapReference(const OrientedBox& A, const OrientedBox& B)
{
    std::vector<Vector3d> axes;
    for (int i = 0; i < 3; ++i) axes.push_back(A.axes.col(i));
    for (int j = 0; j < 3; ++j) axes.push_back(B.axes.col(j));
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
        {
            const Vector3d c = A.axes.col(i).cross(B.axes.col(j));
            if (c.norm() > 1e-9) axes.push_back(c.normalized());
        }
    auto range = [](const OrientedBox& b, const Vector3d& ax, double& lo, double& hi)
    {
        lo = 1e300; hi = -1e300;
        for (int s = 0; s < 8; ++s)
        {
            const Vector3d corner = b.centre
                + b.axes*Vector3d((s & 1 ? 1 : -1)*b.halfExtents.x(),
                                  (s & 2 ? 1 : -1)*b.halfExtents.y(),
                                  (s & 4 ? 1 : -1)*b.halfExtents.z());
            lo = std::min(lo, ax.dot(corner));
            hi = std::max(hi, ax.dot(corner));
        }
    };
    for (const Vector3d& ax : axes)
    {
        double la, ha, lb, hb;
        range(A, ax, la, ha);
        range(B, ax, lb, hb);
        if (ha < lb || hb < la) return false;
    }
    return true;
}

} // anonymous namespace


TEST(BroadPhase, SeparatingAxisTestMatchesReference)
{
    std::mt19937 gen(9);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    int nOverlap = 0, nSeparated = 0;
    BroadPhase bp;
    for (int k = 0; k < 20000; ++k)
    {
        OrientedBox A, B;
        A.centre = Vector3d(u(gen), u(gen), u(gen))*1.5;
        B.centre = Vector3d(u(gen), u(gen), u(gen))*1.5;
        A.axes = Eigen::Quaterniond(u(gen), u(gen), u(gen), u(gen)).normalized().toRotationMatrix();
        B.axes = Eigen::Quaterniond(u(gen), u(gen), u(gen), u(gen)).normalized().toRotationMatrix();
        A.halfExtents = Vector3d(0.1 + std::abs(u(gen)), 0.05 + 0.3*std::abs(u(gen)), 0.5);
        B.halfExtents = Vector3d(0.5, 0.1 + std::abs(u(gen)), 0.05);
        const bool ref = overlapReference(A, B);
        EXPECT_EQ(separatingAxis(A, B) < 0, ref) << k;
        (ref ? nOverlap : nSeparated)++;
        // hint does not change the answer
        for (int h = 0; h < 15; h += 7) EXPECT_EQ(separatingAxis(A, B, h) < 0, ref);
        EXPECT_EQ(bp.mayTouch(static_cast<std::uint64_t>(k % 7), A, B), ref);
    }
    EXPECT_GT(nOverlap, 1000);
    EXPECT_GT(nSeparated, 1000);

    // repeated query of the same separated pair hits the cache
    OrientedBox A, B;
    A.centre = Vector3d::Zero(); B.centre = Vector3d(0, 0, 3);
    A.axes = B.axes = Eigen::Matrix3d::Identity();
    A.halfExtents = B.halfExtents = Vector3d::Ones();
    BroadPhase cache;
    for (int s = 0; s < 5; ++s) { cache.beginStep(); EXPECT_FALSE(cache.mayTouch(1, A, B)); }
    EXPECT_EQ(cache.cacheHits(), 4);
}
