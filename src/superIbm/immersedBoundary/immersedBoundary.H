/*---------------------------------------------------------------------------*\
  superIbmFoam: particle-resolved DNS of superquadric particles
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later (as OpenFOAM).

Class
    Foam::immersedBoundary

Description
    The one place that knows both the fvMesh and the particles: the
    volume-fraction direct-forcing immersed boundary of Wang et al. (2025)
    in pimpleFoam's PIMPLE algorithm, coupled to libsuperDEM.

    The parts: particleCellMap finds a particle's covered cells and
    fractions, particleCoverage keeps them for every particle (and the
    shares of cells two bodies cover), ibmForcing (run-time selected by
    forcing { method; }: fractionForcing, surfaceForcing) adds the implicit
    source that drives the fluid towards the rigid-body velocity U_p and
    computes the loads. This class couples them to libsuperDEM: the force
    and torque on particle p (eq. 2.1, 2.6) are

        F_p = -rho_f sum_c f_p,c V_c + rho_f d/dt sum_c eps_p U V_c
        T_p = -rho_f sum_c (x_c - X_p) x f_p,c V_c + (same inner term)

    with f = kappa (U_p - U) the kinematic forcing on the fluid; the inner
    terms (Uhlmann 2005; Kempe & Froehlich 2012) account for the fluid
    carried inside a moving body and keep density ratios near one stable.

    Motion modes: fixed (eps computed once, no DEM), prescribed (given
    velocity and angular velocity), free (libsuperDEM: fluid load, gravity
    and buoyancy, contacts). Particles are replicated on every processor;
    each processor maps them onto its own cells and the loads are summed.

    Cells shared by two bodies (a contact, a gap narrower than a cell)
    are covered at most once and their load is split between the bodies
    (particleCoverage, ibmForcing::loads).

    Output: the field ibmVolumeFraction (the covered
    fraction, at most 1) with the fields, the particle state of all
    particles in <time>/uniform/particleState (exact restarts; one file per
    written time; written by writeObject: the class is a registered object
    of the mesh, written with the fields at every write time, also when a
    runTimeControl ends the run, and found through lookup by the function
    objects particleLoads, particleShapes and bedSeries and the run-time
    conditions steadyDrag and particlesAtRest), and with free particles
    bedMonitor stops the run if a particle is lost, leaves the mesh, turns
    NaN or overlaps too much. Time series of single particles' loads are
    the function object particleLoads. The particles' side of the coupling
    (virtual mass, DEM sub-steps, the step limits) is particleCoupling: a
    fluid step that needs more than maxSubSteps DEM sub-steps (a runaway
    speed, a tiny or very stiff particle), or a DEM step that is not a
    positive number, stops the run naming the particle that sets the DEM
    step, before the step is taken; so does a speed at
    which a dry head-on Hertz impact would overlap by more than bedMonitor's
    maxOverlap (the particles too soft for it: raise youngsModulus).
    Every 100 steps (and at every write) the log shows the wall-clock split
    of the steps: the fluid solve with the function objects, mapping
    (covered fractions), forcing, loads, DEM sub-steps and the particles'
    output.

Usage
    constant/particleProperties (gravity, materials, interactions, walls,
    particles and insertion are read by particleInput, see particleInput.H;
    superDEMFoam reads the same file):
    \verbatim
    rhoFluid        1.2;            // [kg/m3] kinematic p -> forces, buoyancy
    gravity         (0 0 0);        // [m/s2] (optional)
    virtualMass     2;              // C_v of the free-particle update
                                    // (optional; see particleCoupling)
    virtualInertia  4;              // C_i, the same for rotation (optional);
                                    // a free non-sphere lighter than 1.5 rho_f
                                    // needs virtualMass 4, virtualInertia 8
                                    // (else a FatalIOError)
    maxParticleCo   0.5;            // cells a particle surface may move per
                                    // step, with adjustTimeStep (optional);
                                    // a moving body's drag error falls with
                                    // it (validation/README.md, "A moving
                                    // sphere against a fixed one")
    maxSubSteps     1000;           // DEM sub-steps per fluid step; a fixed
                                    // deltaT that needs more stops the run
                                    // (optional)
    impactSpeed     0.1;            // [m/s] the DEM sub-step resolves contacts
                                    // at the fastest particle's speed, at
                                    // least this (optional)
    maxResponseCo   1;              // fluid step over a free particle's
                                    // measured response time to a load that
                                    // resists its motion, in (0, 2), with
                                    // adjustTimeStep (optional)
    lubrication                     // (optional) normal lubrication of the
    {                               // gaps between free spheres and between a
        cutoff      1;              // sphere and a DEM wall below cutoff cells
        minimumGap  1e-3;           // (of the smallest cell), held at the value
    }                               // of minimumGap R* below it (Lubrication.H)
    bedMonitor      { writeInterval 1; maxOverlap 0.25; }  // (optional)

    coefficients                    // for C_D, C_L, C_T (optional)
    {
        Uref            1;          // reference speed [m/s]
        dragDirection   (1 0 0);
        liftDirection   (0 1 0);    // C_T about dragDirection^liftDirection
    }

    volumeFraction                  // (optional)
    {
        maxDepth        2;          // see particleCellMap
        refineBand      1;
        levelSet        radial;     // radial | harmonic (see particleCellMap)
        remapTolerance  0;          // map a moving particle again only once
                                    // a surface point may have moved by more
                                    // than this fraction of the smallest cell
                                    // (0: every step)
    }
    forcing                         // (optional)
    {
        method          fraction;   // fraction | surface (ibmForcing)
        sharpFlux       no;         // method surface: inside cells' faces are walls
        scale           viscous;    // viscous | matrix (fraction: the rate)
        penaltyNumber   28;         // beta of the viscous rate
    }
    maxFractionGap  1e-6;           // fully covered: eps = 1 - gap (optional)

    materials
    {
        solid
        {
            density         1000;   // [kg/m3]
            youngsModulus   1e7;    // [Pa]
            poissonsRatio   0.3;
        }
    }

    particles
    {
        sphere
        {
            shape           sphere;     // sphere | superquadric
            diameter        0.1;        // sphere
            // halfLengths  (a b c); epsilon1 1; epsilon2 1;  // superquadric
            material        solid;
            density         1000;       // (optional) overrides material
            position        (0 0 0);
            orientation     { axis (0 0 1); angle 0; }  // [deg] (optional)
            // quaternion   (1 0 0 0);  // w x y z, alternative to the above
            velocity        (0 0 0);    // (optional)
            angularVelocity (0 0 0);    // [rad/s] (optional)
            motion          fixed;      // fixed | prescribed | free
        }
    }
    \endverbatim

SourceFiles
    immersedBoundary.C          (mapping, inner momenta, the step)
    immersedBoundaryCoupling.C  (DEM sub-steps, particle update, step limit)
    immersedBoundaryIO.C        (dictionary, restart state, outputs)

\*---------------------------------------------------------------------------*/

