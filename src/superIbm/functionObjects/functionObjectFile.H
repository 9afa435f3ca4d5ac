/*---------------------------------------------------------------------------*\
  superIbmFoam: particle-resolved DNS of superquadric particles
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later (as OpenFOAM).

Description
    The output file of a particle function object,
    postProcessing/<functionObject>/<time>/<file>, opened on the master at
    the precision the readers of these series expect. A file that cannot be
    opened stops the run (with the caller's hint on what to change), so a
    series is never lost without a word.

\*---------------------------------------------------------------------------*/

#ifndef functionObjectFile_H
#define functionObjectFile_H

#include "functionObject.H"
#include "OFstream.H"
#include "OSspecific.H"
#include "Time.H"
#include "autoPtr.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{

//- Open postProcessing/<name>/<current time>/<file> (call on the master)
inline autoPtr<OFstream> openFunctionObjectFile
(
    const Time& time,
    const word& name,
    const fileName& file,
    const string& hint = string()
)
{
    const fileName dir
    (
        time.globalPath()/functionObject::outputPrefix/name/time.timeName()
    );
    mkDir(dir);
    autoPtr<OFstream> os(new OFstream(dir/file));
    if (!os->good())
    {
        FatalErrorInFunction
            << "cannot open " << os->name() << hint.c_str()
            << exit(FatalError);
    }
    os->precision(10);
    return os;
}

} // End namespace functionObjects
} // End namespace Foam

#endif

// ************************************************************************* //
