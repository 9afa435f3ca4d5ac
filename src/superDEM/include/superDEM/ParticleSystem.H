/*---------------------------------------------------------------------------*\
Class
    superDEM::ParticleState, superDEM::PlaneWall, superDEM::ParticleSystem

Description
    Data only, no physics. ParticleState is a structure of arrays with one
    entry per particle: position, velocity, orientation (body -> world
    quaternion), angular velocity (world frame), contact force/torque
    accumulators, external (fluid) force/torque, shape and material
    indices, motion mode, mass and principal inertia. Kernels (integrator,
    detection, contact law) act on indices into these arrays, so the layout
    can change without touching the physics.

    ParticleSystem owns the shapes, the material table, the particles and
    the walls (infinite planes, normal pointing into the domain).

    All torques and angular velocities are stored in the world frame; the
    integrator converts to the body frame where the Euler equations are
    solved.

Usage
    superDEM::ParticleSystem ps;
    int sq  = ps.addShape(superDEM::Superquadric(3e-3, 3e-3, 3.1e-3, 0.05, 1));
    int mat = ps.materials().addMaterial(superDEM::Material(708.5, 1e7, 0.3));
    ps.materials().setPair(mat, mat, 0.5, 0.4);
    ps.addBoxWalls(Eigen::Vector3d::Zero(), Eigen::Vector3d(0.11, 0.11, 0.41), mat);
    std::size_t i = ps.addParticle(sq, mat, Eigen::Vector3d(0.05, 0.05, 0.1));

SourceFiles
    ParticleSystem.C

\*---------------------------------------------------------------------------*/

#ifndef superDEM_ParticleSystem_H
#define superDEM_ParticleSystem_H

#include "superDEM/Material.H"
#include "superDEM/Superquadric.H"

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <Eigen/StdVector>
#include <cstddef>
#include <vector>

namespace superDEM
{

//- How a particle moves
enum class MotionMode
{
    Free,        //!< Newton-Euler equations
    Fixed,       //!< never moves, zero velocity
    Prescribed   //!< moves with prescribedVelocity / prescribedOmega
};

typedef std::vector<Eigen::Vector3d> Vector3dList;
typedef std::vector<Eigen::Quaterniond, Eigen::aligned_allocator<Eigen::Quaterniond> >
    QuaternionList;


//- Structure of arrays holding the state of all particles
struct ParticleState
{
    //- Centre of mass [m]
    Vector3dList position;
    //- Translational velocity [m/s]
    Vector3dList velocity;
    //- Orientation, rotates body-frame vectors into the world frame
    QuaternionList orientation;
    //- Angular velocity, world frame [rad/s]
    Vector3dList omega;
    //- Contact force accumulator [N]
    Vector3dList force;
    //- Contact torque accumulator about the centre, world frame [N m]
    Vector3dList torque;
    //- External (e.g. fluid) force, set from outside [N]
    Vector3dList externalForce;
    //- External torque about the centre, world frame [N m]
    Vector3dList externalTorque;
    //- Velocity imposed on Prescribed particles
    Vector3dList prescribedVelocity;
    //- Angular velocity (world) imposed on Prescribed particles
    Vector3dList prescribedOmega;
    //- Index into ParticleSystem shapes
    std::vector<int> shape;
    //- Index into the material table
    std::vector<int> material;
    //- Motion mode
    std::vector<MotionMode> mode;
    //- Mass [kg]
    std::vector<double> mass;
    //- Principal moments of inertia (body axes) [kg m^2]
    Vector3dList inertia;

    //- Number of particles
    std::size_t size() const { return position.size(); }

    //- Append one particle, all loads zero; returns its index
    std::size_t append
    (
        int shapeIndex,
        int materialIndex,
        double m,
        const Eigen::Vector3d& principalInertia,
        const Eigen::Vector3d& x,
        const Eigen::Quaterniond& q,
        const Eigen::Vector3d& v,
        const Eigen::Vector3d& w,
        MotionMode motion
    );
};


//- Infinite plane wall; normal points into the domain
struct PlaneWall
{
    //- A point on the plane
    Eigen::Vector3d point;
    //- Unit normal pointing into the domain
    Eigen::Vector3d normal;
    //- Material index of the wall
    int material;

    PlaneWall
    (
        const Eigen::Vector3d& p = Eigen::Vector3d::Zero(),
        const Eigen::Vector3d& n = Eigen::Vector3d::UnitZ(),
        int mat = 0
    );

    //- Signed distance of x from the plane (positive inside the domain)
    double signedDistance(const Eigen::Vector3d& x) const
    {
        return (x - point).dot(normal);
    }
};

//- The six planes bounding the axis-aligned box [lo, hi] (normals inward)
std::vector<PlaneWall> boxWalls
(
    const Eigen::Vector3d& lo,
    const Eigen::Vector3d& hi,
    int material
);


//- Rotation matrix of a quaternion (q0 scalar), paper eq. (2.12);
//  maps body-frame vectors to the world frame. q is normalised first.
Eigen::Matrix3d rotationMatrix(const Eigen::Quaterniond& q);


class ParticleSystem
{
public:

    //- Add a shape, returns its index
    int addShape(const Superquadric& s);

    //- Material table (add materials and pairs through it)
    MaterialTable& materials() { return materials_; }
    const MaterialTable& materials() const { return materials_; }

    //- Add a wall, returns its index
    int addWall(const PlaneWall& w);

    //- Add the six walls of an axis-aligned box
    void addBoxWalls(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, int material);

    //- Add a particle; mass and inertia from the shape volume and the
    //  material density. Returns the particle index.
    std::size_t addParticle
    (
        int shapeIndex,
        int materialIndex,
        const Eigen::Vector3d& position,
        const Eigen::Quaterniond& orientation = Eigen::Quaterniond::Identity(),
        const Eigen::Vector3d& velocity = Eigen::Vector3d::Zero(),
        const Eigen::Vector3d& omega = Eigen::Vector3d::Zero(),
        MotionMode mode = MotionMode::Free
    );

    //- Particle data
    ParticleState& particles() { return particles_; }
    const ParticleState& particles() const { return particles_; }

    //- Shapes
    const Superquadric& shape(int i) const { return shapes_.at(i); }
    std::size_t nShapes() const { return shapes_.size(); }

    //- Shape of particle i
    const Superquadric& particleShape(std::size_t i) const
    {
        return shapes_[particles_.shape[i]];
    }

    //- Walls
    const std::vector<PlaneWall>& walls() const { return walls_; }

    //- Number of particles
    std::size_t size() const { return particles_.size(); }

    //- Rotation matrix (body -> world) of particle i
    Eigen::Matrix3d rotation(std::size_t i) const
    {
        return rotationMatrix(particles_.orientation[i]);
    }

    //- World-frame inertia tensor of particle i
    Eigen::Matrix3d worldInertia(std::size_t i) const;

    //- Translational plus rotational kinetic energy of all free particles
    double kineticEnergy() const;

    //- Total linear momentum of free particles
    Eigen::Vector3d linearMomentum() const;

    //- Total angular momentum about the origin of free particles
    Eigen::Vector3d angularMomentum() const;

    //- Largest bounding radius over particles (0 if none)
    double maxBoundingRadius() const;

private:

    std::vector<Superquadric> shapes_;
    MaterialTable materials_;
    ParticleState particles_;
    std::vector<PlaneWall> walls_;
};

} // End namespace superDEM

#endif