#ifndef immersedBoundary_H
#define immersedBoundary_H

#include "fvMesh.H"
#include "volFields.H"
#include "fvMatrices.H"
#include "IOdictionary.H"
#include "OFstream.H"
#include "PtrList.H"
#include "regIOobject.H"

#include "particleCellMap.H"
#include "particleCoverage.H"
#include "ibmForcing.H"
#include "particleInput.H"
#include "particleCoupling.H"
#include "bedMonitor.H"
#include "clockTime.H"
#include "superDEM/DemSolver.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                       Class immersedBoundary Declaration
\*---------------------------------------------------------------------------*/

class immersedBoundary
:
    public regIOobject
{
    // Private data

        //- The mesh
        const fvMesh& mesh_;

        //- constant/particleProperties (absent: no particles, pimpleFoam)
        autoPtr<IOdictionary> dict_;

        //- Fluid density [kg/m3]
        scalar rhoFluid_;

        //- Gravity [m/s2]
        vector gravity_;

        //- Reference speed and directions for the coefficients
        scalar Uref_;
        vector dragDir_;
        vector liftDir_;

        //- The particle description shared with superDEMFoam
        autoPtr<particleInput> input_;

        //- Particle names, in particle order
        wordList names_;

        //- The DEM with the particles (replicated on every processor)
        superDEM::DemSolver dem_;

        //- Maps particles onto cells
        autoPtr<particleCellMap> cellMap_;

        //- The covered cells of each particle
        autoPtr<particleCoverage> coverage_;

        //- The forcing (forcing { method; }, run-time selected)
        autoPtr<ibmForcing> forcing_;

        //- A moving particle is mapped again once a surface point may have
        //  moved farther than this since its last mapping [m] (0: every
        //  step); volumeFraction { remapTolerance; } times the smallest cell
        scalar remapDistance_;

        //- Position and orientation of each particle at its last mapping
        //  (in the restart state: a restart maps where the run had mapped)
        superDEM::Vector3dList mappedPosition_;
        superDEM::QuaternionList mappedOrientation_;

        //- The mapped poses came from the restart state
        bool restoredMapping_;

        //- Fully covered cells use eps = 1 - maxFractionGap_ (ibmForcing)
        scalar maxFractionGap_;

        //- Hydrodynamic force and torque on each particle [N], [N m]
        List<vector> hydroForce_;
        List<vector> hydroTorque_;

        //- Fluid momentum and angular momentum inside each particle
        //  (per unit density) at the end of the last step
        List<vector> innerMomentum_;
        List<vector> innerAngularMomentum_;
        bool innerMomentumValid_;

        //- The particles' side of the coupling: sub-steps, virtual mass,
        //  the step limit
        autoPtr<particleCoupling> coupling_;

        //- Invariant checks (free particles only)
        autoPtr<bedMonitor> bed_;

        //- Wall-clock seconds of the coupling's parts since the last cost
        //  report: mapping, forcing, loads, DEM, output
        enum costPart { mapping, forcing, loads, dem, output, nCostParts };
        mutable FixedList<scalar, nCostParts> cost_;

        //- Steps since the last cost report and its elapsed wall clock
        label costSteps_;
        scalar lastCostReport_;

        //- Wall clock at the end of the last update
        mutable clockTime clock_;

        //- Time index of the last written state (a run ended by a
        //  runTimeControl writes its last step twice)
        mutable label writtenTimeIndex_;

        //- Jumps of the iteration so far (noteIterationJump)
        label iterationJumps_;


    // Private Member Functions

        //- Read the dictionary and create the particles
        void readParticles();

        //- Overwrite the particle state from <startTime>/uniform/particleState
        void readState();

        //- Write the particle state into <time>/uniform/particleState
        void writeState() const;

        //- Map every particle (or only the moving ones that moved farther
        //  than remapDistance_) onto the mesh
        void mapParticles(const bool movingOnly);

        //- Largest displacement of a surface point of particle i since its
        //  last mapping (bound: centre shift plus angle times radius) [m]
        scalar movedSinceMapping(const label i) const;

        //- Sum of eps*u*V and of eps*(x-X)^u*V for particle i
        void innerMomenta(const volVectorField& U, List<vector>& P, List<vector>& L) const;

        //- The lubrication entry: the DEM's lubrication of sphere gaps
        //  below the cut-off
        void readLubrication();

        //- The stops of runTimeControl (steadyDrag, particlesAtRest) are
        //  not entries of particleProperties: FatalIOError naming their
        //  place if one is there
        void checkMovedEntries() const;

        //- Size the per-particle lists for the particles read
        void sizeParticleLists();

        //- The covered cells and the forcing of forcing { method; }
        void createForcing();

        //- Log what the scene needs (counts, covered volume, DEM step);
        //  a DEM step the fluid step cannot carry stops the run here
        void reportScene() const;

        //- Add the wall-clock time since the last call to cost_[part]
        void addCost(const costPart part) const;

        //- Print the cost split of the last steps every 100 steps
        void reportCost();

        //- Progress in the log: the first few particles' loads
        void logLoads() const;

        //- Disallow copies
        immersedBoundary(const immersedBoundary&) = delete;
        void operator=(const immersedBoundary&) = delete;


public:

    //- Runtime type information
    TypeName("immersedBoundary");


    // Static Member Functions

        //- The immersed boundary with particles registered in obr (for the
        //  function objects and run-time conditions that use it); a
        //  FatalIOError on dict if there is none
        static const immersedBoundary& lookup
        (
            const objectRegistry& obr,
            const dictionary& dict
        );


    // Constructors

        //- Construct from the velocity field's mesh; reads
        //  constant/particleProperties if present
        explicit immersedBoundary(const volVectorField& U);


    // Member Functions

        //- True if there are particles
        bool active() const
        {
            return names_.size() > 0;
        }

        //- True if the forcing constrains the pressure equation's fluxes
        //  (forcing { method surface; sharpFlux yes; })
        bool constrainsFlux() const
        {
            return forcing_.valid() && forcing_->constrainsFlux();
        }

        //- The forcing's constraint of the predicted flux and face
        //  coefficient of the pressure equation (ibmForcing::constrainFlux)
        void constrainFlux
        (
            surfaceScalarField& phiHbyA,
            surfaceScalarField& rAUf,
            const volScalarField& rAU
        ) const;

        //- Largest fluid time step the moving particles allow (GREAT if
        //  none): particle Courant number and DEM sub-step count
        scalar maxDeltaT() const;

        //- Add the forcing to the momentum equation (after relax())
        void addForcing(fvVectorMatrix& UEqn);

        //- End of a fluid step: loads on the particles, particle motion,
        //  re-mapping, time series
        void update(const volVectorField& U);

        //- The iteration jumped (iterationExtrapolation): steadyDrag then
        //  judges whether the samples before the jump still count
        void noteIterationJump()
        {
            ++iterationJumps_;
        }

        //- Jumps of the iteration so far
        label iterationJumps() const
        {
            return iterationJumps_;
        }

        //- Number of particles
        label nParticles() const
        {
            return names_.size();
        }

        //- True when any particle moves (eps recomputed every step)
        bool anyMoving() const
        {
            return coupling_.valid() && coupling_->anyMoving();
        }

        //- True when any particle is free (DEM called)
        bool anyFree() const
        {
            return coupling_.valid() && coupling_->anyFree();
        }

        //- The DEM with the particles
        const superDEM::DemSolver& demSolver() const
        {
            return dem_;
        }

        //- Fluid density [kg/m3]
        scalar rhoFluid() const
        {
            return rhoFluid_;
        }

        //- Reference speed of the coefficients [m/s]
        scalar Uref() const
        {
            return Uref_;
        }

        //- Particle names, in particle order
        const wordList& names() const
        {
            return names_;
        }

        //- Unit vectors of the drag and lift coefficients
        const vector& dragDirection() const
        {
            return dragDir_;
        }
        const vector& liftDirection() const
        {
            return liftDir_;
        }

        //- Volume-equivalent diameter of particle i
        scalar equivalentDiameter(const label i) const;

        //- rho_f Uref^2/2 times the projected area pi d^2/4 of particle i:
        //  the force that makes a coefficient (eq. 2.18-2.20)
        scalar forceScale(const label i) const;

        //- Drag coefficient of particle i in the last step
        scalar dragCoefficient(const label i) const;

        //- The particles
        const superDEM::ParticleSystem& particles() const
        {
            return dem_.system();
        }

        //- Hydrodynamic force on particle i of the last step [N]
        const vector& hydroForce(const label i) const
        {
            return hydroForce_[i];
        }

        //- Hydrodynamic torque on particle i of the last step [N m]
        const vector& hydroTorque(const label i) const
        {
            return hydroTorque_[i];
        }


    // Writing

        //- At a write time: the restart state of the particles (once per
        //  time)
        virtual bool writeObject
        (
            IOstream::streamFormat fmt,
            IOstream::versionNumber ver,
            IOstream::compressionType cmp,
            const bool valid
        ) const;

        //- Not written as one stream (see writeObject)
        virtual bool writeData(Ostream&) const
        {
            return true;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

#endif

// ************************************************************************* //
