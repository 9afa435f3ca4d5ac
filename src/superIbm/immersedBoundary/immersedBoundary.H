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

    In each cell the forcing drives the fluid towards the particle's rigid
    body velocity U_p = u_p + omega_p x (x - X_p) (eq. 2.5) in proportion
    to the covered fraction eps (eq. 2.3-2.5), as an implicit source in the
    momentum matrix A U = H + b - grad p:

        (A + kappa) U = H + b - grad p + kappa U_p,
        kappa = r eps/(1 - eps)

    With r = A this is the paper's blend U = eps U_p + (1 - eps) u~ (u~ the
    unforced velocity) exactly, but A contains the time derivative 1/dt, so
    the converged steady field would depend on the time step: a partly
    covered cell acts as a porous layer of permeability nu/kappa and a
    smaller dt makes the body look larger (sphere at Re = 100: C_D 1.26,
    1.23, 1.18 at maxCo 0.4, 0.8, 3). The default rate is therefore the
    viscous one, r = beta nu/h^2 (h the cube root of the cell volume): the
    porous layer is then a fixed fraction of a cell thick at any dt and Re.
    beta = 28 puts the effective no-slip surface where the Stokes drag of
    cubic sphere arrays (Zick and Homsy 1982) is matched within 2.5 % at
    D/dx = 8 for phi = 0.027, 0.0626 and 0.216. `forcing { scale matrix; }`
    gives the paper's dt-based blend.

    The pressure equation sees the source through rAU = 1/(A + kappa) and
    HbyA, so the projection keeps U = U_p inside the body and no spurious
    flux crosses it. The kinematic forcing on the fluid is
    f = kappa (U_p - U) and the force and torque on particle p (eq. 2.1,
    2.6) are

        F_p = -rho_f sum_c f_p,c V_c + rho_f d/dt sum_c eps_p U V_c
        T_p = -rho_f sum_c (x_c - X_p) x f_p,c V_c + (same inner term)

    where the inner terms (Uhlmann 2005; Kempe & Froehlich 2012) account
    for the fluid carried inside a moving body and keep density ratios near
    one stable. Fully covered cells use eps = 1 - maxFractionGap, those
    with a face on a wall patch at most 1 - 0.05 (fractionGap).

    forcing { method wall; } replaces the fraction-weighted rate by one
    without a calibrated constant (particleCellMap::wallCells): cells whose
    centre lies inside the body hold U_p (the fully covered rate), and a
    cell outside next to them gets kappa = nu w_c, which makes the viscous
    stencil exact for a velocity that grows linearly with the distance d
    from the surface (d from Superquadric::surfaceDistance). The covered
    fractions still give ibmVolumeFraction and the inner terms. Stokes
    drag of the cubic array at phi = 0.0626: -1.54 % at D/dx = 8, -0.05 %
    at 16 (fraction method with beta = 28: -1.30 % at 8); sphere at D/dx
    = 8: Re = 10 (20/40/20 d) C_D 4.2814 against 4.2855, Re = 100 (5/15/5
    d) 1.1621 against 1.1661 (Clift-Grace-Weber 4.258, 1.087).

    sharpFlux yes (with method wall) also makes the body a wall for the
    pressure equation (constrainFlux, called from pEqn.H): the partly
    covered cells of the fraction method let fluid through the body (Stokes
    array: up to 0.11 U h^2 through the faces of cells whose centre is
    inside; with sharpFlux 2e-8). Sphere, Re = 100, D/dx = 8, 5/15/5 d:
    C_D 1.1225 (+3.3 %), with Gauss cubic convection 1.1059 (+1.7 %); in
    20/40/20 d 1.0903 (+0.3 %). Zick-Homsy: -1.48 % at D/dx 8, -0.16 % at
    16. Tested for fixed and prescribed bodies; free bodies use it as they
    are (a cell whose centre leaves the body starts from U_p).

    Motion modes: fixed (eps computed once, no DEM), prescribed (given
    velocity and angular velocity), free (libsuperDEM: fluid load, gravity
    and buoyancy, contacts). Particles are replicated on every processor;
    each processor maps them onto its own cells and the loads are summed.

    Cells shared by two bodies (a contact, a gap narrower than a cell):
    the covered fractions of all particles are summed; where the sum
    exceeds 1 (the bodies overlap by the contact's small overlap) each
    particle's fraction is scaled by 1/sum, so the cell is covered at most
    once, its forcing rate is that of one fully covered cell and the load
    of the cell is split between the particles in proportion to their
    fractions. The same shares weigh the inner terms.

    Output: postProcessing/particles/<startTime>/<name>.dat (time series of
    force, torque, C_D, C_L, C_T, position, velocity) for the particles
    named by particleSeries, the field ibmVolumeFraction (the covered
    fraction, at most 1) with the fields, the particle state of all
    particles in <time>/uniform/particleState (exact restarts; one file per
    written time), the particle shapes VTK/particles_<time>.vtp (with their
    velocity) in VTK/particles.vtp.series, and with free particles the bed
    series postProcessing/bed/<startTime>/bed.dat of bedMonitor, which also
    stops the run if a particle is lost, leaves the mesh, turns NaN or
    overlaps too much. A fluid step that needs more than maxSubSteps DEM
    sub-steps (a runaway speed, a tiny or very stiff particle), or a DEM
    step that is not a positive number, stops the run naming the particle
    that sets the DEM step, before the step is taken; so does a speed at
    which a dry head-on Hertz impact would overlap by more than bedMonitor's
    maxOverlap (the particles too soft for it: raise youngsModulus). A cell
    forced by several particles is driven to the kappa-weighted mean of
    their velocities and its load is split in proportion to their kappa.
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
    virtualMass     2;              // C_v of the free-particle update (optional)
    virtualInertia  4;              // C_i, the same for rotation (optional);
                                    // a free non-sphere lighter than 1.5 rho_f
                                    // needs virtualMass 4, virtualInertia 8
                                    // (else a FatalIOError)
    maxParticleCo   0.5;            // cells a particle surface may move per
                                    // step, with adjustTimeStep (optional)
    maxSubSteps     1000;           // DEM sub-steps per fluid step; a fixed
                                    // deltaT that needs more stops the run
                                    // (optional)
    impactSpeed     0.1;            // [m/s] the DEM sub-step resolves contacts
                                    // at the fastest particle's speed, at
                                    // least this (optional)
    lubrication                     // (optional) normal lubrication of the
    {                               // gaps between free spheres and between a
        cutoff      1;              // sphere and a DEM wall below cutoff cells
        minimumGap  1e-3;           // (of the smallest cell), held at the value
    }                               // of minimumGap R* below it (Lubrication.H)
    vtkSegments     16;             // VTK/particles_<t>.vtp resolution, 0: none
    particleSeries  (".*");         // names (regular expressions) of the
                                    // particles with a .dat time series;
                                    // default all if at most 20 particles,
                                    // else none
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
        method          fraction;   // fraction | wall (see above)
        sharpFlux       no;         // method wall: inside cells' faces are walls
        scale           viscous;    // viscous | matrix (fraction: the rate)
        penaltyNumber   28;         // beta of the viscous rate
    }
    maxFractionGap  1e-6;           // fully covered: eps = 1 - gap (optional)

    steadyState                     // (optional) write and end once steady:
    {                               // over the last `window` convective times
        tolerance       1e-3;       // d/Uref the range of every particle's
        window          5;          // C_D is below tolerance*|mean C_D|, and
    }                               // so is its change still to come,
                                    // estimated from the means of the last
                                    // three windows (a geometric series)

    stopAtRest                      // (optional, free particles) write and
    {                               // end once every free particle's |u|
        speed           1e-3;       // [m/s] and |omega| R have stayed below
        window          0.05;       // speed for window [s] (see stopAtRest)
    }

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
    immersedBoundary.C          (mapping, forcing, loads, the step)
    immersedBoundaryCoupling.C  (DEM sub-steps, particle update, step limit)
    immersedBoundaryIO.C        (dictionary, restart state, outputs)
    immersedBoundarySteadyStop.C

