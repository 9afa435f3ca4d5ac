// Cylinder against a plane wall (see NarrowPhase.H for the method): the
// deepest point of the cylinder below the plane and the centroid of the
// part beyond it, integrated over the axis by 8-point Gauss-Legendre with
// the circular segments of each section in closed form.

#include "superDEM/NarrowPhase.H"
#include "CylinderContactDetail.H"

#include <algorithm>
#include <cmath>

namespace superDEM
{

namespace
{

constexpr double pi = 3.14159265358979323846;

using Cylinder = CylinderPose;

inline double signOf(double x) { return x < 0.0 ? -1.0 : 1.0; }


// * * * * * * * * * * * * * * * * Plane * * * * * * * * * * * * * * * * * //

//- 8-point Gauss-Legendre rule on [-1, 1]
const double gaussNode[8] =
{
    -0.9602898564975363, -0.7966664774136267, -0.5255324099163290, -0.1834346424956498,
     0.1834346424956498,  0.5255324099163290,  0.7966664774136267,  0.9602898564975363
};
const double gaussWeight[8] =
{
    0.1012285362903763, 0.2223810344533745, 0.3137066458778873, 0.3626837833783620,
    0.3626837833783620, 0.3137066458778873, 0.2223810344533745, 0.1012285362903763
};

//- Relative sagitta q = sagitta/r up to which a circular segment is
//  summed by its series (most face and wall contacts in a bed: the
//  overlap of a tilted rim or a lying side is shallow)
constexpr double shallowSagitta = 0.1;

//- Segment areas and first moments (below) at the 8 clamped sagittae q[k]:
//  the general path. Three passes over the points instead of one per
//  point: the first and the last have no calls and GCC vectorises them
//  (the per-point arithmetic is that of a single segment, the same bits).
inline void generalSegments(double r, const double q[8], double area[8], double moment[8])
{
    double alpha[8];
    // half-angle alpha: cos(alpha) = 1 - q, sin(alpha) = sqrt(q (2 - q))
    for (int k = 0; k < 8; ++k) alpha[k] = 2.0*std::asin(std::sqrt(0.5*q[k]));
    for (int k = 0; k < 8; ++k)
    {
        const double sa = std::sqrt(q[k]*(2.0 - q[k]));
        const double x = 2.0*alpha[k];
        // alpha - sin(alpha) cos(alpha) = (x - sin x)/2, by series when small
        const double x2 = x*x;
        const double series = x*x2*(1.0/6.0 - x2*(1.0/120.0 - x2/5040.0));
        const double xMinusSin = x < 1e-2 ? series : x - 2.0*sa*(1.0 - q[k]);
        area[k] = 0.5*r*r*xMinusSin;
        moment[k] = (2.0/3.0)*r*r*r*sa*sa*sa;
    }
}

//- The same for q[k] <= shallowSagitta: x - sin x = q^(3/2) T(q) by the
//  series of T (11 terms: the truncation is below 1e-17 relative), no libm
//  call and no cancellation (x - 2 sa (1 - q) loses up to 1e-11 relative
//  of the area at x = 1e-2); the moments as the general path's
inline void shallowSegments(double r, const double q[8], double area[8], double moment[8])
{
    const double T[11] =
    {
         3.7712361663282534,     -0.565685424949238,     -0.05050762722761054,
        -0.009820927516479826,   -0.0025110326036454104, -0.0007436519633872945,
        -0.00024168688810087075, -8.377801793412536e-05, -3.045220717671333e-05,
        -1.147999873725304e-05,  -4.454738640434061e-06
    };
    for (int k = 0; k < 8; ++k)
    {
        const double qk = q[k];
        double t = T[10];
        for (int i = 9; i >= 0; --i) t = T[i] + qk*t;
        const double sa = std::sqrt(qk*(2.0 - qk));
        area[k] = 0.5*r*r*(qk*std::sqrt(qk)*t);
        moment[k] = (2.0/3.0)*r*r*r*sa*sa*sa;
    }
}

//- Circular segments of a disc of radius r cut at the relative sagittae
//  q[k] = sagitta/r (clamped to [0, 2]) of the 8 Gauss points: areas, and
//  first moments about the disc centre along the segment's axis (stable
//  for small q). The q[k] are linear in the Gauss coordinate: the largest
//  is at an end.
inline void clampedSegments(double r, double q[8], double area[8], double moment[8])
{
    for (int k = 0; k < 8; ++k) q[k] = std::min(2.0, std::max(0.0, q[k]));
    if (std::max(q[0], q[7]) <= shallowSagitta) shallowSegments(r, q, area, moment);
    else generalSegments(r, q, area, moment);
}


} // anonymous namespace


bool detail::overlapCentroid
(
    const Cylinder& C,
    const Eigen::Vector3d& nw,
    double dist,
    Eigen::Vector3d& centroid
)
{
    const double r = C.radius, l = C.halfLength;
    const double c = C.axis.dot(nw);
    const Eigen::Vector3d radial = nw - c*C.axis;
    const double s = radial.norm();
    // Downhill direction perpendicular to the axis
    const Eigen::Vector3d down =
        s > 0.0 ? Eigen::Vector3d(-radial/s) : C.axis.unitOrthogonal();

    // Work in tt = sgn(c) t, so that e decreases with tt
    const double cAbs = std::abs(c);
    const double e0 = r*s - dist;
    // Axial coordinate tt beyond which e(tt) < E (clamped to [-l, l])
    auto limit = [&](double E)
    {
        const double num = e0 - E;
        double t;
        if (cAbs > 0.0) t = num/cAbs;
        else t = num >= 0.0 ? l : -l;
        return std::min(l, std::max(-l, t));
    };
    const double tFull = limit(2.0*r*s);   // whole discs for tt < tFull
    const double tPen = limit(0.0);        // penetrating sections tt < tPen
    // (for s = 0, a standing cylinder, tFull = tPen: whole discs only)
    const double fullLength = tFull + l;

    double V = 0.0, Mt = 0.0, Mw = 0.0;
    if (fullLength > 0.0)
    {
        const double area = pi*r*r;
        V += area*fullLength;
        Mt += area*fullLength*0.5*(tFull - l);
    }
    const double t0 = tFull, t1 = tPen;
    if (t1 > t0 && s > 0.0)
    {
        const double half = 0.5*(t1 - t0), mid = 0.5*(t1 + t0);
        double t[8], q[8], area[8], moment[8];
        for (int k = 0; k < 8; ++k)
        {
            t[k] = mid + half*gaussNode[k];
            q[k] = (e0 - cAbs*t[k])/(s*r);
        }
        clampedSegments(r, q, area, moment);
        // (summed in the order of the points)
        for (int k = 0; k < 8; ++k)
        {
            const double wk = half*gaussWeight[k];
            V += wk*area[k];
            Mt += wk*area[k]*t[k];
            Mw += wk*moment[k];
        }
    }
    if (!(V > 0.0)) return false;
    const double sgn = signOf(c);
    centroid = C.centre + (sgn*Mt/V)*C.axis + (Mw/V)*down;
    return true;
}


ContactGeometry cylinderPlane(const BodyPose& P, const PlaneWall& w)
{
    return cylinderPlane(Cylinder(P), w);
}


ContactGeometry cylinderPlane(const Cylinder& C, const PlaneWall& w)
{
    const Eigen::Vector3d& nw = w.normal;
    const double c = C.axis.dot(nw);
    const Eigen::Vector3d radial = nw - c*C.axis;
    const double s = radial.norm();
    const double dist = w.signedDistance(C.centre);

    ContactGeometry g;
    g.normal = -nw;
    g.overlap = C.halfLength*std::abs(c) + C.radius*s - dist;
    g.touching = g.overlap > 0.0;
    Eigen::Vector3d p = C.centre - signOf(c)*C.halfLength*C.axis;
    if (s > 0.0) p -= (C.radius/s)*radial;
    if (g.touching)
    {
        Eigen::Vector3d centroid;
        if (detail::overlapCentroid(C, nw, dist, centroid)) p = centroid;
    }
    // Half-way into the overlap layer
    g.point = p + (w.signedDistance(p) + 0.5*g.overlap)*g.normal;
    return g;
}



void detail::circularSegments
(
    double r,
    const double q[8],
    bool shallow,
    double area[8],
    double moment[8]
)
{
    if (shallow) shallowSegments(r, q, area, moment);
    else generalSegments(r, q, area, moment);
}


} // End namespace superDEM
