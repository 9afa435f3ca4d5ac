/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | OpenFOAM: The Open Source CFD Toolbox
   \\    /   O peration     |
    \\  /    A nd           | www.openfoam.com
     \\/     M anipulation  |
-------------------------------------------------------------------------------
    Copyright (C) 2011-2017 OpenFOAM Foundation
    Copyright (C) 2019 OpenCFD Ltd.
    Copyright (C) 2026 superIbmFoam developers (derived from pimpleFoam)
-------------------------------------------------------------------------------
License
    This file is part of OpenFOAM.

    OpenFOAM is free software: you can redistribute it and/or modify it
    under the terms of the GNU General Public License as published by
    the Free Software Foundation, either version 3 of the License, or
    (at your option) any later version.

    OpenFOAM is distributed in the hope that it will be useful, but WITHOUT
    ANY WARRANTY; without even the implied warranty of MERCHANTABILITY or
    FITNESS FOR A PARTICULAR PURPOSE.  See the GNU General Public License
    for more details.

    You should have received a copy of the GNU General Public License
    along with OpenFOAM.  If not, see <http://www.gnu.org/licenses/>.

Application
    superIbmFoam

Group
    grpIncompressibleSolvers

Description
    Transient incompressible solver for particle-resolved flows around
    superquadric particles: pimpleFoam's PIMPLE algorithm plus a
    volume-fraction direct-forcing immersed-boundary source, two-way
    coupled with the superquadric DEM library libsuperDEM.

    The lines that differ from pimpleFoam v1912 are marked "superIbmFoam:".
    With no particle dictionary (constant/particleProperties) it is
    pimpleFoam, to the last bit.

    Required fields: U [m/s], p [m2/s2] (kinematic), plus those of the
    selected turbulence model.

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "dynamicFvMesh.H"
#include "singlePhaseTransportModel.H"
#include "turbulentTransportModel.H"
#include "pimpleControl.H"
#include "CorrectPhi.H"
#include "fvOptions.H"
#include "immersedBoundary.H"
#include "iterationExtrapolation.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Transient incompressible solver with a direct-forcing immersed"
        " boundary for superquadric particles (pimpleFoam + libsuperDEM)."
    );

    #include "postProcess.H"

    #include "addCheckCaseOptions.H"
    #include "setRootCaseLists.H"
    #include "createTime.H"
    #include "createDynamicFvMesh.H"
    #include "initContinuityErrs.H"
    #include "createDyMControls.H"
    #include "createFields.H"
    #include "createUfIfPresent.H"
    #include "CourantNo.H"
    #include "setInitialDeltaT.H"

    turbulence->validate();

    // superIbmFoam: optional extrapolation of a steady iteration
    iterationExtrapolation extrapolation
    (
        mesh, pimple.dict().subOrEmptyDict("extrapolation")
    );

    // * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

    Info<< "\nStarting time loop\n" << endl;

    while (runTime.run())
    {
        #include "readDyMControls.H"
        #include "CourantNo.H"
        #include "setDeltaT.H"
        if (adjustTimeStep)
        {
            // superIbmFoam: moving particles limit the step too
            const scalar particleDeltaT = ibm.maxDeltaT();
            if (particleDeltaT < runTime.deltaTValue())
            {
                runTime.setDeltaT(particleDeltaT);
                Info<< "deltaT = " << particleDeltaT << " (particles)" << endl;
            }
        }

        ++runTime;

        Info<< "Time = " << runTime.timeName() << nl << endl;

        // --- Pressure-velocity PIMPLE corrector loop
        while (pimple.loop())
        {
            if (pimple.firstIter() || moveMeshOuterCorrectors)
            {
                // Do any mesh changes
                mesh.controlledUpdate();

                if (mesh.changing())
                {
                    MRF.update();

                    if (correctPhi)
                    {
                        // Calculate absolute flux
                        // from the mapped surface velocity
                        phi = mesh.Sf() & Uf();

                        #include "correctPhi.H"

                        // Make the flux relative to the mesh motion
                        fvc::makeRelative(phi, U);
                    }

                    if (checkMeshCourantNo)
                    {
                        #include "meshCourantNo.H"
                    }
                }
            }

            #include "UEqn.H"

            // --- Pressure corrector loop
            while (pimple.correct())
            {
                #include "pEqn.H"
            }

            if (pimple.turbCorr())
            {
                laminarTransport.correct();
                turbulence->correct();
            }
        }

        // superIbmFoam: hydrodynamic loads -> DEM sub-steps -> new eps
        // (the particle state is a registered object written with the
        // fields; the stops are runTimeControl conditions)
        ibm.update(U);

        // superIbmFoam: jump along a slowly decaying mode (steady only);
        // steadyDrag then judges the iterations after the jump
        if (extrapolation.update(U, p, phi))
        {
            ibm.noteIterationJump();
        }

        runTime.write();

        runTime.printExecutionTime(Info);
    }

    Info<< "End\n" << endl;

    return 0;
}


// ************************************************************************* //