\*---------------------------------------------------------------------------*/

#ifndef immersedBoundary_H
#define immersedBoundary_H

#include "fvMesh.H"
#include "volFields.H"
#include "fvMatrices.H"
#include "IOdictionary.H"
#include "OFstream.H"
#include "PtrList.H"

#include "particleCellMap.H"
#include "particleInput.H"
#include "bedMonitor.H"
#include "stopAtRest.H"
#include "clockTime.H"
#include "superDEM/DemSolver.H"
#include "superDEM/VtkWriter.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                       Class immersedBoundary Declaration
\*---------------------------------------------------------------------------*/

class immersedBoundary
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

        //- Covered cells and fractions of each particle (this processor)
        List<DynamicList<label>> cells_;
        List<DynamicList<scalar>> fractions_;

        //- Cells where each particle forces the fluid (this processor):
        //  its covered cells, or with the wall method those of
        //  particleCellMap::wallCells with their rates kappa [1/s]
        List<DynamicList<label>> forceCells_;
        List<DynamicList<scalar>> wallRate_;

        //- Forcing of each particle in its forceCells_ [m/s2]
        List<DynamicList<vector>> forcing_;

        //- forcing { method wall; }: the source of particleCellMap::wallCells
        //  instead of the covered fraction (eq. 2.3-2.5)
        bool wallForcing_;

        //- Kinematic viscosity [m2/s]
        scalar nu_;

        //- forcing { method wall; sharpFlux yes; } (see constrainFlux)
        bool sharpFlux_;

        //- Cells whose centre lies inside each particle (wall method)
        List<DynamicList<label>> insideCells_;

        //- Particle whose inside holds each cell's centre, or -1
        labelList insideOf_;

        //- Diagonal of the unforced momentum matrix in covered cells [1/s]
        scalarField diagA_;

        //- Forcing rate scale: the viscous rate beta nu/h^2 of each cell
        //  (true) or the momentum matrix diagonal (false)
        bool viscousForcing_;

        //- beta of the viscous forcing rate
        scalar penaltyNumber_;

        //- beta nu/h^2 per cell, h = cube root of the cell volume [1/s]
        scalarField viscousRate_;

        //- Covered cells use at most eps = 1 - maxFractionGap_
        scalar maxFractionGap_;

        //- Cells with a face on a wall patch: covered, they use at most
        //  eps = 1 - wallFractionGap (see fractionGap)
        boolList wallCell_;

        //- The smallest 1 - eps of a covered cell on a wall patch
        static constexpr scalar wallFractionGap = 0.05;

        //- Sum over the particles of their covered volume fractions
        //  (above 1 where two bodies overlap at a contact)
        scalarField coveredSum_;

        //- The covered volume fraction min(coveredSum_, 1) (output)
        autoPtr<volScalarField> volumeFraction_;

        //- Total forcing per cell [m/s2] (output)
        autoPtr<volVectorField> force_;

        //- Hydrodynamic force and torque on each particle [N], [N m]
        List<vector> hydroForce_;
        List<vector> hydroTorque_;

        //- Fluid momentum and angular momentum inside each particle
        //  (per unit density) at the end of the last step
        List<vector> innerMomentum_;
        List<vector> innerAngularMomentum_;
        bool innerMomentumValid_;

        //- Virtual mass coefficient C_v: free particles are advanced with
        //  (m + C_v rho_f V) du/dt = F + C_v rho_f V a_old (Schwarz, Kempe
        //  and Froehlich 2015), which keeps light particles stable
        scalar virtualMass_;

        //- The same for rotation, (1 + C_i rho_f/rho_p) I dw/dt: a body
        //  with a small inertia about one axis (a slender or pointed body
        //  lying on a wall) spins up with the torque of the last step
        //  unless C_i is about 4
        scalar virtualInertia_;

        //- Time-step limits for moving particles: the fastest surface point
        //  moves at most maxParticleCo cells per step, and a step needs at
        //  most maxSubSteps DEM sub-steps
        scalar maxParticleCo_;
        label maxSubSteps_;

        //- Lowest speed the DEM sub-step resolves a contact at [m/s]
        scalar impactSpeed_;

        //- Acceleration and angular acceleration of the last fluid step by
        //  the fluid load, gravity and buoyancy (free particles: contacts
        //  left out; others: the change of their velocity)
        List<vector> lastAcceleration_;
        List<vector> lastAngularAcceleration_;

        //- True when any particle moves (eps recomputed every step)
        bool anyMoving_;

        //- True when any particle is free (DEM called)
        bool anyFree_;

        //- Particles with a time-series file (particleSeries)
        labelList seriesParticles_;

        //- Time-series files (master only), one per seriesParticles_
        PtrList<OFstream> outputs_;

        //- Bed-level series and invariant checks (free particles only)
        autoPtr<bedMonitor> bed_;

        //- DEM sub-steps of the last fluid step
        label demSubSteps_;

        //- Wall-clock seconds of the coupling's parts since the last cost
        //  report: mapping, forcing, loads, DEM, output
        enum costPart { mapping, forcing, loads, dem, output, nCostParts };
        FixedList<scalar, nCostParts> cost_;

        //- Steps since the last cost report and its elapsed wall clock
        label costSteps_;
        scalar lastCostReport_;

        //- Wall clock at the end of the last update
        clockTime clock_;

        //- Particle shapes for ParaView: VTK/particles_<time>.vtp and the
        //  series VTK/particles.vtp.series (master; vtkSegments 0: none)
        label vtkSegments_;
        autoPtr<superDEM::VtkWriter> vtk_;
        autoPtr<superDEM::VtkSeries> vtkSeries_;

        //- Steady-state stop (see estimateSteady): relative range of every
        //  C_D over the last window (in convective times d/Uref) and its
        //  estimated change still to come below the tolerance; off if 0
        scalar steadyTolerance_;
        scalar steadyWindow_;

        //- Recent times and drag coefficients for the steady-state stop
        DynamicList<scalar> historyTime_;
        List<DynamicList<scalar>> historyCd_;

        //- The iteration jumped since the last sample (restartSteadyState)
        bool jumped_;

        //- Ends the run once the free particles are at rest (optional)
        autoPtr<stopAtRest> stopAtRest_;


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

        //- The forcing cells (and wall rates) of particle i after its
        //  covered cells are known
        void mapForcing(const label i);

        //- Sum of eps*u*V and of eps*(x-X)^u*V for particle i
        void innerMomenta(const volVectorField& U, List<vector>& P, List<vector>& L) const;

        //- DEM time scales at the speed of the fastest particle (fastest;
        //  -1 if none is faster than impactSpeed). FatalError if a speed
        //  or the step is not finite (particleInput::timeScales)
        superDEM::TimeStepReport demTimeScales(label& fastest) const;

        //- DEM sub-step for the fastest particle (contact time scale)
        scalar demTimeStep() const;

        //- adjustTimeStep of controlDict (the solver reads it each step)
        bool adjustableTimeStep() const;

        //- DEM sub-steps of a fluid step deltaT. FatalError naming the
        //  particle that sets the DEM step if they are more than
        //  maxSubSteps (twice that with adjustTimeStep: Time may stretch
        //  the step maxDeltaT limits to meet a write time)
        label subStepCount(const scalar deltaT) const;

        //- Advance the particles over the fluid step
        void moveParticles(const scalar deltaT);

        //- nu of constant/transportProperties [m2/s]
        scalar kinematicViscosity() const;

        //- Read the optional forcing dictionary
        void readForcing();

        //- The lubrication entry: the DEM's lubrication of sphere gaps
        //  below the cut-off
        void readLubrication();

        //- Read the optional steadyState dictionary
        void readSteadyState();

        //- Record this step's drag coefficients for the steady stop; true
        //  once they are steady (see steadyState)
        bool updateSteadyStop();

        //- Relative range of cd over the last window before t and its
        //  relative change still to come, estimated from the means over the
        //  last three windows
        struct steadyEstimate
        {
            scalar range;
            scalar remaining;
        };
        static steadyEstimate estimateSteady
        (
            const scalarList& time,
            const scalarList& cd,
            const scalar t,
            const scalar window
        );

        //- Read particleSeries: the particles with a time-series file
        void readSeries();

        //- Open the time-series files
        void openOutputs();

        //- Size the per-particle lists for the particles read
        void sizeParticleLists();

        //- The volume fraction and forcing fields, the covered-cell sums
        //  and the cells next to wall patches
        void createFields();

        //- Log what the scene needs (counts, covered volume, DEM step);
        //  a DEM step the fluid step cannot carry stops the run here
        void reportScene() const;

        //- Share of particle i in its k-th covered cell: its fraction, scaled
        //  where the bodies' fractions add up above 1 (a contact's overlap)
        scalar coveredShare(const label i, const label k) const;

        //- Add the wall-clock time since the last call to cost_[part]
        void addCost(const costPart part);

        //- Print the cost split of the last steps every 100 steps
        void reportCost();

        //- Write the particle shapes of this time (VTK frame)
        void writeShapes();

        //- Append one line per particle to the time series
        void writeOutputs();

        //- Volume-equivalent diameter of particle i
        scalar equivalentDiameter(const label i) const;

        //- rho_f Uref^2/2 times the projected area pi d^2/4 of particle i:
        //  the force that makes a coefficient (eq. 2.18-2.20)
        scalar forceScale(const label i) const;

        //- Rigid-body velocity of particle i at the point x
        vector particleVelocity(const label i, const point& x) const;

        //- Rigid-body velocity of particle i at the centre of cell c
        vector particleVelocity(const label i, const label c) const;

        //- Smallest 1 - eps of cell c: maxFractionGap, or at least
        //  wallFractionGap in a cell on a wall patch. A body touching the
        //  wall with a flat face covers such cells fully and its rigid
        //  motion there points into the wall, which no fluid velocity can
        //  follow: at the fully covered rate the load grew to 10^4 times
        //  the body's weight in one step (a cylinder landing on its end)
        scalar fractionGap(const label c) const
        {
            return wallCell_[c]
              ? max(wallFractionGap, maxFractionGap_)
              : maxFractionGap_;
        }

        //- Forcing coefficient kappa of particle i in its k-th forcing
        //  cell [1/s]
        scalar forcingCoefficient(const label i, const label k) const;

        //- Disallow copies
        immersedBoundary(const immersedBoundary&) = delete;
        void operator=(const immersedBoundary&) = delete;


public:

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

        //- True with forcing { method wall; sharpFlux yes; }
        bool sharpFlux() const
        {
            return sharpFlux_;
        }

        //- The body as a wall for the pressure equation: on every face
        //  between a cell whose centre lies inside a particle and any other
        //  cell the predicted flux is the particle's rigid-body flux U_p.S
        //  and the face coefficient is the smaller rAU of its two cells (the
        //  inside cell's, ~1/kappa), so no flux crosses the inside cells'
        //  boundary and the fluid sees it as a wall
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
        //  re-mapping, time series. True when the run should end here (the
        //  steady-state stop or stopAtRest): the solver then calls
        //  writeAndEnd()
        bool update(const volVectorField& U);

        //- At a write time: the restart state and the VTK frame of the
        //  particles (after the solver's writeAndEnd, if any)
        void write();

        //- The iteration jumped (iterationExtrapolation): if the next
        //  sample shows a C_D moved by more than half the steady tolerance,
        //  the steady-state stop forgets the samples before the jump
        void restartSteadyState();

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
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

#endif

// ************************************************************************* //
