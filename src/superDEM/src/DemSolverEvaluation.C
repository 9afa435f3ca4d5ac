// DemSolver: what an evaluation of the contact forces needs first: caches, poses, the neighbour and wall lists (see DemSolver.H)

#include "superDEM/DemSolver.H"
#include "DemSolverDetail.H"

#include <algorithm>

namespace superDEM
{

using detail::minHalfLength;
using detail::massForContact;

void DemSolver::buildWallList()
{
    // A particle is within skin/2 of xBuild_ until the next build, and the
    // signed distance changes by at most as much: a wall further than
    // r + skin/2 cannot be a candidate before then (r + skin: margin for
    // round-off)
    const std::vector<PlaneWall>& walls = system_.walls();
    wallList_.clear();
    for (std::size_t i = 0; i < xBuild_.size(); ++i)
    {
        for (std::size_t w = 0; w < walls.size(); ++w)
        {
            if
            (
                walls[w].signedDistance(xBuild_[i])
              < rCache_[i] + skin_ + lubricationReach()
            )
            {
                wallList_.emplace_back(static_cast<int>(i), static_cast<int>(w));
            }
        }
    }
    wallsBuilt_ = walls.size();
}


DemSolver::EvaluationKind DemSolver::prepareEvaluation()
{
    ParticleState& p = system_.particles();
    const std::size_t n = p.size();

    // ---- per particle: zero the contact loads, rotation matrices (none
    // for all-sphere systems, which never read them), bounding radii
    rCache_.resize(n);
    radiusCache_.resize(n);
    massCache_.resize(n);
    // (the particles are scanned only when some shape is not a sphere)
    bool anyNonSphere = false;
    for (std::size_t s = 0; s < system_.nShapes() && !anyNonSphere; ++s)
    {
        anyNonSphere = !system_.shape(static_cast<int>(s)).isSphere();
    }
    if (anyNonSphere)
    {
        anyNonSphere = false;
        for (std::size_t i = 0; i < n && !anyNonSphere; ++i)
        {
            anyNonSphere = !system_.particleShape(i).isSphere();
        }
    }
    const bool rotationsCurrent = rotationsCurrent_ && rot_.size() == (anyNonSphere ? n : 0);
    rotationsCurrent_ = false;
    rot_.resize(anyNonSphere ? n : 0);
    rotOrientation_.resize(rot_.size());
    // Radii per shape: the volume-equivalent one costs a cbrt and more
    shapeRadius_.resize(system_.nShapes());
    shapeContactRadius_.resize(system_.nShapes());
    shapeMinHalfLength_.resize(system_.nShapes());
    for (std::size_t s = 0; s < system_.nShapes(); ++s)
    {
        shapeRadius_[s] = system_.shape(static_cast<int>(s)).boundingRadius();
        shapeContactRadius_[s] = contactRadius(system_.shape(static_cast<int>(s)));
        shapeMinHalfLength_[s] = minHalfLength(system_.shape(static_cast<int>(s)));
    }
    // Some pair with rolling friction: the inertia per particle it reads
    bool rolling = false;
    for (const HertzMindlinParameters& prm : lawCache_) rolling = rolling || prm.rollingFriction > 0.0;
    inertiaCache_.resize(rolling ? n : 0);
    const long nl = static_cast<long>(n);
    double rMax = 0.0;
    // All particles Free, and all of one contact radius, mass and material
    // (a bed of equal spheres): the candidates need no mode test, and
    // every sphere pair has the same law parameters, R* and m*
    bool allFree = true;
    bool allEqual = n > 0;
    for (long k = 0; k < nl; ++k)
    {
        const std::size_t i = static_cast<std::size_t>(k);
        p.force[i].setZero();
        p.torque[i].setZero();
        if (anyNonSphere && !rotationsCurrent)
        {
            rot_[i] = system_.rotation(i);
            rotOrientation_[i] = p.orientation[i];
        }
        rCache_[i] = shapeRadius_[p.shape[i]];
        radiusCache_[i] = shapeContactRadius_[p.shape[i]];
        massCache_[i] = massForContact(p, i);
        if (rolling)
        {
            inertiaCache_[i] = p.mode[i] == MotionMode::Free ? p.inertia[i].minCoeff() : 1e300;
        }
        rMax = std::max(rMax, rCache_[i]);
        allFree = allFree && p.mode[i] == MotionMode::Free;
        allEqual = allEqual && radiusCache_[i] == radiusCache_[0]
         && massCache_[i] == massCache_[0] && p.material[i] == p.material[0];
    }
    equalSpheres_ = allEqual && !anyNonSphere;
    // (equal bodies of any shape: equalLaw_ set, for applyContact too)
    equalLaw_ = nullptr;
    if (allEqual)
    {
        equalREff_ = effectiveRadius(radiusCache_[0], radiusCache_[0]);
        equalMEff_ = effectiveMass(massCache_[0], massCache_[0]);
        equalLaw_ = &lawCache_[p.material[0]*lawCacheMaterials_ + p.material[0]];
    }
    // (and exact cylinders: pairs straight to detectCylinderPair, no shape
    // lookups per pair)
    bool allCylinders = anyNonSphere && narrow_.exactCylinders;
    for (std::size_t s = 0; s < system_.nShapes() && allCylinders; ++s)
    {
        allCylinders = system_.shape(static_cast<int>(s)).isCylinder();
    }
    allCylinders_ = allCylinders;
    // Poses for the narrow phase: made once here, not twice per pair
    // (cylinders: only what their paths read)
    poses_.clear();
    cylinders_.clear();
    if (allCylinders)
    {
        cylinders_.reserve(n);
        for (std::size_t i = 0; i < n; ++i)
        {
            cylinders_.emplace_back(BodyPose(system_.particleShape(i), p.position[i], rot_[i]));
        }
    }
    else if (anyNonSphere)
    {
        poses_.reserve(n);
        for (std::size_t i = 0; i < n; ++i)
        {
            poses_.emplace_back(system_.particleShape(i), p.position[i], rot_[i]);
        }
    }

    // Verlet lists of particle pairs and particle-wall candidates (a
    // single particle has no pairs: no neighbour search at all)
    const std::vector<PlaneWall>& walls = system_.walls();
    {
        bool rebuild =
            xBuild_.size() != n || !(skin_ > 0.0) || wallsBuilt_ != walls.size()
         || !historyAligned_;
        for (std::size_t i = 0; i < n && !rebuild; ++i)
        {
            rebuild =
                (p.position[i] - xBuild_[i]).squaredNorm() > 0.25*skin_*skin_;
        }
        if (rebuild)
        {
            skin_ = 0.1*rMax;
            xBuild_.assign(p.position.begin(), p.position.end());
            if (n > 1)
            {
                neighbours_.build(xBuild_, rCache_, skin_ + lubricationReach());
            }
            buildWallList();
            alignHistory();
        }
    }

    return EvaluationKind{anyNonSphere, allFree, allCylinders};
}

} // End namespace superDEM
