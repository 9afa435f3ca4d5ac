/*---------------------------------------------------------------------------*\
Class
    superDEM::ParticleTemplate, superDEM::Insertion

Description
    Fills a box-shaped region with copies of one particle template, either
    on a cubic lattice or by random sequential addition, without overlap
    with each other, with the particles already in the system or with the
    walls. Overlap means the exact narrow phase (NarrowPhase.H) reports a
    positive depth, after a bounding-sphere pre-test. Orientations are
    fixed or uniformly random (uniform on the unit quaternions). The random
    numbers come from std::mt19937_64 and a fixed conversion to [0, 1), so
    a seed gives the same particles on every platform.

    overlappingPairs() and wallPenetrations() check a system that was
    filled by hand (e.g. from a dictionary).

Usage
    superDEM::ParticleTemplate t;
    t.shape = ps.addShape(superDEM::Superquadric::sphere(3.6e-3));
    t.material = glass;
    t.randomOrientation = true;
    superDEM::Insertion ins(1);                       // seed
    std::size_t n = ins.randomSequential(ps, t, lo, hi, 3544, 1000);
    // n < 3544: the region is too full for random sequential addition
    std::size_t m = ins.lattice(ps, t, lo, hi, 100, 1.05, 0.2);

SourceFiles
    Insertion.C

\*---------------------------------------------------------------------------*/

#ifndef superDEM_Insertion_H
#define superDEM_Insertion_H

#include "superDEM/ParticleSystem.H"

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstddef>
#include <cstdint>
#include <random>
#include <utility>
#include <vector>

namespace superDEM
{

//- What every inserted particle looks like
struct ParticleTemplate
{
    //- Shape index in the ParticleSystem
    int shape;
    //- Material index
    int material;
    //- Uniformly random orientation (else orientation below)
    bool randomOrientation;
    //- Fixed orientation (body -> world)
    Eigen::Quaterniond orientation;
    //- Initial velocity [m/s]
    Eigen::Vector3d velocity;
    //- Initial angular velocity, world frame [rad/s]
    Eigen::Vector3d omega;
    //- Motion mode
    MotionMode mode;

    ParticleTemplate()
    :
        shape(0),
        material(0),
        randomOrientation(false),
        orientation(Eigen::Quaterniond::Identity()),
        velocity(Eigen::Vector3d::Zero()),
        omega(Eigen::Vector3d::Zero()),
        mode(MotionMode::Free)
    {}
};


class Insertion
{
public:

    //- Construct with the seed of the random numbers
    explicit Insertion(std::uint64_t seed = 1);

    //- Uniform random number in [0, 1) (53 bits)
    double uniform();

    //- Uniformly distributed random rotation
    Eigen::Quaterniond randomRotation();

    //- Cubic lattice of pitch spacing x (bounding diameter) inside
    //  [lo, hi] (the bounding sphere stays inside), filled in layers from
    //  the lowest z. Each site is moved by a random offset of up to
    //  jitter x (pitch - bounding diameter)/2 per axis. Sites where the
    //  particle would overlap something are skipped. Returns the number
    //  inserted (less than count when the region is full).
    std::size_t lattice
    (
        ParticleSystem& ps,
        const ParticleTemplate& t,
        const Eigen::Vector3d& lo,
        const Eigen::Vector3d& hi,
        std::size_t count,
        double spacing = 1.0,
        double jitter = 0.0
    );

    //- Random sequential addition of count particles with centres uniform
    //  in [lo + R, hi - R] (R: bounding radius); a particle is given up
    //  after maxAttempts rejected positions. Returns the number inserted.
    std::size_t randomSequential
    (
        ParticleSystem& ps,
        const ParticleTemplate& t,
        const Eigen::Vector3d& lo,
        const Eigen::Vector3d& hi,
        std::size_t count,
        std::size_t maxAttempts = 1000
    );

private:

    std::mt19937_64 rng_;
};


//- Exact overlap depth of particles i and j of ps (<= 0: apart)
double particleOverlap(const ParticleSystem& ps, std::size_t i, std::size_t j);

//- Depth to which particle i crosses wall w (<= 0: on the inner side)
double wallPenetration(const ParticleSystem& ps, std::size_t i, std::size_t w);

//- Particle pairs (i < j) overlapping by more than relTol x the smaller
//  min half-length (linked cells + exact narrow phase)
std::vector<std::pair<std::size_t, std::size_t> > overlappingPairs
(
    const ParticleSystem& ps,
    double relTol = 1e-9
);

//- (particle, wall) pairs where the particle crosses the wall plane by more
//  than relTol x its min half-length
std::vector<std::pair<std::size_t, std::size_t> > wallPenetrations
(
    const ParticleSystem& ps,
    double relTol = 1e-9
);

} // End namespace superDEM

#endif
