// The particles of constant/particleProperties, set up as immersedBoundary
// sets them up, for the test applications: the dictionary, the fluid
// density, the DEM with gravity and buoyancy, the particle input and names,
// and the covered cells (particleCoverage) of every particle mapped.

const IOdictionary props
(
    IOobject
    (
        "particleProperties", runTime.constant(), mesh,
        IOobject::MUST_READ, IOobject::NO_WRITE
    )
);
const scalar rhoFluid = props.get<scalar>("rhoFluid");

superDEM::DemSolver dem;
const particleInput input(props, dem.system(), particleInput::ibmKeywords());
dem.setGravity(toEigen(input.gravity()));
dem.setFluidDensity(rhoFluid);
const wordList& names = input.names();
const label n = names.size();

const particleCellMap cellMap(mesh, props.subOrEmptyDict("volumeFraction"));
particleCoverage coverage(mesh, n);
for (label i = 0; i < n; ++i)
{
    const superDEM::ParticleState& ps0 = dem.system().particles();
    coverage.map
    (
        i, cellMap, dem.system().particleShape(i), ps0.position[i],
        ps0.orientation[i].toRotationMatrix()
    );
}
coverage.sum();
