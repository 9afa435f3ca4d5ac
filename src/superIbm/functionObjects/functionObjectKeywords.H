/*---------------------------------------------------------------------------*\
  superIbmFoam: particle-resolved DNS of superquadric particles
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later (as OpenFOAM).

Description
    The entries every function object dictionary may hold (read by
    OpenFOAM's functionObject and timeControl) next to a function object's
    own, for particleInput::checkKeywords: a misspelt entry of the particle
    function objects stops the run instead of being ignored.

\*---------------------------------------------------------------------------*/

#ifndef functionObjectKeywords_H
#define functionObjectKeywords_H

#include "wordList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{

//- The common function object entries and the given own ones
inline wordList functionObjectKeywords(std::initializer_list<word> own)
{
    wordList keys
    ({
        "type", "libs", "region", "enabled", "log", "executeControl",
        "executeInterval", "writeControl", "writeInterval", "timeStart",
        "timeEnd"
    });
    for (const word& w : own)
    {
        keys.append(w);
    }
    return keys;
}

} // End namespace functionObjects
} // End namespace Foam

#endif

// ************************************************************************* //
