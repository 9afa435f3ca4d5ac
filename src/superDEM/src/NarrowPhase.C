// Narrow-phase contact detection (see NarrowPhase.H for the method)

#include "superDEM/NarrowPhase.H"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

namespace superDEM
{

namespace
{

//- Difference of the deepest points, G(n) = s_A(n) - s_B(-n); delta = n.G
inline Eigen::Vector3d supportDifference
(
    const BodyPose& A,
    const BodyPose& B,
    const Eigen::Vector3d& n
)
{
    return A.supportPoint(n) - B.supportPoint(-n);
}

} // anonymous namespace


ContactGeometry sphereSphere
(
    const Eigen::Vector3d& xA, double rA,
    const Eigen::Vector3d& xB, double rB
)
{
    ContactGeometry g;
    const Eigen::Vector3d d = xB - xA;
    const double dist = d.norm();
    g.normal = dist > 0.0 ? Eigen::Vector3d(d/dist) : Eigen::Vector3d::UnitZ();
    g.overlap = rA + rB - dist;
    g.touching = g.overlap > 0.0;
    // Midway between the two surface points along the centre line
    g.point = xA + (rA - 0.5*g.overlap)*g.normal;
    return g;
}


ContactGeometry spherePlane(const Eigen::Vector3d& x, double r, const PlaneWall& w)
{
    ContactGeometry g;
    g.normal = -w.normal;
    g.overlap = r - w.signedDistance(x);
    g.touching = g.overlap > 0.0;
    g.point = x + (r - 0.5*g.overlap)*g.normal;
    return g;
}


ContactGeometry bodyPlane
(
    const BodyPose& A,
    const PlaneWall& w,
    const NarrowPhaseSettings& s
)
{
    const Superquadric& sq = *A.shape;
    if (sq.isSphere()) return spherePlane(A.position, sq.a(), w);
    if (s.exactCylinders && sq.isCylinder()) return cylinderPlane(A, w);

    ContactGeometry g;
    g.normal = -w.normal;
    const Eigen::Vector3d deepest = A.supportPoint(-w.normal);
    g.overlap = -w.signedDistance(deepest);
    g.touching = g.overlap > 0.0;
    Eigen::Vector3d p = deepest;

    if (g.touching && std::min(sq.eps1(), sq.eps2()) < s.blockyThreshold)
    {
        // Depth-weighted centroid of the penetrating surface samples,
        // including the exact deepest point with weight = overlap
        Eigen::Vector3d sum = g.overlap*deepest;
        double wsum = g.overlap;
        // Depth of a sample b is -(d0 + nb.b) with the wall normal in the
        // body frame, so only penetrating samples are moved to the world
        const Eigen::Vector3d nb = A.rotation.transpose()*w.normal;
        const double d0 = w.signedDistance(A.position);
        for (const Eigen::Vector3d& b : sq.surfaceSamples())
        {
            const double depth = -(d0 + nb.dot(b));
            if (depth > 0.0)
            {
                sum += depth*(A.position + A.rotation*b);
                wsum += depth;
            }
        }
        p = sum/wsum;
    }
    // Put the point half-way into the overlap layer
    g.point = p + (w.signedDistance(p) + 0.5*g.overlap)*g.normal;
    return g;
}


double projectedOverlap(const BodyPose& A, const BodyPose& B, const Eigen::Vector3d& n)
{
    return n.dot(supportDifference(A, B, n));
}


namespace
{

//- The Newton step (u, v) on the unit sphere at the normal n of bodyBody,
//  n + u t1 + v t2: the Hessian of the depth by forward differences of the
//  support points (step fdStep; its O(h) error only affects the
//  convergence rate, not the converged normal), shifted where it is not
//  convex (or not smooth)
inline Eigen::Vector2d sphereNewtonStep
(
    const BodyPose& A,
    const BodyPose& B,
    const Eigen::Vector3d& n,
    const Eigen::Vector3d& G,
    const Eigen::Vector3d& t1,
    const Eigen::Vector3d& t2,
    const Eigen::Vector2d& grad,
    double delta,
    double size,
    double centreDistance
)
{
    const double fdStep = 1e-6;
    // Hessian of delta(normalise(n + u t1 + v t2)) at u = v = 0
    Eigen::Matrix2d H;
    for (int j = 0; j < 2; ++j)
    {
        const Eigen::Vector3d tj = (j == 0) ? t1 : t2;
        const Eigen::Vector3d dG = (supportDifference(A, B, (n + fdStep*tj).normalized()) - G)/fdStep;
        H(0, j) = t1.dot(dG);
        H(1, j) = t2.dot(dG);
    }
    H = 0.5*(H + H.transpose()).eval();
    H -= delta*Eigen::Matrix2d::Identity();

    Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(H);
    const double lMin = es.eigenvalues()(0);
    const double floorH = 1e-3*size;
    Eigen::Vector2d step;
    if (lMin > floorH && std::isfinite(lMin))
    {
        step = -H.ldlt().solve(grad);
    }
    else
    {
        // Not convex here (or non-smooth): shifted Newton step
        const double shift = std::max(0.0, -lMin) + floorH + centreDistance;
        step = -(H + shift*Eigen::Matrix2d::Identity()).ldlt().solve(grad);
    }
    if (!step.allFinite()) step = -grad/size;
    return step;
}

} // anonymous namespace


ContactGeometry bodyBody
(
    const BodyPose& A,
    const BodyPose& B,
    const Eigen::Vector3d* warmNormal,
    const NarrowPhaseSettings& s
)
{
    if (A.shape->isSphere() && B.shape->isSphere())
    {
        return sphereSphere(A.position, A.shape->a(), B.position, B.shape->a());
    }
    if (s.exactCylinders && A.shape->isCylinder() && B.shape->isCylinder())
    {
        return cylinderCylinder(A, B, warmNormal, s);
    }

    const Eigen::Vector3d d = B.position - A.position;
    const double size = A.shape->boundingRadius() + B.shape->boundingRadius();
    const double gradTol = s.tolerance*size;

    // Support points of A along m and of B along -m; returns the projected
    // overlap m.(s_A - s_B)
    auto evaluate = [&A, &B]
    (
        const Eigen::Vector3d& m, Eigen::Vector3d& sA, Eigen::Vector3d& sB
    )
    {
        sA = A.supportPoint(m);
        sB = B.supportPoint(-m);
        return m.dot(sA - sB);
    };

    // ---- starting normal: warm start, else best of the candidate axes
    Eigen::Vector3d n = Eigen::Vector3d::UnitZ();
    Eigen::Vector3d pA = Eigen::Vector3d::Zero(), pB = Eigen::Vector3d::Zero();
    double delta = 1e300;
    auto consider = [&](Eigen::Vector3d c)
    {
        const double len = c.norm();
        if (!(len > 0.0)) return;
        c /= len;
        Eigen::Vector3d cA, cB;
        const double dc = evaluate(c, cA, cB);
        if (dc < delta) { delta = dc; n = c; pA = cA; pB = cB; }
    };
    if (warmNormal) consider(*warmNormal);
    if (!warmNormal || !(delta < 1e300))
    {
        // New contact: the centre line and the six face axes
        consider(d);
        for (int k = 0; k < 3; ++k)
        {
            Eigen::Vector3d ea = A.rotation.col(k);
            Eigen::Vector3d eb = B.rotation.col(k);
            consider(ea.dot(d) >= 0.0 ? ea : Eigen::Vector3d(-ea));
            consider(eb.dot(d) >= 0.0 ? eb : Eigen::Vector3d(-eb));
        }
    }

    ContactGeometry g;
    g.converged = false;
    if (delta < 0.0)
    {
        // Separating axis found
        g.touching = false;
        g.normal = n;
        g.overlap = delta;
        g.converged = true;
        return g;
    }

    // ---- damped Newton on the unit sphere (sphereNewtonStep). Support
    // points at the current normal are kept from the last evaluation
    int it = 0;
    for (; it < s.maxIterations; ++it)
    {
        const Eigen::Vector3d G = pA - pB;
        delta = n.dot(G);
        const Eigen::Vector3d t1 = n.unitOrthogonal();
        const Eigen::Vector3d t2 = n.cross(t1);
        const Eigen::Vector2d grad(t1.dot(G), t2.dot(G));
        if (grad.norm() <= gradTol) { g.converged = true; break; }

        Eigen::Vector2d step =
            sphereNewtonStep(A, B, n, G, t1, t2, grad, delta, size, d.norm());
        const double maxStep = 0.3;
        if (step.norm() > maxStep) step *= maxStep/step.norm();


        // Armijo backtracking (six halvings: a step that still fails is
        // stopped by a kink of a blocky shape, where the depth is converged)
        const double slope = grad.dot(step);
        // When even the full step predicts a decrease below the stagnation
        // threshold, any accepted shorter step would end the iteration as
        // stagnated with a depth change below 1e-9 size: try the full step
        // only (saves five support evaluations at resting contacts)
        const int halvings = (-slope <= 1e-9*size) ? 1 : 6;
        double alpha = 1.0;
        bool accepted = false;
        Eigen::Vector3d nNew = n, aNew = pA, bNew = pB;
        double deltaNew = delta;
        for (int ls = 0; ls < halvings; ++ls)
        {
            nNew = (n + alpha*(step(0)*t1 + step(1)*t2)).normalized();
            deltaNew = evaluate(nNew, aNew, bNew);
            if (deltaNew <= delta + 1e-4*alpha*slope) { accepted = true; break; }
            alpha *= 0.5;
        }
        if (!accepted) { g.converged = grad.norm() <= 1e3*gradTol; break; }
        const double decrease = delta - deltaNew;
        n = nNew;
        pA = aNew;
        pB = bNew;
        delta = deltaNew;
        if (decrease <= 1e-9*size && delta >= 0.0)
        {
            // Stagnation at a kink or flat point of a support function
            // (blocky shapes): the depth is converged, the normal may
            // still wander inside a tiny cone
            g.converged = true;
            ++it;
            break;
        }
        if (delta < 0.0)
        {
            g.touching = false;
            g.normal = n;
            g.overlap = delta;
            g.iterations = it + 1;
            g.converged = true;
            return g;
        }
    }

    g.normal = n;
    g.overlap = n.dot(pA - pB);
    g.touching = g.overlap > 0.0;
    g.point = 0.5*(pA + pB);
    g.iterations = it;
    return g;
}

} // End namespace superDEM
