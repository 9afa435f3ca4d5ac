/*---------------------------------------------------------------------------*\
  superIbmFoam: particle-resolved DNS of superquadric particles
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later (as OpenFOAM).

Class
    Foam::materialLibrary

Description
    The materials section of the particle description by name, and the DEM
    material index of each (name, density) used: a particle's density entry
    overrides its material's density, which makes a DEM material of its own.

SourceFiles
    materialLibrary.C

\*---------------------------------------------------------------------------*/

#ifndef materialLibrary_H
#define materialLibrary_H

#include "dictionary.H"
#include "HashTable.H"
#include "DynamicList.H"
#include "wordList.H"

#include "superDEM/ParticleSystem.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                       Class materialLibrary Declaration
\*---------------------------------------------------------------------------*/

class materialLibrary
{
    // Private Data

        superDEM::ParticleSystem& ps_;
        HashTable<superDEM::Material> data_;
        HashTable<label> index_;
        DynamicList<word> baseName_;


public:

    // Constructors

        //- The materials sub-dictionary of dict, for the DEM materials of ps
        materialLibrary(const dictionary& dict, superDEM::ParticleSystem& ps);


    // Member Functions

        //- DEM material index of material name (density > 0 overrides)
        label index(const dictionary& dict, const word& name, const scalar density);

        //- Name in the dictionary of DEM material i
        const word& baseName(const label i) const
        {
            return baseName_[i];
        }

        bool found(const word& name) const
        {
            return data_.found(name);
        }

        wordList names() const
        {
            return data_.sortedToc();
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

#endif

// ************************************************************************* //
