/*---------------------------------------------------------------------------*\
  superIbmFoam: particle-resolved DNS of superquadric particles
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later (as OpenFOAM).
\*---------------------------------------------------------------------------*/

#include "particleShapes.H"
#include "immersedBoundary.H"
#include "particleInput.H"
#include "functionObjectKeywords.H"
#include "addToRunTimeSelectionTable.H"
#include "Time.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(particleShapes, 0);
    addToRunTimeSelectionTable(functionObject, particleShapes, dictionary);
}
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::functionObjects::particleShapes::writeFrame()
{
    writtenTimeIndex_ = time_.timeIndex();
    if (!Pstream::master())
    {
        return;
    }
    const fileName dir(time_.globalPath()/"VTK");
    const word file("particles_" + time_.timeName() + ".vtp");
    vtk_->write(ibm_.particles(), dir/file);
    series_->add(time_.value(), file);
    series_->write();
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::functionObjects::particleShapes::particleShapes
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    fvMeshFunctionObject(name, runTime, dict),
    ibm_(immersedBoundary::lookup(mesh_, dict)),
    vtk_(),
    series_(),
    writtenTimeIndex_(-1)
{
    particleInput::checkKeywords(dict, functionObjectKeywords({"segments"}));
    const label segments = dict.getOrDefault<label>("segments", 16);
    if (segments < 4)
    {
        FatalIOErrorInFunction(dict)
            << name << ": segments " << segments << " must be >= 4"
            << exit(FatalIOError);
    }
    if (Pstream::master())
    {
        const fileName dir(time_.globalPath()/"VTK");
        mkDir(dir);
        vtk_.reset(new superDEM::VtkWriter(segments));
        series_.reset(new superDEM::VtkSeries(dir/"particles.vtp.series"));
        series_->read(time_.value());
    }
    writeFrame();
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::functionObjects::particleShapes::execute()
{
    return true;
}


bool Foam::functionObjects::particleShapes::write()
{
    if (time_.writeTime() && writtenTimeIndex_ != time_.timeIndex())
    {
        writeFrame();
    }
    return true;
}


// ************************************************************************* //
