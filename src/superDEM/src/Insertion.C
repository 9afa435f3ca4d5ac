// Particle insertion without overlap (see Insertion.H)

#include "superDEM/Insertion.H"
#include "superDEM/NarrowPhase.H"
#include "superDEM/NeighbourSearch.H"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <unordered_map>

namespace superDEM
{

namespace
{

inline double minHalfLength(const Superquadric& s)
{
    return std::min(s.a(), std::min(s.b(), s.c()));
}

//- Depths up to this fraction of the smaller min half-length count as
//  touching, not overlapping (lattice neighbours at exactly one diameter)
const double insertionTolerance = 1e-9;

//- Exact depth of two placed shapes (<= 0: apart)
double poseOverlap(const BodyPose& A, const BodyPose& B)
{
    const double d = (B.position - A.position).norm();
    if (d >= A.shape->boundingRadius() + B.shape->boundingRadius()) return -1.0;
    // A separating axis is a certificate of no overlap, but the descent may
    // stop at a kink of a blocky shape with a positive value: both orders
    // are tried, and either one finding a separating axis decides
    const ContactGeometry g = bodyBody(A, B);
    if (!g.touching) return g.overlap;
    const ContactGeometry h = bodyBody(B, A);
    if (!h.touching) return h.overlap;
    return std::min(g.overlap, h.overlap);
}

//- Depth of a placed shape beyond a plane (<= 0: inside)
double posePenetration(const BodyPose& A, const PlaneWall& w)
{
    const Eigen::Vector3d deepest = A.supportPoint(-w.normal);
    return -w.signedDistance(deepest);
}


//- Uniform hash grid over particle centres, for the insertion tests
class InsertionGrid
{
public:

    InsertionGrid(const ParticleSystem& ps, double extraRadius)
    :
        ps_(ps),
        cell_(2.0*std::max(ps.maxBoundingRadius(), extraRadius))
    {
        for (std::size_t i = 0; i < ps.size(); ++i) add(i);
    }

    void add(std::size_t i)
    {
        cells_[key(ps_.particles().position[i])].push_back(i);
    }

    //- True if a body of shape s at (x, R) overlaps a particle or a wall
    bool blocked(const BodyPose& A) const
    {
        for (const PlaneWall& w : ps_.walls())
        {
            if (w.signedDistance(A.position) < A.shape->boundingRadius()
             && posePenetration(A, w) > insertionTolerance*minHalfLength(*A.shape))
            {
                return true;
            }
        }
        const long cx = index(A.position(0));
        const long cy = index(A.position(1));
        const long cz = index(A.position(2));
        for (long dx = -1; dx <= 1; ++dx)
        for (long dy = -1; dy <= 1; ++dy)
        for (long dz = -1; dz <= 1; ++dz)
        {
            auto it = cells_.find(pack(cx + dx, cy + dy, cz + dz));
            if (it == cells_.end()) continue;
            for (std::size_t j : it->second)
            {
                const BodyPose B
                (
                    ps_.particleShape(j), ps_.particles().position[j], ps_.rotation(j)
                );
                const double h =
                    std::min(minHalfLength(*A.shape), minHalfLength(*B.shape));
                if (poseOverlap(A, B) > insertionTolerance*h) return true;
            }
        }
        return false;
    }

private:

    long index(double x) const { return static_cast<long>(std::floor(x/cell_)); }

    static std::uint64_t pack(long i, long j, long k)
    {
        const std::uint64_t m = (1ull << 21) - 1;
        return ((static_cast<std::uint64_t>(i) & m) << 42)
             | ((static_cast<std::uint64_t>(j) & m) << 21)
             | (static_cast<std::uint64_t>(k) & m);
    }

    std::uint64_t key(const Eigen::Vector3d& x) const
    {
        return pack(index(x(0)), index(x(1)), index(x(2)));
    }

