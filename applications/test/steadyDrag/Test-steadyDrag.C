/*---------------------------------------------------------------------------*\
  superIbmFoam: particle-resolved DNS of superquadric particles
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later (as OpenFOAM).

Application
    Test-steadyDrag

Description
    The estimate of the steadyDrag run-time condition on its own: reads a
    window and samples "t C_D" from standard input (one pair per line, the
    window first) and prints "range remaining" of the last sample, as
    steadyDrag judges it (GREAT until three windows hold samples). For
    tests/test_steady_drag.py, which checks it against the closed form of a
    geometric decay and against python/superibm/steady.py.

    Usage: Test-steadyDrag < samples

\*---------------------------------------------------------------------------*/

#include "steadyDrag.H"
#include "IOstreams.H"
#include "DynamicList.H"

#include <iostream>

using namespace Foam;
using namespace Foam::functionObjects::runTimeControls;

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main()
{
    double window = 0;
    if (!(std::cin >> window) || !(window > 0))
    {
        std::cerr << "Test-steadyDrag: expected a positive window first\n";
        return 1;
    }
    DynamicList<scalar> time, cd;
    double t, c;
    while (std::cin >> t >> c)
    {
        time.append(t);
        cd.append(c);
    }
    if (time.empty())
    {
        std::cerr << "Test-steadyDrag: no samples\n";
        return 1;
    }
    const steadyDrag::estimate e =
        steadyDrag::estimateSteady(time, cd, time.last(), window);
    std::cout.precision(17);
    std::cout << e.range << ' ' << e.remaining << '\n';
    return 0;
}


// ************************************************************************* //
