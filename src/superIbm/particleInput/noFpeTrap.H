/*---------------------------------------------------------------------------*\
  superIbmFoam: particle-resolved DNS of superquadric particles
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later (as OpenFOAM).

Class
    Foam::noFpeTrap

Description
    No floating-point trap while in scope: with FOAM_SIGFPE a number beyond
    the double range traps (in the reader, in the DEM time scales) instead
    of being an error that names the entry or the particle.

\*---------------------------------------------------------------------------*/

#ifndef noFpeTrap_H
#define noFpeTrap_H

#include "sigFpe.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                          Class noFpeTrap Declaration
\*---------------------------------------------------------------------------*/

class noFpeTrap
{
    const bool active_;

public:

    noFpeTrap()
    :
        active_(sigFpe::active())
    {
        sigFpe::unset();
    }

    ~noFpeTrap()
    {
        if (active_)
        {
            sigFpe::set();
        }
    }
};

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif


// ************************************************************************* //
