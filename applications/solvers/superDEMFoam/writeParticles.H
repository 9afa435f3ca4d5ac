// Particle state for restarts and the VTK frame of this time

input.writeState(runTime, dem);
if (vtkSegments > 0)
{
    const Foam::word file("particles_" + runTime.timeName() + ".vtp");
    vtk.write(dem.system(), vtkDir/file);
    series.add(runTime.value(), file);
    series.write();
}
