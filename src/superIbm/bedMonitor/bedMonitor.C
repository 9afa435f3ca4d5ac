/*---------------------------------------------------------------------------*\
  superIbmFoam: particle-resolved DNS of superquadric particles
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later (as OpenFOAM).
\*---------------------------------------------------------------------------*/

#include "bedMonitor.H"
#include "particleInput.H"
#include "eigenConversion.H"
#include "Time.H"

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * //



// * * * * * * * * * * * * * * Static Member Functions * * * * * * * * * * * //

Foam::vector Foam::bedMonitor::upwards(const superDEM::DemSolver& dem)
{
    const vector g(toFoam(dem.gravity()));
    return mag(g) > VSMALL ? vector(-g/mag(g)) : vector(0, 0, 1);
}


Foam::scalarList Foam::bedMonitor::heights
(
    const superDEM::ParticleState& ps,
    const vector& up
)
{
    scalarList z(ps.size());
    forAll(z, i)
    {
        z[i] = toFoam(ps.position[i]) & up;
    }
    return z;
}


Foam::scalar Foam::bedMonitor::totalMass(const superDEM::ParticleState& ps)
{
    scalar mass = 0;
    for (const double m : ps.mass)
    {
        mass += m;
    }
    return mass;
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::bedMonitor::fail(const label i, const string& what) const
{
    FatalErrorInFunction
        << "particle " << names_[i] << " (index " << i << ") at time "
        << mesh_.time().timeName() << ": " << what.c_str() << nl
        << "    The state of this step is not written; the last written time"
        << " is intact. Reduce deltaT or maxCo, or check the particle's"
        << " material and initial state." << exit(FatalError);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::bedMonitor::bedMonitor
(
    const fvMesh& mesh,
    const dictionary& dict,
    const wordList& names,
    const superDEM::DemSolver& dem
)
:
    mesh_(mesh),
    names_(names),
    count_(dem.system().particles().size()),
    mass_(totalMass(dem.system().particles())),
    maxOverlap_(dict.getOrDefault<scalar>("maxOverlap", 0.25))
{
    if (dict.found("writeInterval"))
    {
        FatalIOErrorInFunction(dict)
            << "bedMonitor: writeInterval: the bed series are the function"
            << " object bedSeries: functions { bed { type bedSeries;"
            << " writeInterval 1; } } in system/controlDict"
            << exit(FatalIOError);
    }
    particleInput::checkKeywords(dict, {"maxOverlap"});
    if (!(maxOverlap_ > 0 && maxOverlap_ <= 0.5))
    {
        FatalIOErrorInFunction(dict)
            << "bedMonitor: maxOverlap " << maxOverlap_ << " outside (0, 0.5]"
            << exit(FatalIOError);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::bedMonitor::check
(
    const superDEM::DemSolver& dem,
    const UList<vector>& hydroForce
) const
{
    const superDEM::ParticleState& ps = dem.system().particles();
    if (label(ps.size()) != count_)
    {
        FatalErrorInFunction
            << ps.size() << " particles at time " << mesh_.time().timeName()
            << ", " << count_ << " at the start" << exit(FatalError);
    }
    const scalar mass = totalMass(ps);
    if (mag(mass - mass_) > 1e-12*mass_)
    {
        FatalErrorInFunction
            << "particle mass " << mass << " kg at time "
            << mesh_.time().timeName() << ", " << mass_ << " kg at the start"
            << exit(FatalError);
    }

    const boundBox& bb = mesh_.bounds();
    for (std::size_t i = 0; i < ps.size(); ++i)
    {
        const Eigen::Vector4d q(ps.orientation[i].coeffs());
        if
        (
            !ps.position[i].allFinite() || !ps.velocity[i].allFinite()
         || !ps.omega[i].allFinite() || !q.allFinite()
        )
        {
            fail(i, "a position, velocity or orientation is not finite");
        }
        for (const superDEM::PlaneWall& w : dem.system().walls())
        {
            if ((ps.position[i] - w.point).dot(w.normal) < 0)
            {
                const scalar weight = dem.netWeight(i).norm();
                fail
                (
                    i,
                    "its centre " + Foam::name(toFoam(ps.position[i]))
                  + " lies behind the DEM wall through "
                  + Foam::name(toFoam(w.point)) + " with normal "
                  + Foam::name(toFoam(w.normal)) + ": it went through the"
                  + " wall within one fluid step, pushed by a fluid load of "
                  + Foam::name(mag(hydroForce[i])) + " N (its weight less"
                  + " buoyancy: " + Foam::name(weight) + " N). The fluid"
                  + " load on a flat face landing parallel on a no-slip wall"
                  + " does this (see Limits of the method in"
                  + " validation/README.md): round the faces (epsilon1 and"
                  + " epsilon2 >= 0.3)"
                );
            }
        }
        if (!bb.contains(toFoam(ps.position[i])))
        {
            fail
            (
                i,
                "its centre " + Foam::name(toFoam(ps.position[i]))
              + " left the mesh (bounds " + Foam::name(bb.min()) + " "
              + Foam::name(bb.max()) + "); add a DEM wall there"
            );
        }
    }
    const scalar overlap = dem.statistics().maxRelativeOverlap;
    if (overlap > maxOverlap_)
    {
        FatalErrorInFunction
            << "a contact overlaps by " << overlap << " of the smaller body's"
            << " smallest half-length at time " << mesh_.time().timeName()
            << " (bedMonitor maxOverlap " << maxOverlap_ << "): the contacts"
            << " are too fast for the DEM step or the particles too soft for"
            << " their speed; reduce deltaT or maxCo, or raise the material's"
            << " youngsModulus"
            << exit(FatalError);
    }
}


// ************************************************************************* //
