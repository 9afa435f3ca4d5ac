/*---------------------------------------------------------------------------*\
  superIbmFoam: particle-resolved DNS of superquadric particles
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later (as OpenFOAM).

Application
    Test-ibmForcing

Description
    The immersed boundary's parts on their own, without the solver: maps the
    particles of constant/particleProperties with particleCellMap, keeps
    their cells in particleCoverage and builds the forcing that its
    forcing { method; } selects. Prints, as "key value" lines for
    tests/test_ibm_parts.py:

    - coveredVolume <i>, coveredTotal: sum of share V per particle, and the
      covered volume of the field ibmVolumeFraction;
    - maxVolumeFraction, maxShareSum: the largest covered fraction and the
      largest sum of the particles' shares in one cell;
    - sharedCells: cells covered by more than one particle;
    - rateCentre <i>, cellSize <i>: the forcing rate in the cell holding
      particle i's centre and that cell's cube-root size;
    - forceCells <i>: the number of cells particle i forces;
    - restForce, restTorque: the largest load when the fluid moves with
      the particles (all translating at the velocity of particle 0);
    - stillForce <i>: the load on particle i in still fluid;
    - balance: |sum of the loads + rho_f sum ibmForce V| over the largest
      load (the forcing's momentum balance);
    - keptSearchMismatch: after every particle moved in twelve steps of a
      quarter cell, each mapped with the cells particleCellMap kept near
      it, the number of covered cells and fractions that differ from a
      fresh map's at the last pose.

    Usage: Test-ibmForcing [-case dir]

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "particleInput.H"
#include "particleCellMap.H"
#include "particleCoverage.H"
#include "ibmForcing.H"
#include "eigenConversion.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace
{

using namespace Foam;

//- The largest magnitude over a list of vectors
scalar largest(const List<vector>& v)
{
    scalar m = 0;
    for (const vector& x : v)
    {
        m = max(m, mag(x));
    }
    return m;
}


//- Covered volumes, the largest fraction and share sum, shared cells
void reportCoverage
(
    const fvMesh& mesh,
    const particleCoverage& coverage,
    const label nParticles
)
{
    const scalarField& V = mesh.V();
    scalarField shareSum(mesh.nCells(), Zero);
    labelList nCovering(mesh.nCells(), Zero);
    for (label i = 0; i < nParticles; ++i)
    {
        scalar volume = 0;
        forAll(coverage.cells(i), k)
        {
            const label c = coverage.cells(i)[k];
            volume += coverage.share(i, k)*V[c];
            shareSum[c] += coverage.share(i, k);
            ++nCovering[c];
        }
        Info<< "coveredVolume " << i << " " << returnReduce(volume, sumOp<scalar>())
            << nl;
    }
    label shared = 0;
    for (const label n : nCovering)
    {
        shared += (n > 1);
    }
    const scalarField& eps = coverage.volumeFraction().primitiveField();
    Info<< "coveredTotal " << gSum(eps*V) << nl
        << "maxVolumeFraction " << gMax(eps) << nl
        << "maxShareSum " << gMax(shareSum) << nl
        << "sharedCells " << returnReduce(shared, sumOp<label>()) << nl;
}


//- Rate and size of the cell holding each particle's centre (-1 if the
//  centre is in no cell the particle forces)
void reportRates
(
    const fvMesh& mesh,
    const ibmForcing& forcing,
    const superDEM::DemSolver& dem,
    const label nParticles
)
{
    const superDEM::ParticleState& ps = dem.system().particles();
    for (label i = 0; i < nParticles; ++i)
    {
        const label centre = mesh.findCell(toFoam(ps.position[i]));
        scalar rate = -1;
        forAll(forcing.cells(i), k)
        {
            if (forcing.cells(i)[k] == centre)
            {
                rate = forcing.coefficient(i, k);
            }
        }
        const scalar h = centre >= 0 ? Foam::cbrt(mesh.V()[centre]) : -1;
        Info<< "rateCentre " << i << " " << returnReduce(rate, maxOp<scalar>())
            << nl << "cellSize " << i << " " << returnReduce(h, maxOp<scalar>())
            << nl << "forceCells " << i << " "
            << returnReduce(forcing.cells(i).size(), sumOp<label>()) << nl;
    }
}

} // End anonymous namespace


//- Move every particle in steps of a quarter cell, mapping it with cellMap
//  at each (its kept cells reused, or searched again once it left them);
//  the covered cells and fractions at the last pose that differ from a
//  fresh map's
label keptSearchMismatch
(
    const fvMesh& mesh,
    const dictionary& props,
    const particleCellMap& cellMap,
    superDEM::DemSolver& dem
)
{
    const particleCellMap fresh(mesh, props.subOrEmptyDict("volumeFraction"));
    superDEM::ParticleState& ps = dem.system().particles();
    const scalar h = Foam::cbrt(gAverage(mesh.V()));
    const Eigen::Vector3d step(0.25*h*Eigen::Vector3d(1, 0.7, 0.4).normalized());
    label mismatch = 0;
    DynamicList<label> cells, freshCells;
    DynamicList<scalar> fractions, freshFractions;
    for (label i = 0; i < label(ps.size()); ++i)
    {
        const superDEM::Superquadric& shape = dem.system().particleShape(i);
        const Eigen::Matrix3d R(ps.orientation[i].toRotationMatrix());
        Eigen::Vector3d X(ps.position[i]);
        for (label k = 0; k < 12; ++k)
        {
            X += step;
            cellMap.covered(i, shape, X, R, cells, fractions);
        }
        fresh.covered(i, shape, X, R, freshCells, freshFractions);
        mismatch += mag(cells.size() - freshCells.size());
        for (label k = 0; k < min(cells.size(), freshCells.size()); ++k)
        {
            mismatch +=
                cells[k] != freshCells[k] || fractions[k] != freshFractions[k];
        }
    }
    return mismatch;
}


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    #include "setRootCase.H"
    #include "createTime.H"
    #include "createMesh.H"
    Sout.precision(15);

    const IOdictionary transport
    (
        IOobject
        (
            "transportProperties", runTime.constant(), mesh,
            IOobject::MUST_READ, IOobject::NO_WRITE
        )
    );
    #include "createParticles.H"
    autoPtr<ibmForcing> forcing =
        ibmForcing::New(props, mesh, names, dem, coverage, 1e-6);
    superDEM::ParticleState& ps = dem.system().particles();
    forcing->map(identity(n), cellMap, ps.position, ps.orientation);

    reportCoverage(mesh, coverage, n);
    reportRates(mesh, forcing(), dem, n);

    // Fluid moving with the particles: every target is the fluid's velocity
    const vector u0(toFoam(ps.velocity[0]));
    for (label i = 0; i < n; ++i)
    {
        ps.velocity[i] = toEigen(u0);
        ps.omega[i].setZero();
    }
    volVectorField U
    (
        IOobject("U", runTime.timeName(), mesh),
        mesh,
        dimensionedVector("U", dimVelocity, u0)
    );
    List<vector> force(n), torque(n);
    forcing->loads(U, rhoFluid, force, torque);
    Info<< "restForce " << largest(force) << nl
        << "restTorque " << largest(torque) << nl;

    // Still fluid, particle 0 moving, the others at rest
    for (label i = 0; i < n; ++i)
    {
        ps.velocity[i] = toEigen(vector(Zero));
    }
    ps.velocity[0] = toEigen(u0);
    U == dimensionedVector("U", dimVelocity, Zero);
    forcing->loads(U, rhoFluid, force, torque);
    for (label i = 0; i < n; ++i)
    {
        Info<< "stillForce " << i << " " << force[i].x() << " " << force[i].y()
            << " " << force[i].z() << nl;
    }
    const volVectorField& f = mesh.lookupObject<volVectorField>("ibmForce");
    vector total(Zero);
    for (const vector& F : force)
    {
        total += F;
    }
    const vector fieldLoad(gSum(f.primitiveField()*mesh.V()));
    Info<< "balance "
        << mag(total + rhoFluid*fieldLoad)/max(largest(force), VSMALL) << nl;

    Info<< "keptSearchMismatch "
        << returnReduce(keptSearchMismatch(mesh, props, cellMap, dem), sumOp<label>())
        << nl;

    Info<< "End" << endl;
    return 0;
}


// ************************************************************************* //
