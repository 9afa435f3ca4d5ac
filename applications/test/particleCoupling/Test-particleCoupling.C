/*---------------------------------------------------------------------------*\
  superIbmFoam: particle-resolved DNS of superquadric particles
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later (as OpenFOAM).

Application
    Test-particleCoupling

Description
    The particles' side of the coupling (particleCoupling) on its own,
    without the solver: the particles of constant/particleProperties are
    mapped for their covered cells, then advanced over -steps fluid steps of
    -deltaT with the same fluid load on every particle, -force and -torque,
    less -resistance times the particle's velocity of the step before (the
    explicit damping of a load that resists the motion).
    Prints, as "key [index] value..." lines for tests/test_coupling.py:

    - demTimeStep, maxDeltaT, smallestCell <i>: the DEM sub-step at the
      start, the fluid step the moving particles allow and the smallest
      cell each covers;
    - subSteps <k>, maxDeltaT <k>: DEM sub-steps of fluid step k and the
      fluid step the particles allow after it;
    - velocity <i> <k> (u), omega <i> <k> (w): each particle after step k.

    Usage: Test-particleCoupling [-case dir] -deltaT dt [-steps 3]
               [-force (0 0 0)] [-torque (0 0 0)] [-resistance 0]

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "particleInput.H"
#include "particleCellMap.H"
#include "particleCoverage.H"
#include "particleCoupling.H"
#include "eigenConversion.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addOption("deltaT", "scalar", "fluid time step [s]");
    argList::addOption("steps", "label", "fluid steps (default 3)");
    argList::addOption("force", "vector", "fluid force on every particle [N]");
    argList::addOption("torque", "vector", "fluid torque on every particle [N m]");
    argList::addOption("resistance", "scalar", "load per velocity [N s/m]");
    #include "setRootCase.H"
    #include "createTime.H"
    #include "createMesh.H"
    Sout.precision(15);

    const scalar deltaT = args.get<scalar>("deltaT");
    const label steps = args.getOrDefault<label>("steps", 3);
    const vector force(args.getOrDefault<vector>("force", Zero));
    const vector torque(args.getOrDefault<vector>("torque", Zero));
    const scalar resistance = args.getOrDefault<scalar>("resistance", 0);

    #include "createParticles.H"
    const superDEM::ParticleState& ps = dem.system().particles();

    particleCoupling coupling(props, mesh, names, dem, input, rhoFluid);

    Info<< "demTimeStep " << coupling.demTimeStep() << nl
        << "maxDeltaT " << coupling.maxDeltaT(coverage) << nl;
    for (label i = 0; i < n; ++i)
    {
        scalar h = GREAT;
        for (const label c : coverage.cells(i))
        {
            h = min(h, Foam::cbrt(mesh.V()[c]));
        }
        Info<< "smallestCell " << i << " " << returnReduce(h, minOp<scalar>())
            << nl;
    }

    List<vector> hydroForce(n, force);
    const List<vector> hydroTorque(n, torque);
    for (label k = 1; k <= steps; ++k)
    {
        for (label i = 0; i < n; ++i)
        {
            hydroForce[i] = force - resistance*toFoam(ps.velocity[i]);
        }
        coupling.move(deltaT, hydroForce, hydroTorque, nullptr);
        Info<< "subSteps " << k << " " << coupling.subSteps() << nl
            << "maxDeltaT " << k << " " << coupling.maxDeltaT(coverage) << nl;
        for (label i = 0; i < n; ++i)
        {
            Info<< "velocity " << i << " " << k << " "
                << toFoam(ps.velocity[i]) << nl
                << "omega " << i << " " << k << " " << toFoam(ps.omega[i])
                << nl;
        }
    }

    Info<< "End" << endl;
    return 0;
}


// ************************************************************************* //
