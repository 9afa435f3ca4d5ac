// Exact contact detection for cylinder pairs (see NarrowPhase.H for the
// method, CylinderPairDepth.H for the notation and the depth function):
// the warm start, the closed-form candidates, the side circles and the
// smooth rim minimum, certified by the optimality test, then the contact
// point.

#include "superDEM/NarrowPhase.H"
#include "CylinderContactDetail.H"
#include "CylinderPairDepth.H"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace superDEM
{

namespace
{

//- Last step's normal as a unit vector: as it is when its squared norm
//  is 1 exactly (normalising would divide by sqrt(1): the same bits)
inline Eigen::Vector3d unitWarmNormal(const Eigen::Vector3d& n)
{
    return n.squaredNorm() == 1.0 ? n : n.normalized();
}


//- The result for a pair separated along c.normal (c.depth < 0)
inline ContactGeometry separatedGeometry(const Candidate& c, int iterations)
{
    ContactGeometry g;
    g.touching = false;
    g.normal = c.normal;
    g.overlap = c.depth;
    g.iterations = iterations;
    g.converged = true;
    return g;
}


//- The contact point of a pair at its normal n (overlap along n), on the
//  mid-plane of the overlap layer
SUPERDEM_CYLINDER_INLINE Eigen::Vector3d pairContactPoint
(
    const Cylinder& A,
    const Cylinder& B,
    const Eigen::Vector3d& n,
    const Eigen::Vector3d& d,
    double overlap,
    bool parallel
)
{
    const AxialSplit nA(A, n), nB(B, n);
    const double nNorm = n.norm();
    const Eigen::Vector3d sA = A.centre + PairDepth::support(A, nA, nNorm);
    const Eigen::Vector3d sB = B.centre - PairDepth::support(B, nB, nNorm);
    Eigen::Vector3d p;
    switch (classify(nA, nB))
    {
        case Stratum::faceA:
            // (on B's face too: classify(B, A, -n) is faceA)
            if (onFace(nB))
            {
                // face on face: middle of the overlap of the two discs
                // along their centre line
                Eigen::Vector3d e = d - n.dot(d)*n;
                const double en = e.norm();
                if (en > 0.0) e /= en;
                const double lo = std::max(-A.radius, en - B.radius);
                const double hi = std::min(A.radius, en + B.radius);
                p = A.centre + 0.5*(lo + hi)*e;
            }
            else
            {
                p = faceContactPoint(A, B, n);
            }
            break;
        case Stratum::faceB:
            p = faceContactPoint(B, A, -n);
            break;
        case Stratum::cross:
            p = sideContactPoint(A, B, n, overlap);
            break;
        case Stratum::sideA:
            p = parallel ? sideContactPoint(A, B, n, overlap) : sB;
            break;
        case Stratum::sideB:
            p = sA;
            break;
        default:
            p = 0.5*(sA + sB);
            break;
    }
    return p + (0.5*n.dot(sA + sB) - n.dot(p))*n;
}


//- (w) the warm start: follow last step's minimum on its own stratum (a
//  side circle: 1-D Newton; smooth: 2-D Newton) and keep it in best if it
//  is lower than the candidates there (a face can be a local minimum too,
//  e.g. n = u for two cylinders side by side); true when best is certified
//  optimal (the caller returns a separated pair first)
template<bool crossingShortcut>
SUPERDEM_CYLINDER_INLINE bool followWarmStart
(
    const Cylinder& A,
    const Cylinder& B,
    const PairDepth& D,
    const Eigen::Vector3d& d,
    const Candidate& warm,
    bool parallel,
    double gradTol,
    double size,
    int maxIterations,
    Candidate& best,
    int& iterations
)
{
    bool done = false;
    Candidate w = warm;
    const double wa = A.axis.dot(w.normal), wb = B.axis.dot(w.normal);
    const double au = std::abs(wa), bv = std::abs(wb);
    w.stratum = classify(A, B, w.normal, wa, wb);
    // Last step's minimum, tilted off its face / circle by the motion
    // since: a face is among the candidates; a side is followed on
    // its circle again
    const double snap = 1e-3;
    if (w.stratum == Stratum::smooth)
    {
        // (near a face: its candidate above is exact, nothing to refine)
        if (au > 1.0 - 0.5*snap*snap || bv > 1.0 - 0.5*snap*snap) w.stratum = Stratum::faceA;
        else if (au < snap && au <= bv) w.stratum = Stratum::sideA;
        else if (bv < snap) w.stratum = Stratum::sideB;
    }
    if (w.stratum == Stratum::cross && parallel) w.stratum = Stratum::sideA;
    bool refined = false;
    if
    (
        crossingShortcut
     && crossingFollowed(au, bv, w, best, parallel, snap)
     && optimal(A, B, d, best, gradTol)
    )
    {
        // Last step's crossed sides, and the crossing (closed form,
        // above) is still optimal: following a side circle would end
        // on that corner again
        done = true;
    }
    else if (w.stratum == Stratum::sideA || w.stratum == Stratum::sideB)
    {
        const Eigen::Vector3d& pole = w.stratum == Stratum::sideA ? A.axis : B.axis;
        const Cylinder* other = parallel ? nullptr : (w.stratum == Stratum::sideA ? &B : &A);
        const Stratum st = w.stratum;
        refined = circleMinimum(D, pole, other, w.normal, gradTol, maxIterations, w, iterations);
        if (refined)
        {
            w.stratum = parallel ? st : classify(A, B, w.normal);
            if (w.stratum == Stratum::smooth) w.stratum = st;
        }
    }
    else if (w.stratum == Stratum::smooth)
    {
        Candidate start = w;
        refined = smoothMinimum(D, gradTol, size, maxIterations, false, start, iterations);
        w = start;
    }
    // not refined (a kink stopped the descent) it may still be the
    // lowest so far and the start of (ii)
    if (!done && w.depth < best.depth) best = w;
    if (best.depth < 0.0) return done;
    // a converged smooth minimum is optimal by itself
    return done || (refined && best.stratum == Stratum::smooth && best.depth == w.depth);
}


//- (iii) rim against rim: from the kink of best, its lowest neighbour
//  along the exact descent directions, then the smooth minimum; false if
//  that did not converge (the caller returns a separated pair first)
inline bool rimMinimum
(
    const Cylinder& A,
    const Cylinder& B,
    const PairDepth& D,
    const Eigen::Vector3d& d,
    double gradTol,
    double size,
    int maxIterations,
    Candidate& best,
    int& iterations
)
{
    // Leave the kink along its exact descent directions (the descent
    // cone can be narrower than the probes of smoothMinimum)
    std::vector<Eigen::Vector3d> dirs;
    descentDirections(A, B, d, best, dirs);
    const Candidate kink = best;
    for (const Eigen::Vector3d& t : dirs)
    {
        for (double eps : {1e-4, 1e-3, 1e-2, 3e-2, 1e-1, 3e-1})
        {
            const Eigen::Vector3d m = (kink.normal + eps*t).normalized();
            const double f = D.value(m);
            if (f < best.depth) { best.normal = m; best.depth = f; best.stratum = Stratum::smooth; }
        }
    }
    smoothMinimum(D, gradTol, size, maxIterations, true, best, iterations);
    if (best.depth < 0.0) return true;
    if (best.stratum == Stratum::smooth)
    {
        Eigen::Vector3d G;
        D.value(best.normal, G);
        const Eigen::Vector3d Gt = G - best.normal.dot(G)*best.normal;
        return Gt.norm() <= 1e3*gradTol;
    }
    return true;
}


//- The pair path; crossingShortcut: skip following a side circle when last
//  step's crossing is still optimal (off only to test it against the full
//  warm path)
template<bool crossingShortcut>
ContactGeometry cylinderPair
(
    const Cylinder& A,
    const Cylinder& B,
    const Eigen::Vector3d* warmNormal,
    const NarrowPhaseSettings& settings
)
{
    // ---- last step's separating axis may still separate (one evaluation,
    // before any other set-up; in a bed many candidates end here)
    Candidate warm;
    warm.normal = Eigen::Vector3d::UnitZ();
    warm.depth = std::numeric_limits<double>::max();
    warm.stratum = Stratum::smooth;
    if (warmNormal)
    {
        warm.normal = unitWarmNormal(*warmNormal);
        warm.depth = PairDepth::depth(A, B, B.centre - A.centre, warm.normal);
        if (warm.depth < 0.0) return separatedGeometry(warm, 0);
    }

    const PairDepth D(A, B);
    const Eigen::Vector3d& d = D.centreLine();
    const double size = A.boundingRadius + B.boundingRadius;
    const double gradTol = settings.tolerance*size;

    Candidate best;
    best.depth = std::numeric_limits<double>::max();
    best.normal = Eigen::Vector3d::UnitZ();
    best.stratum = Stratum::smooth;
    int iterations = 0;

    auto consider = [&](Eigen::Vector3d n, Stratum st, bool orient)
    {
        const double len = n.norm();
        if (!(len > 0.0)) return;
        n /= len;
        if (orient && n.dot(d) < 0.0) n = -n;
        const double f = D.value(n);
        if (f < best.depth) { best.normal = n; best.depth = f; best.stratum = st; }
    };
    auto separated = [&]() { return separatedGeometry(best, iterations); };

    // ---- (i) faces, crossed sides, the centre line (cheap, closed form:
    // a stale warm start cannot hide a face or crossed-side contact)
    // in closed form: along u_A, delta = l_A + l_B |u_A.u_B| + r_B |u_A x u_B|
    // - |u_A.d|; along the crossed axes w, delta = r_A + r_B - |w.d|
    const Eigen::Vector3d cross = A.axis.cross(B.axis);
    const double sinAB = cross.norm(), cosAB = std::abs(A.axis.dot(B.axis));
    const bool parallel = sinAB <= kinkTolerance;
    // (axis oriented along d, as the normal points from A to B: only
    // made for a candidate that is taken)
    auto take = [&](const Eigen::Vector3d& axis, double axisDotD, double f, Stratum st)
    {
        if (f < best.depth)
        {
            best.normal = axisDotD < 0.0 ? Eigen::Vector3d(-axis) : axis;
            best.depth = f;
            best.stratum = st;
        }
    };
    const double ud = A.axis.dot(d), vd = B.axis.dot(d);
    take(A.axis, ud, A.halfLength + B.halfLength*cosAB + B.radius*sinAB - std::abs(ud), Stratum::faceA);
    take(B.axis, vd, B.halfLength + A.halfLength*cosAB + A.radius*sinAB - std::abs(vd), Stratum::faceB);
    if (!parallel)
    {
        const Eigen::Vector3d w = cross/sinAB;
        const double wd = w.dot(d);
        take(w, wd, A.radius + B.radius - std::abs(wd), Stratum::cross);
    }
    // the centre line projected on the side circles (exact for parallel
    // sides) and the centre line itself: for a new contact here, after a
    // warm start only if that fails
    auto considerCentreLine = [&]()
    {
        consider(d - A.axis.dot(d)*A.axis, Stratum::sideA, false);
        if (!parallel) consider(d - B.axis.dot(d)*B.axis, Stratum::sideB, false);
        consider(d, Stratum::smooth, false);
    };
    if (!warmNormal) considerCentreLine();
    if (best.depth < 0.0) return separated();
    bool done = false;

    // ---- (w) warm start: follow last step's minimum on its own stratum
    // (a side circle: 1-D Newton; smooth: 2-D Newton), then compare with
    // the candidates above: the lowest is the one certified (a face can be
    // a local minimum too, e.g. n = u for two cylinders side by side)
    if (warmNormal)
    {
        done = followWarmStart<crossingShortcut>
        (
            A, B, D, d, warm, parallel, gradTol, size, settings.maxIterations,
            best, iterations
        );
        if (best.depth < 0.0) return separated();
    }
    if (!done) done = optimal(A, B, d, best, gradTol);

    if (!done && warmNormal)
    {
        considerCentreLine();
        if (best.depth < 0.0) return separated();
        done = optimal(A, B, d, best, gradTol);
    }

    // ---- (ii) sides: minimise along the circles perpendicular to the axes
    if (!done)
    {
        const Eigen::Vector3d start = best.normal;
        Candidate k;
        for (int which = 0; which < (parallel ? 1 : 2); ++which)
        {
            const Eigen::Vector3d& pole = which == 0 ? A.axis : B.axis;
            const Cylinder* other = parallel ? nullptr : (which == 0 ? &B : &A);
            k.stratum = which == 0 ? Stratum::sideA : Stratum::sideB;
            if
            (
                circleMinimum(D, pole, other, start, gradTol, settings.maxIterations, k, iterations)
             || circleMinimum(D, pole, other, d, gradTol, settings.maxIterations, k, iterations)
            )
            {
                if (k.depth < best.depth) best = k;
            }
        }
        // a side minimum may sit on the crossing of the two circles
        if (best.stratum != Stratum::smooth && !parallel)
        {
            best.stratum = classify(A, B, best.normal);
        }
        if (best.depth < 0.0) return separated();
        done = optimal(A, B, d, best, gradTol);
    }

    // ---- (iii) rim against rim: smooth minimum
    ContactGeometry g;
    g.converged = true;
    if (!done)
    {
        g.converged = rimMinimum
        (
            A, B, D, d, gradTol, size, settings.maxIterations, best, iterations
        );
        if (best.depth < 0.0) return separated();
    }

    const Eigen::Vector3d& n = best.normal;
    g.normal = n;
    g.overlap = best.depth;
    g.touching = g.overlap > 0.0;
    g.iterations = iterations;

    g.point = pairContactPoint(A, B, n, d, g.overlap, parallel);
    return g;
}

} // anonymous namespace


ContactGeometry cylinderCylinder
(
    const BodyPose& A,
    const BodyPose& B,
    const Eigen::Vector3d* warmNormal,
    const NarrowPhaseSettings& settings
)
{
    return cylinderPair<true>(Cylinder(A), Cylinder(B), warmNormal, settings);
}


ContactGeometry cylinderCylinder
(
    const Cylinder& A,
    const Cylinder& B,
    const Eigen::Vector3d* warmNormal,
    const NarrowPhaseSettings& settings
)
{
    return cylinderPair<true>(A, B, warmNormal, settings);
}



ContactGeometry detail::cylinderCylinderFullWarmPath
(
    const BodyPose& A,
    const BodyPose& B,
    const Eigen::Vector3d* warmNormal,
    const NarrowPhaseSettings& settings
)
{
    return cylinderPair<false>(Cylinder(A), Cylinder(B), warmNormal, settings);
}

} // End namespace superDEM
