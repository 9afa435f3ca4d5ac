/*---------------------------------------------------------------------------*\
  superIbmFoam: particle-resolved DNS of superquadric particles
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later (as OpenFOAM).
\*---------------------------------------------------------------------------*/

#include "bedSeries.H"
#include "immersedBoundary.H"
#include "bedMonitor.H"
#include "eigenConversion.H"
#include "particleInput.H"
#include "functionObjectKeywords.H"
#include "functionObjectFile.H"
#include "addToRunTimeSelectionTable.H"
#include "Time.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(bedSeries, 0);
    addToRunTimeSelectionTable(functionObject, bedSeries, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::functionObjects::bedSeries::bedSeries
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    fvMeshFunctionObject(name, runTime, dict),
    ibm_(immersedBoundary::lookup(mesh_, dict)),
    up_(bedMonitor::upwards(ibm_.demSolver())),
    mass_(bedMonitor::totalMass(ibm_.particles().particles())),
    file_(),
    writtenTimeIndex_(runTime.timeIndex())
{
    particleInput::checkKeywords(dict, functionObjectKeywords({}));
    if (!ibm_.anyFree())
    {
        FatalIOErrorInFunction(dict)
            << name << ": bedSeries needs a free particle (motion free)"
            << exit(FatalIOError);
    }
    if (Pstream::master())
    {
        file_ = openFunctionObjectFile(time_, name, "bed.dat");
        file_()
            << "# Bed of " << ibm_.nParticles() << " particles, " << mass_
            << " kg; heights along " << up_ << " [m], forces [N]" << nl
            << "# Time particles mass zMean z95 zMax uzMean kineticEnergy"
            << " maxOverlap particleContacts wallContacts hydroForceUp"
            << " netWeight" << endl;
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::functionObjects::bedSeries::execute()
{
    return true;
}


bool Foam::functionObjects::bedSeries::write()
{
    if (!Pstream::master() || writtenTimeIndex_ == time_.timeIndex())
    {
        return true;
    }
    writtenTimeIndex_ = time_.timeIndex();

    const superDEM::DemSolver& dem = ibm_.demSolver();
    const superDEM::ParticleState& ps = dem.system().particles();
    scalarList z(bedMonitor::heights(ps, up_));
    const label n = z.size();
    scalar zMean = 0, uzMean = 0, kinetic = 0, weight = 0, Fup = 0;
    for (label i = 0; i < n; ++i)
    {
        zMean += z[i]/n;
        uzMean += (toFoam(ps.velocity[i]) & up_)/n;
        kinetic += 0.5*ps.mass[i]*ps.velocity[i].squaredNorm();
        weight -= toFoam(dem.netWeight(i)) & up_;
        Fup += ibm_.hydroForce(i) & up_;
    }
    Foam::sort(z);
    const scalar z95 = n ? z[min(n - 1, label(0.95*n))] : 0;
    const scalar zMax = n ? z[n - 1] : 0;
    const superDEM::SolverStatistics& stats = dem.statistics();

    file_()
        << time_.value() << ' ' << n << ' ' << mass_ << ' ' << zMean
        << ' ' << z95 << ' ' << zMax << ' ' << uzMean << ' ' << kinetic
        << ' ' << stats.maxRelativeOverlap << ' '
        << label(stats.particleContacts) << ' ' << label(stats.wallContacts)
        << ' ' << Fup << ' ' << weight << endl;
    return true;
}


// ************************************************************************* //
