// Internal to libsuperDEM, included by CylinderContact.C only: the depth
// function of a cylinder pair and its minimisers on the strata of the
// normal sphere (faces, side circles, the crossing of the sides, smooth
// rims), the classification of a normal and the contact points. Kept in
// one translation unit with cylinderPair, whose loops inline them.
//
// Notation: a cylinder has centre x, unit axis u (body z in the world),
// radius r and half-length l. Its centred support function along a unit n
// is h(n) = l |u.n| + r |n - (u.n) u|, attained at
//     sigma(n) = l sgn(u.n) u + r m,   m = (n - (u.n) u)/|n - (u.n) u|.
// For a pair (n from A to B, d = x_B - x_A) the projected overlap is
//     delta(n) = h_A(n) + h_B(n) - n.d        (h_B(-n) = h_B(n))
// with gradient G = sigma_A(n) + sigma_B(n) - d (= s_A(n) - s_B(-n)).

#ifndef superDEM_CylinderPairDepth_H
#define superDEM_CylinderPairDepth_H

#include "superDEM/NarrowPhase.H"
#include "CylinderContactDetail.H"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace superDEM
{

namespace
{

constexpr double pi = 3.14159265358979323846;

// Inlined into every caller: PairDepth::value with its gradient, a few
// times per pair in the descent loops (GCC otherwise keeps it out of line,
// with a call and register spills around each use)
#if defined(__GNUC__)
#define SUPERDEM_CYLINDER_INLINE __attribute__((always_inline)) inline
#else
#define SUPERDEM_CYLINDER_INLINE inline
#endif

//- Directions closer than this (in radians) to an axis, or to the plane
//  perpendicular to it, are on a face / side of the support function
constexpr double kinkTolerance = 1e-9;

using Cylinder = CylinderPose;

inline double signOf(double x) { return x < 0.0 ? -1.0 : 1.0; }


// * * * * * * * * * * * * * * * Cylinder pair * * * * * * * * * * * * * * //

//- Cylinder C at a unit normal n: u.n, and n - (u.n) u with its norm (what
//  the support point and the stratum of n both need)
struct AxialSplit
{
    double an;
    Eigen::Vector3d radial;
    double rho;

    AxialSplit(const Cylinder& C, const Eigen::Vector3d& n)
    :
        an(C.axis.dot(n)), radial(n - an*C.axis), rho(radial.norm())
    {}
};


//- The depth function of a cylinder pair and its derivatives
class PairDepth
{
public:

    PairDepth(const Cylinder& A, const Cylinder& B)
    :
        A_(A), B_(B), d_(B.centre - A.centre),
        roundOff_
        (
            8.0*std::numeric_limits<double>::epsilon()
           *(A.radius + A.halfLength + B.radius + B.halfLength + d_.lpNorm<1>())
        ),
        lastNormal_(Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN()))
    {}

    const Eigen::Vector3d& centreLine() const { return d_; }

    //- Bound on the round-off of value(n): a decrease below it is noise
    double roundOff() const { return roundOff_; }

    //- delta(n) for unit n
    double value(const Eigen::Vector3d& n) const
    {
        return depth(A_, B_, d_, n);
    }

    //- delta(n) of A and B at centre line d = B.centre - A.centre, without
    //  the set-up of a PairDepth (the same bits as value(n))
    static double depth
    (
        const Cylinder& A,
        const Cylinder& B,
        const Eigen::Vector3d& d,
        const Eigen::Vector3d& n
    )
    {
        return side(A, n) + side(B, n) - n.dot(d);
    }

    //- delta(n) and its gradient G (n unit). The value is summed from the
    //  support functions, not n.G: next to a face direction the radial
    //  unit vector is round-off, and so is n.G. Keeps the rim directions
    //  for curvature() at the same n.
    SUPERDEM_CYLINDER_INLINE double value(const Eigen::Vector3d& n, Eigen::Vector3d& G) const
    {
        const double f = local(A_, n, localA_) + local(B_, n, localB_) - n.dot(d_);
        G = localA_.sigma + localB_.sigma - d_;
        lastNormal_ = n;
        return f;
    }

    //- Curvature part of the Hessian, t1^T J t2, with J = d sigma/dn the
    //  derivative of the support points (rims only: faces and sides are
    //  flat)
    double curvature
    (
        const Eigen::Vector3d& n,
        const Eigen::Vector3d& t1,
        const Eigen::Vector3d& t2
    ) const
    {
        if (n != lastNormal_)
        {
            Eigen::Vector3d G;
            value(n, G);
        }
        return rimCurvature(A_, localA_, t1, t2) + rimCurvature(B_, localB_, t1, t2);
    }

    //- Centred support of C along n (n need not be unit)
    static Eigen::Vector3d support(const Cylinder& C, const Eigen::Vector3d& n)
    {
        return support(C, AxialSplit(C, n), n.norm());
    }

    //- The same from the split of n (of norm nNorm)
    static Eigen::Vector3d support(const Cylinder& C, const AxialSplit& n, double nNorm)
    {
        Eigen::Vector3d s = (n.an < 0.0 ? -C.halfLength : C.halfLength)*C.axis;
        // Along the axis (to round-off) the face centre, a valid support
        // point; the rim direction would be noise
        if (n.rho > 1e-12*nNorm) s += (C.radius/n.rho)*n.radial;
        return s;
    }

private:

    static double side(const Cylinder& C, const Eigen::Vector3d& n)
    {
        const double an = C.axis.dot(n);
        return C.halfLength*std::abs(an) + C.radius*(n - an*C.axis).norm();
    }

    //- One body at n: support point, rim direction and |n - (u.n) u|
    struct Local
    {
        Eigen::Vector3d sigma;
        Eigen::Vector3d m;
        double rho;
    };

    //- h(n) of C, filling L
    static double local(const Cylinder& C, const Eigen::Vector3d& n, Local& L)
    {
        const double an = C.axis.dot(n);
        const Eigen::Vector3d radial = n - an*C.axis;
        L.rho = radial.norm();
        L.sigma = (an < 0.0 ? -C.halfLength : C.halfLength)*C.axis;
        if (L.rho > 1e-12)
        {
            L.m = radial*(1.0/L.rho);
            L.sigma += C.radius*L.m;
        }
        else
        {
            L.m.setZero();
        }
        return C.halfLength*std::abs(an) + C.radius*L.rho;
    }

    //- t1^T (d sigma/dn) t2 of the rim part, d sigma/dn = (r/rho)(P_u - m m^T)
    static double rimCurvature
    (
        const Cylinder& C,
        const Local& L,
        const Eigen::Vector3d& t1,
        const Eigen::Vector3d& t2
    )
    {
        if (!(L.rho > kinkTolerance)) return 0.0;
        return (C.radius/L.rho)*
        (
            t1.dot(t2) - C.axis.dot(t1)*C.axis.dot(t2) - L.m.dot(t1)*L.m.dot(t2)
        );
    }

    const Cylinder& A_;
    const Cylinder& B_;
    const Eigen::Vector3d d_;
    const double roundOff_;
    //- Cache of the last value(n, G)
    mutable Local localA_, localB_;
    mutable Eigen::Vector3d lastNormal_;
};


//- Where a normal lies on the strata of delta
enum class Stratum { faceA, faceB, cross, sideA, sideB, smooth };

struct Candidate
{
    Eigen::Vector3d normal;
    double depth;
    Stratum stratum;
};


//- Distance from the origin to the segment [p - q, p + q]
inline double segmentDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& q)
{
    const double qq = q.squaredNorm();
    const double t = qq > 0.0 ? std::max(-1.0, std::min(1.0, -p.dot(q)/qq)) : 0.0;
    return (p + t*q).norm();
}


