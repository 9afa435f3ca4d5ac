/*---------------------------------------------------------------------------*\
    superDEM: VolumeFraction

Description
    Covered volume of a tetrahedron by a body given as a signed level set
    phi(x) (negative inside), the building block of the immersed-boundary
    cell volume fraction eps_p (paper eq. 2.4). Any polyhedral cell is a sum
    of tetrahedra (cell centre, face centre, two consecutive face points), so
    this serves hex and split-hex polyhedral meshes alike.

    Method: a tetrahedron whose four vertex values share a sign and lie
    farther from the interface than refineBand * (its longest edge) is taken
    as fully inside or outside. Otherwise it is split into eight by edge
    midpoints, down to maxDepth; at the last level phi is taken as linear and
    the covered volume is exact for that linear phi:

        V_neg / V = sum_i max(-phi_i, 0)^3 / prod_{j != i} (phi_j - phi_i)

    (the divided-difference identity for a linear function on a simplex).
    The error is second order in the leaf size; with the default two levels
    on D/dx = 8 a sphere's covered volume is within 1e-3.

    The level set must be distance-like near the surface (|grad phi| ~ 1),
    e.g. Superquadric::radialDistance.

    Header-only and C++11: the OpenFOAM side includes it.

\*---------------------------------------------------------------------------*/

#ifndef superDEM_ibm_VolumeFraction_H
#define superDEM_ibm_VolumeFraction_H

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

namespace superDEM
{

//- Fraction of a tetrahedron where a linear function with vertex values phi
//  is negative; exact, in forms without cancellation:
//    one vertex inside (depth a, others at heights g_j):
//        a^3 / prod_j (a + g_j)
//    two inside (depths a, b; heights c, d): the divided difference of
//    t^3/((t+c)(t+d)) at a and b, expanded so every term is positive:
//        [a^2 b^2 + a b (a+b)(c+d) + c d (a^2 + a b + b^2)]
//      / [(a+c)(a+d)(b+c)(b+d)]
//    three inside: one minus the one-vertex formula of the outside vertex.
inline double linearTetNegativeFraction(const double phi[4])
{
    int nNeg = 0;
    for (int i = 0; i < 4; ++i)
    {
        nNeg += (phi[i] < 0);
    }
    if (nNeg == 0) return 0.0;
    if (nNeg == 4) return 1.0;

    if (nNeg != 2)
    {
        // The lone vertex on its side and its distance to the plane
        const bool loneInside = (nNeg == 1);
        double denom = 1;
        int lone = 0;
        for (int i = 0; i < 4; ++i)
        {
            if ((phi[i] < 0) == loneInside) lone = i;
        }
        const double a = std::abs(phi[lone]);
        for (int j = 0; j < 4; ++j)
        {
            if (j != lone) denom *= a + std::abs(phi[j]);
        }
        const double corner = denom > 0 ? a*a*a/denom : 0.0;
        return loneInside ? corner : 1.0 - corner;
    }

    double in[2] = {0, 0}, out[2] = {0, 0};
    int ni = 0, no = 0;
    for (int i = 0; i < 4; ++i)
    {
        if (phi[i] < 0) in[ni++] = -phi[i];
        else out[no++] = phi[i];
    }
    const double a = in[0], b = in[1], c = out[0], d = out[1];
    const double num =
        a*a*b*b + a*b*(a + b)*(c + d) + c*d*(a*a + a*b + b*b);
    const double den = (a + c)*(a + d)*(b + c)*(b + d);
    return den > 0 ? std::min(1.0, std::max(0.0, num/den)) : 0.5;
}


//- Controls of the tetrahedron refinement
struct VolumeFractionControls
{
    //- Levels of eight-fold subdivision of a tetrahedron near the surface
    int maxDepth;
    //- A tetrahedron is refined if min |phi| < refineBand * longest edge
    double refineBand;

