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

namespace
{

Foam::scalar totalMass(const superDEM::ParticleState& ps)
{
    Foam::scalar mass = 0;
    for (const double m : ps.mass)
    {
        mass += m;
    }
    return mass;
}

} // End anonymous namespace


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


Foam::scalarList Foam::bedMonitor::heights
(
    const superDEM::ParticleState& ps
) const
{
    scalarList z(ps.size());
    forAll(z, i)
    {
        z[i] = toFoam(ps.position[i]) & up_;
    }
    return z;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::bedMonitor::bedMonitor
(
    const fvMesh& mesh,
    const dictionary& dict,
    const wordList& names,
    const superDEM::DemSolver& dem,
    const scalar rhoFluid
)
:
    mesh_(mesh),
    names_(names),
    rhoFluid_(rhoFluid),
    up_(0, 0, 1),
    g_(0),
    count_(dem.system().particles().size()),
    mass_(0),
    writeInterval_(dict.getOrDefault<label>("writeInterval", 1)),
    maxOverlap_(dict.getOrDefault<scalar>("maxOverlap", 0.25)),
    output_()
{
    particleInput::checkKeywords(dict, {"writeInterval", "maxOverlap"});
    if (writeInterval_ < 1)
    {
        FatalIOErrorInFunction(dict)
            << "bedMonitor: writeInterval " << writeInterval_
            << " must be >= 1" << exit(FatalIOError);
    }
    if (!(maxOverlap_ > 0 && maxOverlap_ <= 0.5))
    {
        FatalIOErrorInFunction(dict)
            << "bedMonitor: maxOverlap " << maxOverlap_ << " outside (0, 0.5]"
            << exit(FatalIOError);
    }
    const vector g(toFoam(dem.gravity()));
    g_ = mag(g);
    if (g_ > VSMALL)
    {
        up_ = -g/g_;
    }
    mass_ = totalMass(dem.system().particles());

    if (Pstream::master())
    {
        const Time& runTime = mesh_.time();
        const fileName dir
        (
            runTime.globalPath()/"postProcessing"/"bed"/runTime.timeName()
        );
        mkDir(dir);
        output_.reset(new OFstream(dir/"bed.dat"));
        if (!output_->good())
        {
            FatalErrorInFunction
                << "cannot open " << output_->name() << exit(FatalError);
        }
        output_->precision(10);
        output_()
            << "# Bed of " << count_ << " particles, " << mass_ << " kg;"
            << " heights along " << up_ << " [m], forces [N]" << nl
            << "# Time particles mass zMean z95 zMax uzMean kineticEnergy"
            << " maxOverlap particleContacts wallContacts hydroForceUp"
            << " netWeight" << endl;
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


void Foam::bedMonitor::write
(
    const superDEM::DemSolver& dem,
    const UList<vector>& hydroForce
)
{
    if (mesh_.time().timeIndex() % writeInterval_ != 0 || !Pstream::master())
    {
        return;
    }
    const superDEM::ParticleState& ps = dem.system().particles();
    scalarList z(heights(ps));
    const label n = z.size();
    scalar zMean = 0, uzMean = 0, kinetic = 0, volume = 0, Fup = 0;
    for (label i = 0; i < n; ++i)
    {
        zMean += z[i]/n;
        uzMean += (toFoam(ps.velocity[i]) & up_)/n;
        kinetic += 0.5*ps.mass[i]*ps.velocity[i].squaredNorm();
        volume += dem.system().particleShape(i).volume();
        Fup += hydroForce[i] & up_;
    }
    Foam::sort(z);
    const scalar z95 = n ? z[min(n - 1, label(0.95*n))] : 0;
    const scalar zMax = n ? z[n - 1] : 0;
    const superDEM::SolverStatistics& stats = dem.statistics();

    output_()
        << mesh_.time().value() << ' ' << n << ' ' << mass_ << ' ' << zMean
        << ' ' << z95 << ' ' << zMax << ' ' << uzMean << ' ' << kinetic
        << ' ' << stats.maxRelativeOverlap << ' ' << label(stats.particleContacts)
        << ' ' << label(stats.wallContacts) << ' ' << Fup
        << ' ' << (mass_ - rhoFluid_*volume)*g_ << endl;
}


// ************************************************************************* //