//- The sub-gradient part of cylinder O at n that is free on a kink: the
//  axial half-segment (O's side is along n) and the radial disc radius
//  (O's face is along n). False if neither (both zero: O's deepest set is
//  the point fixedPart).
inline bool supportSet
(
    const Cylinder& O,
    const Eigen::Vector3d& n,
    Eigen::Vector3d& fixedPart,
    Eigen::Vector3d& axialFree,
    double& radialFree
)
{
    const double an = O.axis.dot(n);
    const Eigen::Vector3d radial = n - an*O.axis;
    const double rho = radial.norm();
    fixedPart.setZero();
    axialFree.setZero();
    radialFree = 0.0;
    if (std::abs(an) > kinkTolerance) fixedPart += signOf(an)*O.halfLength*O.axis;
    else axialFree = O.halfLength*O.axis;
    if (rho > kinkTolerance) fixedPart += (O.radius/rho)*radial;
    else radialFree = O.radius;
    return !(std::abs(an) > kinkTolerance && rho > kinkTolerance);
}


//- True if n (on a face or a side of cylinder P, as the stratum says) is
//  a minimum of delta: zero lies in the sub-gradient, i.e. the other
//  body's deepest set reaches over P's face disc / generator
bool optimal
(
    const Cylinder& A,
    const Cylinder& B,
    const Eigen::Vector3d& d,
    const Candidate& k,
    double gradTol
)
{
    const double slack = 1e-12*(A.radius + A.halfLength + B.radius + B.halfLength);
    const Eigen::Vector3d& n = k.normal;
    Stratum stratum = k.stratum;
    if (stratum == Stratum::cross && std::abs(A.axis.dot(B.axis)) >= 1.0 - 1e-12)
    {
        // parallel axes: the two side circles coincide
        stratum = Stratum::sideA;
    }
    if (stratum == Stratum::cross)
    {
        // G = sA u + sB v + (rA + rB) n - d: solve the tangential part
        // for (sA, sB) and require |sA| <= lA, |sB| <= lB
        const Eigen::Vector3d t = d - n.dot(d)*n;
        const double uv = A.axis.dot(B.axis);
        const double det = 1.0 - uv*uv;
        if (!(det > 1e-12)) return false;
        const double tu = t.dot(A.axis), tv = t.dot(B.axis);
        const double sA = (tu - uv*tv)/det, sB = (tv - uv*tu)/det;
        return std::abs(sA) <= A.halfLength + slack && std::abs(sB) <= B.halfLength + slack;
    }
    if (stratum == Stratum::smooth) return false;
    const bool onA = (stratum == Stratum::faceA || stratum == Stratum::sideA);
    const Cylinder& P = onA ? A : B;
    const Cylinder& O = onA ? B : A;
    Eigen::Vector3d fixedPart, axialFree;
    double radialFree;
    // (no free part, the common case: the terms of the free parts below
    // are zeros, and left out)
    const bool free = supportSet(O, n, fixedPart, axialFree, radialFree);
    const Eigen::Vector3d rest = fixedPart - d;
    if (stratum == Stratum::faceA || stratum == Stratum::faceB)
    {
        // P's face disc (radius r_P) must contain the tangential part of
        // the other's deepest set (a point, a segment or a disc)
        const Eigen::Vector3d p = rest - n.dot(rest)*n;
        if (!free) return p.norm() <= P.radius + slack;
        const Eigen::Vector3d q = axialFree - n.dot(axialFree)*n;
        return segmentDistance(p, q) <= P.radius + radialFree + slack;
    }
    // Stationary along the circle: the derivative along tau = u_P x n
    // vanishes (up to the other's free face disc) ...
    const Eigen::Vector3d tau = P.axis.cross(n);
    if (std::abs(tau.dot(rest)) > radialFree + gradTol) return false;
    // ... and P's generator (axial half-length l_P) reaches the other's set
    const double p = P.axis.dot(rest);
    if (!free) return std::abs(p) <= P.halfLength + slack;
    const double q = std::abs(P.axis.dot(axialFree)) + radialFree*std::sqrt(
        std::max(0.0, 1.0 - std::pow(P.axis.dot(O.axis), 2)));
    return std::max(0.0, std::abs(p) - q) <= P.halfLength + slack;
}


