/*---------------------------------------------------------------------------*\
  superIbmFoam: vector extrapolation of the SIMPLE-C iteration
-------------------------------------------------------------------------------
License
    This file is part of superIbmFoam, distributed under the GNU General
    Public License v3 or later (as OpenFOAM).

Class
    Foam::iterationExtrapolation

Description
    Speeds up a steady (pseudo-time) iteration whose error decays as a few
    slow modes (SIMPLE-C at low Re: near the body a mode of ratio ~0.4 per
    50 iterations, the far field of a large domain ~0.85-0.9). Every
    `interval` iterations it keeps a snapshot of U, p and phi, at most
    four: x0 ... x3, with the changes u_j = x_{j+1} - x_j of U.

    - Two modes (four snapshots): minimal polynomial extrapolation. The
      least-squares c0, c1 of c0 u0 + c1 u1 + u2 = 0 (volume-weighted) are
      those of z^2 + c1 z + c0, whose roots are the modes' ratios; when
      both are real in (0, maxRatio] and the fit leaves less than
      (1 - minCosine) of |u2|, the limit is
      (c0 x1 + c1 x2 + x3)/(c0 + c1 + 1).
    - One mode (three snapshots, or the two-mode test failed): when u2 is
      close to q u1 (cos(u1, u2) >= minCosine, 0 < q <= maxRatio), the
      limit is x3 + q/(1 - q) u2 (x2 and u1 with three snapshots).

    The fields jump to the limit and the snapshots restart from it. A
    combination of fluxes that each satisfy continuity, with weights that
    sum to one, satisfies it too, so phi stays divergence-free.

    Read from the PIMPLE dictionary of system/fvSolution (off by default):

    \verbatim
    PIMPLE
    {
        ...
        extrapolation
        {
            interval    50;     // iterations between snapshots (>= 2)
            maxRatio    0.98;   // largest mode ratio extrapolated (optional)
            minCosine   0.98;   // fit quality, see above (optional)
        }
    }
    \endverbatim

    Only for a steady iteration (ddt steadyState): in time marching the
    same jump would be a wrong solution of the time steps. The snapshots
    live in memory only: a restarted run collects them again. In parallel
    the inner products are global sums, so every rank jumps alike.

SourceFiles
    iterationExtrapolation.C

\*---------------------------------------------------------------------------*/

#ifndef iterationExtrapolation_H
#define iterationExtrapolation_H

#include "volFields.H"
#include "surfaceFields.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class iterationExtrapolation
{
    // Private data

        const fvMesh& mesh_;

        //- Iterations between snapshots; 0: off
        label interval_;
        scalar maxRatio_;
        scalar minCosine_;

        //- Iterations since the last snapshot
        label count_;

        //- Number of snapshots held (the first held_ of the lists below,
        //  oldest first)
        label held_;

        FixedList<autoPtr<volVectorField>, 4> U_;
        FixedList<autoPtr<volScalarField>, 4> p_;
        FixedList<autoPtr<surfaceScalarField>, 4> phi_;


    // Private Member Functions

        //- Volume-weighted inner product of two vector fields (all ranks)
        scalar dot(const volVectorField& a, const volVectorField& b) const;

        //- Keep (U, p, phi) as the newest snapshot (dropping the oldest
        //  of four)
        void hold(const volVectorField& U, const volScalarField& p, const surfaceScalarField& phi);

        //- Weights of the snapshots in the limit, from the changes of U;
        //  empty if the changes are not one or two clean modes
        scalarList limitWeights() const;


public:

    // Constructors

        //- Read the settings from dict (an empty dict: off)
        iterationExtrapolation(const fvMesh& mesh, const dictionary& dict);

        //- No copy
        iterationExtrapolation(const iterationExtrapolation&) = delete;
        void operator=(const iterationExtrapolation&) = delete;


    // Member Functions

        bool active() const
        {
            return interval_ > 0;
        }

        //- After an iteration: snapshot every interval, and jump to the
        //  limit when the changes are one or two geometric modes. True if
        //  the fields were changed.
        bool update(volVectorField& U, volScalarField& p, surfaceScalarField& phi);
};

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

#endif

// ************************************************************************* //
