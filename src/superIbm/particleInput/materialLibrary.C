/*---------------------------------------------------------------------------*\
  superIbmFoam: particle-resolved DNS of superquadric particles
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later (as OpenFOAM).
\*---------------------------------------------------------------------------*/

#include "materialLibrary.H"
#include "particleEntries.H"
#include "particleInput.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::materialLibrary::materialLibrary
(
    const dictionary& dict,
    superDEM::ParticleSystem& ps
)
:
    ps_(ps)
{
    const dictionary& matDicts = dict.subDict("materials");
    for (const entry& e : matDicts)
    {
        const dictionary& m =
            particleEntries::sectionEntry(matDicts, "materials", e);
        particleInput::checkKeywords(m, {"density", "youngsModulus", "poissonsRatio"});
        const superDEM::Material mat
        (
            m.get<scalar>("density"),
            m.getOrDefault<scalar>("youngsModulus", 1e7),
            m.getOrDefault<scalar>("poissonsRatio", 0.3)
        );
        if (!(mat.density > 0) || !(mat.youngsModulus > 0)
         || !(mat.poissonRatio > -1 && mat.poissonRatio < 0.5))
        {
            FatalIOErrorInFunction(m)
                << "material " << e.keyword() << ": density and youngsModulus"
                << " must be positive, poissonsRatio in (-1, 0.5)"
                << exit(FatalIOError);
        }
        data_.insert(e.keyword(), mat);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::label Foam::materialLibrary::index
(
    const dictionary& dict,
    const word& name,
    const scalar density
)
{
    if (!data_.found(name))
    {
        FatalIOErrorInFunction(dict)
            << "material '" << name << "' of " << dict.name()
            << " is not in materials " << data_.sortedToc()
            << exit(FatalIOError);
    }
    superDEM::Material mat(data_[name]);
    word key(name);
    if (density > 0)
    {
        mat.density = density;
        key = name + "@" + Foam::name(density);
    }
    if (!index_.found(key))
    {
        index_.insert(key, ps_.materials().addMaterial(mat));
        baseName_.append(name);
    }
    return index_[key];
}


// ************************************************************************* //