//- Minimise delta along the great circle perpendicular to pole (1-D
//  Newton with a safeguard), starting at the projection of n0. The circle
//  crosses the side kink of the other body (other: nullptr when parallel)
//  at +-(pole x axis), where delta has a corner: a Newton step across it
//  first tries the corner and ends there if the corner is lower and a
//  minimum along the circle (crossed sides), instead of halving the step
//  eight times against the corner.
bool circleMinimum
(
    const PairDepth& D,
    const Eigen::Vector3d& pole,
    const Cylinder* other,
    const Eigen::Vector3d& n0,
    double gradTol,
    int maxIterations,
    Candidate& out,
    int& iterations
)
{
    Eigen::Vector3d n = n0 - pole.dot(n0)*pole;
    const double len = n.norm();
    if (!(len > 1e-9)) return false;
    n /= len;
    Eigen::Vector3d G;
    double f = D.value(n, G);
    for (int it = 0; it < maxIterations; ++it)
    {
        ++iterations;
        const Eigen::Vector3d tau = pole.cross(n);
        const double f1 = tau.dot(G);
        if (std::abs(f1) <= gradTol) break;
        const double f2 = D.curvature(n, tau, tau) - f;
        double step = f2 > 1e-6*std::abs(f1) ? -f1/f2 : -signOf(f1)*0.1;
        step = std::max(-0.3, std::min(0.3, step));
        // No step along tau lowers delta by more than |f1 step| (to first
        // order): below the round-off of delta a line search compares
        // noise (eight evaluations for nothing). Take the Newton step
        // unless delta visibly rises (f1 is still accurate there), and stop.
        if (std::abs(f1*step) <= D.roundOff())
        {
            const Eigen::Vector3d m = (n + step*tau).normalized();
            Eigen::Vector3d Gm;
            const double fm = D.value(m, Gm);
            if (f2 > 0.0 && fm <= f + D.roundOff()) { n = m; f = fm; }
            break;
        }
        if (other)
        {
            const Eigen::Vector3d& v = other->axis;
            const Eigen::Vector3d m = n + step*tau;
            const double vn = v.dot(n), vm = v.dot(m);
            if ((vn < 0.0) != (vm < 0.0) && vn != 0.0 && vm != 0.0)
            {
                Eigen::Vector3d corner = pole.cross(v).normalized();
                if (corner.dot(n + m) < 0.0) corner = -corner;
                Eigen::Vector3d Gc;
                const double fc = D.value(corner, Gc);
                // Minimum along the circle: the one-sided slopes
                // tc.(G without the other's axial part) -+ l |v.tc| have
                // opposite signs (the axial part at the corner is l sgn v)
                const Eigen::Vector3d tc = pole.cross(corner);
                const double vt = v.dot(tc);
                const double axial = (v.dot(corner) < 0.0 ? -other->halfLength : other->halfLength)*vt;
                const double smoothSlope = tc.dot(Gc) - axial;
                if (fc < f && std::abs(smoothSlope) <= other->halfLength*std::abs(vt))
                {
                    out.normal = corner;
                    out.depth = fc;
                    return true;
                }
            }
        }
        bool accepted = false;
        for (int ls = 0; ls < 8; ++ls)
        {
            // step as tan(angle): the same Newton step to first order
            const Eigen::Vector3d m = (n + step*tau).normalized();
            Eigen::Vector3d Gm;
            const double fm = D.value(m, Gm);
            if (fm < f)
            {
                n = m; G = Gm; f = fm; accepted = true;
                break;
            }
            step *= 0.5;
        }
        if (!accepted) break;
    }
    out.normal = n;
    out.depth = f;
    return true;
}


