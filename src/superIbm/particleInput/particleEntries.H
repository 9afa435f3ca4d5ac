/*---------------------------------------------------------------------------*\
  superIbmFoam: particle-resolved DNS of superquadric particles
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later (as OpenFOAM).

Namespace
    Foam::particleEntries

Description
    Readers and checks of single entries of the particle description
    (constant/particleProperties) and of the restart state: motion,
    orientation, shape, density override, finite numbers, the sections whose
    every entry is a sub-dictionary, and the dictionary file with its
    FoamFile header. Each stops with a FatalIOError naming the entry.

SourceFiles
    particleEntries.C

\*---------------------------------------------------------------------------*/

#ifndef particleEntries_H
#define particleEntries_H

#include "dictionary.H"
#include "IOobject.H"
#include "fileName.H"
#include "vector.H"

#include "superDEM/ParticleSystem.H"
#include "superDEM/Superquadric.H"

#include <cmath>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace particleEntries
{

//- motion: fixed, prescribed or free
superDEM::MotionMode readMotion(const dictionary& dict);

//- Orientation of a particle (quaternion, or orientation { axis; angle; });
//  'random' (allowRandom only) sets isRandom
Eigen::Quaterniond readOrientation
(
    const dictionary& dict,
    const bool allowRandom,
    bool& isRandom
);

//- shape sphere (diameter) or superquadric (halfLengths, epsilon1,
//  epsilon2), half-lengths within [particleInput::minSize, maxSize]
superDEM::Superquadric readShape(const dictionary& dict);

//- Density override of a particle entry (0: none)
scalar readDensity(const dictionary& p);

//- Stop unless every component of v is finite
void checkVector(const dictionary& d, const word& key, const vector& v);

//- Entry e of the section `section` of the description as a dictionary:
//  every entry of materials, walls, particles, insertion and interactions
//  is one
const dictionary& sectionEntry
(
    const dictionary& sectionDict,
    const word& section,
    const entry& e
);

//- The dictionary file of io as the reader finds it (empty: absent); a file
//  that exists without a valid FoamFile header of class dictionary is a
//  FatalIOError
fileName checkedDictionaryFile(const IOobject& io);

//- Stop unless every component of every element of l is finite
template<class ListType>
void checkFinite(const dictionary& dict, const word& key, const ListType& l)
{
    forAll(l, i)
    {
        for (const scalar x : l[i])
        {
            if (!std::isfinite(x))
            {
                FatalIOErrorInFunction(dict)
                    << key << " entry " << i << " in " << dict.name()
                    << " is not finite: " << l[i] << exit(FatalIOError);
            }
        }
    }
}

} // End namespace particleEntries
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif


// ************************************************************************* //
