/*---------------------------------------------------------------------------*\
  superIbmFoam: particle-resolved DNS of superquadric particles
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later (as OpenFOAM).

Application
    superDEMFoam

Group
    grpDiscreteMethodsSolvers

Description
    DEM-only driver of libsuperDEM: superquadric particles under gravity
    with Hertz-Mindlin contacts between each other and with plane walls, no
    fluid and no mesh. It reads the particle description superIbmFoam
    reads, constant/particleProperties (see particleInput.H; the fluid
    entries are accepted and ignored), so a bed packed here is the initial
    state of a coupled run.

    One time step of controlDict is one DEM step; deltaT may be a number or
    'auto' (DemSolver::recommendedTimeStep at impactSpeed). Every written
    time holds uniform/particleState (exact restart: startFrom latestTime;
    a start time other than 0 needs that state, see particleInput.H) and
    VTK/particles_<time>.vtp with VTK/particles.vtp.series for ParaView
    (a run writes the frames from its start time on again, so a restart
    lists each time once). The log has a progress line every
    progressInterval steps.

    A run that cannot be trusted stops with a FOAM FATAL ERROR before its
    next write: deltaT or writeInterval not positive, deltaT more than 10
    times the recommended step, a particle too small or stiff for the
    contact time scales in double precision (a recommended step that is
    not a positive number), a particle that would move more than half
    its smallest half-length in one step, and an overlap with a wall or
    another particle beyond maxOverlap of the smaller smallest
    half-length (a contact the step no longer resolves: the particle
    tunnels); the message names the particle.

Usage
    system/controlDict, besides the usual entries:
    \verbatim
    deltaT              auto;   // or the DEM step [s]
    impactSpeed         2;      // [m/s] speed for deltaT auto (default 1)
    progressInterval    2000;   // steps between log lines (default 1000)
    settledKineticEnergy 1e-6;  // [J/kg] stop (and write) once the kinetic
    settledAfter        0.2;    // energy per mass is below, after this time
                                // (checked every 50 steps)
    vtkSegments         16;     // surface resolution, 0: no VTK (default 16)
    maxOverlap          0.5;    // largest overlap / smallest half-length
                                // (default 0.5; the Hertz peak of the
                                // tutorials' beads at 3 m/s is 0.13, a
                                // flat body hitting at 10 m/s may reach
                                // 0.6 and needs a larger value)
    demThreads          2;      // DemSolver threads, >= 1 (default:
                                // OMP_NUM_THREADS if set, else 1)
    \endverbatim
    The end of the log gives particle-steps per CPU second and per
    wall-clock second (with threads, CPU time adds up over the threads),
    the kinetic energy and a digest of the final positions and
    orientations to 15 digits (equal digests, equal results).

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "Time.H"
#include "IFstream.H"
#include "OSspecific.H"
#include "OStringStream.H"
#include "sigFpe.H"

#include <chrono>
#include <cstdio>

#include "particleInput.H"
#include "eigenConversion.H"
#include "superDEM/DemSolver.H"
#include "superDEM/Insertion.H"
#include "superDEM/VtkWriter.H"

using namespace Foam;

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "DEM-only driver of libsuperDEM: superquadric particles, walls,"
        " gravity; reads constant/particleProperties"
    );
    argList::noParallel();

    #include "setRootCase.H"
    #include "createDemTime.H"
    #include "createParticles.H"

    const fileName vtkDir(runTime.path()/"VTK");
    superDEM::VtkWriter vtk(max(vtkSegments, label(4)));
    superDEM::VtkSeries series(vtkDir/"particles.vtp.series");
    if (vtkSegments > 0)
    {
        // The frames from the start time on are written again: a restart
        // from an earlier time lists each time once
        mkDir(vtkDir);
        series.read(runTime.value());
        const word file("particles_" + runTime.timeName() + ".vtp");
        vtk.write(dem.system(), vtkDir/file);
        series.add(runTime.value(), file);
        series.write();
    }

    const scalar dt = runTime.deltaTValue();
    const label firstIndex = runTime.timeIndex();
    const scalar cpu0 = runTime.elapsedCpuTime();
    dem.setThreads(demThreads);
    const std::chrono::steady_clock::time_point wall0 = std::chrono::steady_clock::now();

    Info<< "Starting time loop" << nl << endl;
    while (runTime.run())
    {
        #include "checkStep.H"
        ++runTime;
        dem.advance(dt, 1);
        #include "checkOverlap.H"

        // Kinetic energy (an O(N) sum) every 50 steps, for the settle test
        // and the progress line
        const label done = runTime.timeIndex() - firstIndex;
        const bool report = done % progressInterval == 0 || runTime.writeTime();
        const bool check = settledEnergy > 0 && runTime.value() >= settledAfter && done % 50 == 0;
        const scalar ekin = (report || check) ? dem.system().kineticEnergy() : 0;
        const bool settled = check && ekin <= settledEnergy*freeMass;
        if (settled)
        {
            runTime.writeAndEnd();
        }

        if (report || settled)
        {
            const superDEM::SolverStatistics& s = dem.statistics();
            Info<< "Time = " << runTime.timeName() << "  step " << runTime.timeIndex()
                << "  Ekin = " << ekin << " J (" << ekin/max(freeMass, VSMALL)
                << " J/kg)  maxOverlap = " << s.maxRelativeOverlap
                << "  contacts = " << label(s.particleContacts) << " + "
                << label(s.wallContacts) << " wall  ExecutionTime = "
                << runTime.elapsedCpuTime() << " s" << endl;
        }
        if (runTime.writeTime())
        {
            #include "writeParticles.H"
        }
        if (settled)
        {
            Info<< "superDEMFoam: settled at " << runTime.timeName()
                << " s (kinetic energy below " << settledEnergy << " J/kg)" << endl;
        }
    }

    const label nSteps = runTime.timeIndex() - firstIndex;
    const scalar cpu = runTime.elapsedCpuTime() - cpu0;
    Info<< nl << "superDEMFoam: " << nSteps << " steps of " << dt << " s, "
        << nParticles << " particles, " << cpu << " s CPU: "
        << (cpu > 0 ? scalar(nSteps)*nParticles/cpu : scalar(0))
        << " particle-steps/s" << nl;
    const scalar wall = std::chrono::duration<double>
    (
        std::chrono::steady_clock::now() - wall0
    ).count();
    Info<< "superDEMFoam: wall clock " << wall << " s, " << dem.threads()
        << " threads: " << (wall > 0 ? scalar(nSteps)*nParticles/wall : scalar(0))
        << " particle-steps/s (wall)" << nl;

    // A digest of the final state: equal digests, equal results (a change
    // meant to keep the bits is checked with it)
    const superDEM::ParticleState& ps = dem.system().particles();
    scalar digest = 0;
    for (std::size_t i = 0; i < ps.size(); ++i)
    {
        digest += ps.position[i].sum() + 1e-3*ps.orientation[i].coeffs().sum();
    }
    char line[160];
    std::snprintf
    (
        line, sizeof(line), "kinetic energy %.15e J, state digest %.15e",
        dem.system().kineticEnergy(), digest
    );
    Info<< "superDEMFoam: " << line << nl << "End" << nl << endl;

    return 0;
}


// ************************************************************************* //