//- Minimise delta over the sphere from best.normal (damped Newton in the
//  tangent plane, analytic Hessian, Armijo line search; probe: first look
//  around a start on a kink). Replaces best if lower; true if that new
//  best is a stationary point.
bool smoothMinimum
(
    const PairDepth& D,
    double gradTol,
    double size,
    int maxIterations,
    bool probe,
    Candidate& best,
    int& iterations
)
{
    Eigen::Vector3d n = best.normal, G;
    double f = D.value(n, G);
    bool converged = false;
    if (probe)
    {
        // A start on a kink (face, side) that is not optimal: the descent
        // leaves it into a cone of directions, where the curvature of the
        // nearby rim is still large. Probe 16 directions at two distances
        // and start from the best.
        const Eigen::Vector3d t1 = n.unitOrthogonal(), t2 = n.cross(t1);
        const Eigen::Vector3d n0 = n;
        for (double eps : {3e-3, 3e-2})
        {
            for (int k = 0; k < 8; ++k)
            {
                const double phi = 0.25*pi*k;
                const Eigen::Vector3d m =
                    (n0 + eps*(std::cos(phi)*t1 + std::sin(phi)*t2)).normalized();
                Eigen::Vector3d Gm;
                const double fm = D.value(m, Gm);
                if (fm < f) { n = m; G = Gm; f = fm; }
            }
        }
    }
    for (int it = 0; it < maxIterations; ++it)
    {
        ++iterations;
        const Eigen::Vector3d t1 = n.unitOrthogonal();
        const Eigen::Vector3d t2 = n.cross(t1);
        const Eigen::Vector2d grad(t1.dot(G), t2.dot(G));
        if (grad.norm() <= gradTol) { converged = true; break; }
        const double h12 = D.curvature(n, t1, t2);
        Eigen::Matrix2d H;
        H << D.curvature(n, t1, t1) - f, h12,
             h12, D.curvature(n, t2, t2) - f;
        // Shift to positive definite (flat directions of a face or side)
        const double tr = 0.5*(H(0, 0) + H(1, 1));
        const double dif = 0.5*(H(0, 0) - H(1, 1));
        const double lMin = tr - std::sqrt(dif*dif + H(0, 1)*H(0, 1));
        const double floorH = 1e-3*size;
        if (lMin < floorH) H += (floorH - lMin)*Eigen::Matrix2d::Identity();
        Eigen::Vector2d step = -H.ldlt().solve(grad);
        if (!step.allFinite()) step = -grad/size;
        if (step.norm() > 0.3) step *= 0.3/step.norm();
        const double slope = grad.dot(step);
        // A decrease below the round-off of delta is noise (as in
        // circleMinimum): the Newton step once, unless delta visibly rises
        if (std::abs(slope) <= D.roundOff())
        {
            const Eigen::Vector3d m = (n + step(0)*t1 + step(1)*t2).normalized();
            Eigen::Vector3d Gm;
            const double fm = D.value(m, Gm);
            if (fm <= f + D.roundOff())
            {
                n = m; f = fm;
                const Eigen::Vector3d u1 = n.unitOrthogonal(), u2 = n.cross(u1);
                converged = Eigen::Vector2d(u1.dot(Gm), u2.dot(Gm)).norm() <= gradTol;
            }
            break;
        }
        double alpha = 1.0;
        bool accepted = false;
        for (int ls = 0; ls < 8; ++ls)
        {
            const Eigen::Vector3d m = (n + alpha*(step(0)*t1 + step(1)*t2)).normalized();
            Eigen::Vector3d Gm;
            const double fm = D.value(m, Gm);
            if (fm <= f + 1e-4*alpha*slope)
            {
                n = m; G = Gm; f = fm; accepted = true;
                break;
            }
            alpha *= 0.5;
        }
        if (!accepted) break;
        if (f < 0.0) break;   // separating axis
    }
    if (f <= best.depth)
    {
        best.normal = n;
        best.depth = f;
        best.stratum = Stratum::smooth;
        return converged;
    }
    return false;
}