    const ParticleSystem& ps_;
    double cell_;
    std::unordered_map<std::uint64_t, std::vector<std::size_t> > cells_;
};


void checkRegion(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, double R)
{
    for (int k = 0; k < 3; ++k)
    {
        if (!(hi(k) - lo(k) >= 2.0*R))
        {
            throw std::invalid_argument
            (
                "Insertion: region is smaller than the particle's bounding sphere"
            );
        }
    }
}

//- Add a particle of template t at x unless it would overlap something;
//  the orientation is drawn here, after x, by both insertion methods
bool insertAt
(
    Insertion& insertion,
    ParticleSystem& ps,
    const ParticleTemplate& t,
    InsertionGrid& grid,
    const Eigen::Vector3d& x
)
{
    const Eigen::Quaterniond q =
        t.randomOrientation ? insertion.randomRotation() : t.orientation;
    const BodyPose A(ps.shape(t.shape), x, rotationMatrix(q));
    if (grid.blocked(A)) return false;
    const std::size_t i =
        ps.addParticle(t.shape, t.material, x, q, t.velocity, t.omega, t.mode);
    ps.particles().prescribedVelocity[i] = t.velocity;
    ps.particles().prescribedOmega[i] = t.omega;
    grid.add(i);
    return true;
}

} // anonymous namespace


Insertion::Insertion(std::uint64_t seed)
:
    rng_(seed)
{}


double Insertion::uniform()
{
    return static_cast<double>(rng_() >> 11)*(1.0/9007199254740992.0);
}


Eigen::Quaterniond Insertion::randomRotation()
{
    // Shoemake's subgroup algorithm: uniform on the unit quaternions
    const double u1 = uniform(), u2 = uniform(), u3 = uniform();
    const double twoPi = 2.0*M_PI;
    const double s1 = std::sqrt(1.0 - u1), s2 = std::sqrt(u1);
    return Eigen::Quaterniond
    (
        s2*std::cos(twoPi*u3),
        s1*std::sin(twoPi*u2),
        s1*std::cos(twoPi*u2),
        s2*std::sin(twoPi*u3)
    ).normalized();
}


std::size_t Insertion::lattice
(
    ParticleSystem& ps,
    const ParticleTemplate& t,
    const Eigen::Vector3d& lo,
    const Eigen::Vector3d& hi,
    std::size_t count,
    double spacing,
    double jitter
)
{
    if (!(spacing >= 1.0) || !(jitter >= 0.0 && jitter <= 1.0))
    {
        throw std::invalid_argument("Insertion: lattice spacing >= 1 and jitter in [0, 1]");
    }
    const Superquadric& s = ps.shape(t.shape);
    const double R = s.boundingRadius();
    checkRegion(lo, hi, R);
    const double pitch = 2.0*R*spacing;
    const double shift = 0.5*jitter*(pitch - 2.0*R);
    int n[3];
    Eigen::Vector3d start;
    for (int k = 0; k < 3; ++k)
    {
        n[k] = 1 + static_cast<int>(std::floor((hi(k) - lo(k) - 2.0*R)/pitch));
        // centre the lattice in the region
        start(k) = 0.5*(lo(k) + hi(k)) - 0.5*(n[k] - 1)*pitch;
    }

    InsertionGrid grid(ps, R);
    std::size_t added = 0;
    for (int kz = 0; kz < n[2] && added < count; ++kz)
    for (int ky = 0; ky < n[1] && added < count; ++ky)
    for (int kx = 0; kx < n[0] && added < count; ++kx)
    {
        Eigen::Vector3d x = start + pitch*Eigen::Vector3d(kx, ky, kz);
        for (int k = 0; k < 3; ++k) x(k) += shift*(2.0*uniform() - 1.0);
        added += insertAt(*this, ps, t, grid, x);
    }
    return added;
}


std::size_t Insertion::randomSequential
(
    ParticleSystem& ps,
    const ParticleTemplate& t,
    const Eigen::Vector3d& lo,
    const Eigen::Vector3d& hi,
    std::size_t count,
    std::size_t maxAttempts
)
{
    const Superquadric& s = ps.shape(t.shape);
    const double R = s.boundingRadius();
    checkRegion(lo, hi, R);
    const Eigen::Vector3d a = lo + Eigen::Vector3d::Constant(R);
    const Eigen::Vector3d span = hi - lo - Eigen::Vector3d::Constant(2.0*R);

    InsertionGrid grid(ps, R);
    std::size_t added = 0;
    while (added < count)
    {
        bool placed = false;
        for (std::size_t attempt = 0; attempt < maxAttempts && !placed; ++attempt)
        {
            Eigen::Vector3d x;
            for (int k = 0; k < 3; ++k) x(k) = a(k) + span(k)*uniform();
            placed = insertAt(*this, ps, t, grid, x);
        }
        if (!placed) break;
        ++added;
    }
    return added;
}


double particleOverlap(const ParticleSystem& ps, std::size_t i, std::size_t j)
{
    const BodyPose A(ps.particleShape(i), ps.particles().position[i], ps.rotation(i));
    const BodyPose B(ps.particleShape(j), ps.particles().position[j], ps.rotation(j));
    return poseOverlap(A, B);
}


double wallPenetration(const ParticleSystem& ps, std::size_t i, std::size_t w)
{
    const BodyPose A(ps.particleShape(i), ps.particles().position[i], ps.rotation(i));
    return posePenetration(A, ps.walls().at(w));
}


std::vector<std::pair<std::size_t, std::size_t> > overlappingPairs
(
    const ParticleSystem& ps,
    double relTol
)
{
    std::vector<std::pair<std::size_t, std::size_t> > out;
    const std::size_t n = ps.size();
    if (n < 2) return out;
    std::vector<Eigen::Vector3d> x(ps.particles().position.begin(), ps.particles().position.end());
    std::vector<double> r(n);
    for (std::size_t i = 0; i < n; ++i) r[i] = ps.particleShape(i).boundingRadius();
    NeighbourSearch ns;
    ns.build(x, r, 0.0);
    for (const NeighbourSearch::Pair& p : ns.pairs())
    {
        const std::size_t i = p.first, j = p.second;
        const double h = std::min(minHalfLength(ps.particleShape(i)), minHalfLength(ps.particleShape(j)));
        if (particleOverlap(ps, i, j) > relTol*h) out.push_back(std::make_pair(i, j));
    }
    return out;
}


std::vector<std::pair<std::size_t, std::size_t> > wallPenetrations
(
    const ParticleSystem& ps,
    double relTol
)
{
    std::vector<std::pair<std::size_t, std::size_t> > out;
    for (std::size_t i = 0; i < ps.size(); ++i)
    {
        const double h = minHalfLength(ps.particleShape(i));
        for (std::size_t w = 0; w < ps.walls().size(); ++w)
        {
            if (wallPenetration(ps, i, w) > relTol*h) out.push_back(std::make_pair(i, w));
        }
    }
    return out;
}

} // End namespace superDEM
