/*---------------------------------------------------------------------------*\
  superIbmFoam: particle-resolved DNS of superquadric particles
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later (as OpenFOAM).
\*---------------------------------------------------------------------------*/

#include "ibmForcing.H"
#include "particleInput.H"

// * * * * * * * * * * * * * * * * Selectors * * * * * * * * * * * * * * * * //

Foam::autoPtr<Foam::ibmForcing> Foam::ibmForcing::New
(
    const dictionary& dict,
    const fvMesh& mesh,
    const wordList& names,
    const superDEM::DemSolver& dem,
    const particleCoverage& coverage,
    const scalar maxFractionGap
)
{
    const dictionary fd(dict.subOrEmptyDict("forcing"));
    particleInput::checkKeywords
    (
        fd, {"method", "scale", "penaltyNumber", "sharpFlux"}
    );
    const word method(fd.getOrDefault<word>("method", "fraction"));
    if (method == "wall")
    {
        // The forcing of the cells at the body surface was called wall,
        // the word the DEM and the mesh use for their walls
        FatalIOErrorInFunction(fd)
            << "forcing: method 'wall' is now called surface (the cells at"
            << " the body surface): write method surface;"
            << exit(FatalIOError);
    }

    auto cstrIter = dictionaryConstructorTablePtr_->cfind(method);
    if (!cstrIter.found())
    {
        const wordList methods(dictionaryConstructorTablePtr_->sortedToc());
        FatalIOErrorInFunction(fd)
            << "forcing: method '" << method << "': expected "
            << methods[0];
        for (label k = 1; k < methods.size(); ++k)
        {
            FatalIOError<< (k + 1 < methods.size() ? ", " : " or ")
                << methods[k];
        }
        FatalIOError<< exit(FatalIOError);
    }
    return cstrIter()(fd, mesh, names, dem, coverage, maxFractionGap);
}


// ************************************************************************* //