    VolumeFractionControls() : maxDepth(2), refineBand(1.0) {}
    VolumeFractionControls(int depth, double band)
    : maxDepth(depth), refineBand(band) {}
};


namespace detail
{

inline double tetVolume
(
    const Eigen::Vector3d& a, const Eigen::Vector3d& b,
    const Eigen::Vector3d& c, const Eigen::Vector3d& d
)
{
    return std::abs((b - a).dot((c - a).cross(d - a)))/6.0;
}

template<class LevelSet>
double coveredVolume
(
    const Eigen::Vector3d x[4], const double phi[4], const LevelSet& levelSet,
    int depth, const VolumeFractionControls& ctrl
)
{
    if (depth >= ctrl.maxDepth)
    {
        // A leaf: phi linear. The same value as the test below would give
        // a tetrahedron far from the surface (fraction exactly 1 or 0), so
        // its edges need not be measured.
        const double fraction = linearTetNegativeFraction(phi);
        return fraction > 0 ? tetVolume(x[0], x[1], x[2], x[3])*fraction : 0.0;
    }

    double minAbs = std::abs(phi[0]);
    bool allNeg = true, allPos = true;
    for (int i = 0; i < 4; ++i)
    {
        minAbs = std::min(minAbs, std::abs(phi[i]));
        allNeg = allNeg && phi[i] < 0;
        allPos = allPos && phi[i] >= 0;
    }

    double maxEdge2 = 0;
    for (int i = 0; i < 4; ++i)
    {
        for (int j = i + 1; j < 4; ++j)
        {
            maxEdge2 = std::max(maxEdge2, (x[i] - x[j]).squaredNorm());
        }
    }
    const double h = std::sqrt(maxEdge2);

    const double V = tetVolume(x[0], x[1], x[2], x[3]);
    if ((allNeg || allPos) && minAbs > ctrl.refineBand*h)
    {
        return allNeg ? V : 0.0;
    }

    // Eight-fold split by edge midpoints: four corner tetrahedra and the
    // central octahedron cut along its diagonal m02-m13 into four.
    Eigen::Vector3d m[4][4];
    double pm[4][4];
    for (int i = 0; i < 4; ++i)
    {
        for (int j = i + 1; j < 4; ++j)
        {
            m[i][j] = m[j][i] = 0.5*(x[i] + x[j]);
            pm[i][j] = pm[j][i] = levelSet(m[i][j]);
        }
    }

    double sum = 0;
    for (int c = 0; c < 4; ++c)
    {
        Eigen::Vector3d y[4];
        double py[4];
        int k = 0;
        y[k] = x[c]; py[k++] = phi[c];
        for (int j = 0; j < 4; ++j)
        {
            if (j != c) { y[k] = m[c][j]; py[k++] = pm[c][j]; }
        }
        sum += coveredVolume(y, py, levelSet, depth + 1, ctrl);
    }

    // Octahedron vertices: m01 m02 m03 m12 m13 m23; diagonal m02-m13
    const int ring[4][2] = {{0, 1}, {1, 2}, {2, 3}, {0, 3}};
    for (int r = 0; r < 4; ++r)
    {
        const int r2 = (r + 1) % 4;
        Eigen::Vector3d y[4] =
        {
            m[0][2], m[1][3],
            m[ring[r][0]][ring[r][1]], m[ring[r2][0]][ring[r2][1]]
        };
        double py[4] =
        {
            pm[0][2], pm[1][3],
            pm[ring[r][0]][ring[r][1]], pm[ring[r2][0]][ring[r2][1]]
        };
        sum += coveredVolume(y, py, levelSet, depth + 1, ctrl);
    }
    return sum;
}

} // End namespace detail


//- Volume of the tetrahedron (a, b, c, d) inside the body phi < 0
template<class LevelSet>
double tetCoveredVolume
(
    const Eigen::Vector3d& a, const Eigen::Vector3d& b,
    const Eigen::Vector3d& c, const Eigen::Vector3d& d,
    const LevelSet& levelSet,
    const VolumeFractionControls& ctrl = VolumeFractionControls()
)
{
    const Eigen::Vector3d x[4] = {a, b, c, d};
    const double phi[4] =
        {levelSet(a), levelSet(b), levelSet(c), levelSet(d)};
    return detail::coveredVolume(x, phi, levelSet, 0, ctrl);
}


//- The same with the level set at the vertices given (the tetrahedra of a
//  cell share their vertices, so a caller evaluates each vertex once)
template<class LevelSet>
double tetCoveredVolume
(
    const Eigen::Vector3d x[4],
    const double phi[4],
    const LevelSet& levelSet,
    const VolumeFractionControls& ctrl = VolumeFractionControls()
)
{
    return detail::coveredVolume(x, phi, levelSet, 0, ctrl);
}


//- Rigid-body velocity of a particle at point x (paper eq. 2.5)
inline Eigen::Vector3d rigidBodyVelocity
(
    const Eigen::Vector3d& velocity,
    const Eigen::Vector3d& angularVelocity,
    const Eigen::Vector3d& centre,
    const Eigen::Vector3d& x
)
{
    return velocity + angularVelocity.cross(x - centre);
}

} // End namespace superDEM

#endif