//- True if unit n lies on the face direction of axis u (to kinkTolerance).
//  |n - (u.n) u|^2 = 1 - (u.n)^2: for |u.n| <= 1/2 it is at least 3/4, so
//  the norm is only needed near the axis (the same answer, cheaper).
inline bool onFace(const Eigen::Vector3d& u, double un, const Eigen::Vector3d& n)
{
    return std::abs(un) > 0.5 && (n - un*u).norm() <= kinkTolerance;
}

//- The same from the split of n
inline bool onFace(const AxialSplit& n)
{
    return std::abs(n.an) > 0.5 && n.rho <= kinkTolerance;
}

//- Stratum of a normal on neither face, from u_A.n and u_B.n
inline Stratum sideStratum(double au, double bv)
{
    const bool sideA = std::abs(au) <= kinkTolerance;
    const bool sideB = std::abs(bv) <= kinkTolerance;
    if (sideA && sideB) return Stratum::cross;
    if (sideA) return Stratum::sideA;
    if (sideB) return Stratum::sideB;
    return Stratum::smooth;
}

//- Stratum of a unit normal n for the pair, given au = u_A.n, bv = u_B.n
inline Stratum classify
(
    const Cylinder& A,
    const Cylinder& B,
    const Eigen::Vector3d& n,
    double au,
    double bv
)
{
    if (onFace(A.axis, au, n)) return Stratum::faceA;
    if (onFace(B.axis, bv, n)) return Stratum::faceB;
    return sideStratum(au, bv);
}

inline Stratum classify(const Cylinder& A, const Cylinder& B, const Eigen::Vector3d& n)
{
    return classify(A, B, n, A.axis.dot(n), B.axis.dot(n));
}

//- The same from the splits of n for A and B
inline Stratum classify(const AxialSplit& a, const AxialSplit& b)
{
    if (onFace(a)) return Stratum::faceA;
    if (onFace(b)) return Stratum::faceB;
    return sideStratum(a.an, b.an);
}


//- True if warm start w (last step's minimum, tilted by the motion since)
//  is the crossing of the two side circles, within snap of both (au =
//  |u_A.w|, bv = |u_B.w|), and the crossed-axes candidate is the best of the
//  closed forms
inline bool crossingFollowed
(
    double au,
    double bv,
    const Candidate& w,
    const Candidate& best,
    bool parallel,
    double snap
)
{
    if (parallel || best.stratum != Stratum::cross) return false;
    if (w.stratum == Stratum::cross) return true;
    return au < snap && bv < snap;
}


