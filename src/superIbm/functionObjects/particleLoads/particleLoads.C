/*---------------------------------------------------------------------------*\
  superIbmFoam: particle-resolved DNS of superquadric particles
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later (as OpenFOAM).
\*---------------------------------------------------------------------------*/

#include "particleLoads.H"
#include "immersedBoundary.H"
#include "particleInput.H"
#include "functionObjectKeywords.H"
#include "functionObjectFile.H"
#include "addToRunTimeSelectionTable.H"
#include "Time.H"
#include "wordRes.H"
#include "stringListOps.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(particleLoads, 0);
    addToRunTimeSelectionTable(functionObject, particleLoads, dictionary);
}
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::labelList Foam::functionObjects::particleLoads::select
(
    const dictionary& dict
) const
{
    const wordList& names = ibm_.names();
    if (!dict.found("particles"))
    {
        if (names.size() > 20)
        {
            FatalIOErrorInFunction(dict)
                << name() << ": " << names.size() << " particles: name the"
                << " ones to write in `particles` (every written time holds"
                << " all in uniform/particleState)" << exit(FatalIOError);
        }
        return identity(names.size());
    }
    const wordRes patterns(dict.get<wordRes>("particles"));
    for (const wordRe& pattern : patterns)
    {
        if (!pattern.isPattern() && !names.found(pattern))
        {
            FatalIOErrorInFunction(dict)
                << name() << ": no particle named " << pattern
                << exit(FatalIOError);
        }
    }
    return findStrings(patterns, names);
}


void Foam::functionObjects::particleLoads::openFiles()
{
    if (!Pstream::master())
    {
        return;
    }
    files_.setSize(selected_.size());
    forAll(selected_, j)
    {
        const label i = selected_[j];
        const word& particle = ibm_.names()[i];
        files_.set
        (
            j,
            openFunctionObjectFile
            (
                time_, name(), particle + ".dat",
                " (" + Foam::name(j) + " of " + Foam::name(selected_.size())
              + " particle files open; the limit of open files, ulimit -n,"
                " may be too low: name fewer particles)"
            )
        );
        OFstream& os = files_[j];
        os  << "# Particle " << particle << ": hydrodynamic force [N] and"
            << " torque [N m] about the centre; C_D, C_L, C_T with Uref "
            << ibm_.Uref() << ", drag " << ibm_.dragDirection() << ", lift "
            << ibm_.liftDirection() << ", d = " << ibm_.equivalentDiameter(i)
            << nl
            << "# Time Fx Fy Fz Tx Ty Tz Cd Cl Ct x y z Ux Uy Uz wx wy wz"
            << endl;
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::functionObjects::particleLoads::particleLoads
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    fvMeshFunctionObject(name, runTime, dict),
    ibm_(immersedBoundary::lookup(mesh_, dict)),
    selected_(),
    files_(),
    writtenTimeIndex_(runTime.timeIndex())
{
    particleInput::checkKeywords(dict, functionObjectKeywords({"particles"}));
    selected_ = select(dict);
    openFiles();
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::functionObjects::particleLoads::execute()
{
    return true;
}


bool Foam::functionObjects::particleLoads::write()
{
    if (!Pstream::master() || writtenTimeIndex_ == time_.timeIndex())
    {
        return true;
    }
    writtenTimeIndex_ = time_.timeIndex();

    const superDEM::ParticleState& ps = ibm_.particles().particles();
    const vector torqueAxis(ibm_.dragDirection() ^ ibm_.liftDirection());
    forAll(selected_, j)
    {
        const label i = selected_[j];
        const scalar qA = ibm_.forceScale(i);
        const scalar d = ibm_.equivalentDiameter(i);
        const vector& F = ibm_.hydroForce(i);
        const vector& T = ibm_.hydroTorque(i);
        OFstream& os = files_[j];
        os  << time_.value()
            << ' ' << F.x() << ' ' << F.y() << ' ' << F.z()
            << ' ' << T.x() << ' ' << T.y() << ' ' << T.z()
            << ' ' << (F & ibm_.dragDirection())/qA
            << ' ' << (F & ibm_.liftDirection())/qA
            << ' ' << (T & torqueAxis)/(qA*d/2);
        for (const Eigen::Vector3d* v : {&ps.position[i], &ps.velocity[i], &ps.omega[i]})
        {
            os << ' ' << (*v)(0) << ' ' << (*v)(1) << ' ' << (*v)(2);
        }
        os << endl;
        if (!os.good())
        {
            FatalErrorInFunction
                << "cannot write " << os.name() << exit(FatalError);
        }
    }
    return true;
}


// ************************************************************************* //
