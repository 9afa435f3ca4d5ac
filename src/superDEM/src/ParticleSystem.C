// Particle data containers (see ParticleSystem.H)

#include "superDEM/ParticleSystem.H"
#include "RotationMatrix.H"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace superDEM
{

std::size_t ParticleState::append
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
)
{
    const Eigen::Vector3d zero = Eigen::Vector3d::Zero();
    position.push_back(x);
    velocity.push_back(motion == MotionMode::Fixed ? zero : v);
    orientation.push_back(q.normalized());
    omega.push_back(motion == MotionMode::Fixed ? zero : w);
    force.push_back(zero);
    torque.push_back(zero);
    externalForce.push_back(zero);
    externalTorque.push_back(zero);
    prescribedVelocity.push_back(v);
    prescribedOmega.push_back(w);
    shape.push_back(shapeIndex);
    material.push_back(materialIndex);
    mode.push_back(motion);
    mass.push_back(m);
    inertia.push_back(principalInertia);
    return position.size() - 1;
}


PlaneWall::PlaneWall(const Eigen::Vector3d& p, const Eigen::Vector3d& n, int mat)
:
    point(p), normal(n), material(mat)
{
    const double len = n.norm();
    if (!(len > 0.0) || !std::isfinite(len))
    {
        throw std::invalid_argument("PlaneWall: normal must be a non-zero finite vector");
    }
    normal /= len;
}


std::vector<PlaneWall> boxWalls
(
    const Eigen::Vector3d& lo,
    const Eigen::Vector3d& hi,
    int material
)
{
    if (!((hi - lo).minCoeff() > 0.0))
    {
        throw std::invalid_argument("boxWalls: hi must exceed lo in every direction");
    }
    std::vector<PlaneWall> w;
    for (int k = 0; k < 3; ++k)
    {
        Eigen::Vector3d e = Eigen::Vector3d::Zero();
        e[k] = 1.0;
        w.push_back(PlaneWall(lo, e, material));
        w.push_back(PlaneWall(hi, -e, material));
    }
    return w;
}


Eigen::Matrix3d rotationMatrix(const Eigen::Quaterniond& qIn)
{
    return rotationMatrixOf(qIn);
}


int ParticleSystem::addShape(const Superquadric& s)
{
    shapes_.push_back(s);
    return static_cast<int>(shapes_.size() - 1);
}


int ParticleSystem::addWall(const PlaneWall& w)
{
    materials_.material(w.material);
    walls_.push_back(w);
    return static_cast<int>(walls_.size() - 1);
}


void ParticleSystem::addBoxWalls
(
    const Eigen::Vector3d& lo,
    const Eigen::Vector3d& hi,
    int material
)
{
    for (const PlaneWall& w : boxWalls(lo, hi, material)) addWall(w);
}


std::size_t ParticleSystem::addParticle
(
    int shapeIndex,
    int materialIndex,
    const Eigen::Vector3d& position,
    const Eigen::Quaterniond& orientation,
    const Eigen::Vector3d& velocity,
    const Eigen::Vector3d& omega,
    MotionMode mode
)
{
    if (shapeIndex < 0 || static_cast<std::size_t>(shapeIndex) >= shapes_.size())
    {
        std::ostringstream os;
        os << "ParticleSystem: shape index " << shapeIndex << " out of range";
        throw std::out_of_range(os.str());
    }
    const Material& m = materials_.material(materialIndex);
    if (!position.allFinite() || !velocity.allFinite() || !omega.allFinite()
     || !orientation.coeffs().allFinite() || !(orientation.norm() > 0.0))
    {
        throw std::invalid_argument("ParticleSystem: non-finite particle state");
    }
    const Superquadric& s = shapes_[shapeIndex];
    return particles_.append
    (
        shapeIndex, materialIndex,
        m.density*s.volume(), m.density*s.inertiaPerDensity(),
        position, orientation, velocity, omega, mode
    );
}


Eigen::Matrix3d ParticleSystem::worldInertia(std::size_t i) const
{
    const Eigen::Matrix3d R = rotation(i);
    return R*particles_.inertia[i].asDiagonal()*R.transpose();
}


double ParticleSystem::kineticEnergy() const
{
    double e = 0.0;
    for (std::size_t i = 0; i < size(); ++i)
    {
        if (particles_.mode[i] != MotionMode::Free) continue;
        const Eigen::Vector3d& w = particles_.omega[i];
        e += 0.5*particles_.mass[i]*particles_.velocity[i].squaredNorm()
           + 0.5*w.dot(worldInertia(i)*w);
    }
    return e;
}


Eigen::Vector3d ParticleSystem::linearMomentum() const
{
    Eigen::Vector3d p = Eigen::Vector3d::Zero();
    for (std::size_t i = 0; i < size(); ++i)
    {
        if (particles_.mode[i] != MotionMode::Free) continue;
        p += particles_.mass[i]*particles_.velocity[i];
    }
    return p;
}


Eigen::Vector3d ParticleSystem::angularMomentum() const
{
    Eigen::Vector3d L = Eigen::Vector3d::Zero();
    for (std::size_t i = 0; i < size(); ++i)
    {
        if (particles_.mode[i] != MotionMode::Free) continue;
        L += particles_.position[i].cross(particles_.mass[i]*particles_.velocity[i])
           + worldInertia(i)*particles_.omega[i];
    }
    return L;
}


double ParticleSystem::maxBoundingRadius() const
{
    double r = 0.0;
    for (std::size_t i = 0; i < size(); ++i)
    {
        r = std::max(r, particleShape(i).boundingRadius());
    }
    return r;
}

} // End namespace superDEM