//- Contact point on a face of P (normal np out of P's face, towards O):
//  overlap-volume centroid of O against the face plane, clamped onto the
//  face disc
Eigen::Vector3d faceContactPoint
(
    const Cylinder& P,
    const Cylinder& O,
    const Eigen::Vector3d& np
)
{
    const Eigen::Vector3d faceCentre =
        P.centre + signOf(P.axis.dot(np))*P.halfLength*P.axis;
    Eigen::Vector3d c;
    if (!detail::overlapCentroid(O, np, np.dot(O.centre - faceCentre), c))
    {
        c = O.centre - PairDepth::support(O, np);
    }
    Eigen::Vector3d q = c - faceCentre;
    q -= np.dot(q)*np;
    const double qn = q.norm();
    if (qn > P.radius) q *= P.radius/qn;
    return faceCentre + q;
}


//- Contact point of two sides (n perpendicular to both axes): on A's
//  generator, the middle of the part that B's generator covers, restricted
//  to where the crossing bodies still overlap (a half-width
//  sqrt(2 depth r)/sin of the crossing angle about the crossing; all of it
//  when parallel)
Eigen::Vector3d sideContactPoint
(
    const Cylinder& A,
    const Cylinder& B,
    const Eigen::Vector3d& n,
    double depth
)
{
    const Eigen::Vector3d pA = A.centre + A.radius*n;     // A's generator centre
    const Eigen::Vector3d pB = B.centre - B.radius*n;     // B's generator centre
    const Eigen::Vector3d& u = A.axis;
    const double uv = u.dot(B.axis);
    const Eigen::Vector3d w = pB - pA;
    // B's generator in A's axial coordinate
    const double mid = u.dot(w), halfB = B.halfLength*std::abs(uv);
    double lo = std::max(-A.halfLength, mid - halfB);
    double hi = std::min(A.halfLength, mid + halfB);
    const double sin2 = std::max(0.0, 1.0 - uv*uv);
    if (sin2 > 0.0)
    {
        // crossing of the two lines projected along n, in A's coordinate
        const double wv = w.dot(B.axis);
        const double tCross = (u.dot(w) - uv*wv)/sin2;
        const double reach = std::sqrt(2.0*std::max(depth, 0.0)*std::min(A.radius, B.radius)/sin2);
        lo = std::max(lo, tCross - reach);
        hi = std::min(hi, tCross + reach);
    }
    const double t = std::max(-A.halfLength, std::min(A.halfLength, 0.5*(lo + hi)));
    return pA + t*u;
}


//- Steepest descent directions (unit, tangent to the sphere) leaving the
//  kink a non-optimal candidate sits on: away from a face towards the
//  other body's deepest point, off a side circle along the axis
void descentDirections
(
    const Cylinder& A,
    const Cylinder& B,
    const Eigen::Vector3d& d,
    const Candidate& k,
    std::vector<Eigen::Vector3d>& out
)
{
    out.clear();
    const Eigen::Vector3d& n = k.normal;
    auto push = [&](Eigen::Vector3d t)
    {
        t -= n.dot(t)*n;
        const double len = t.norm();
        if (len > 1e-12) out.push_back(t/len);
    };
    // the rest of the gradient besides P's own kink part: the other body's
    // (fixed part of the) support point minus d
    auto rest = [&](const Cylinder& O)
    {
        Eigen::Vector3d fixedPart, axialFree;
        double radialFree;
        supportSet(O, n, fixedPart, axialFree, radialFree);
        return Eigen::Vector3d(fixedPart - d);
    };
    switch (k.stratum)
    {
        case Stratum::faceA: push(-rest(B)); break;
        case Stratum::faceB: push(-rest(A)); break;
        case Stratum::sideA: push(-A.axis.dot(rest(B))*A.axis); break;
        case Stratum::sideB: push(-B.axis.dot(rest(A))*B.axis); break;
        case Stratum::cross:
        {
            const Eigen::Vector3d tA = -A.axis.dot(rest(B))*A.axis;
            const Eigen::Vector3d tB = -B.axis.dot(rest(A))*B.axis;
            push(tA);
            push(tB);
            push(tA.normalized() + tB.normalized());
            break;
        }
        default: break;
    }
}

} // anonymous namespace

} // End namespace superDEM

#endif
