/*---------------------------------------------------------------------------*\
  superIbmFoam: vector extrapolation of the SIMPLE-C iteration
-------------------------------------------------------------------------------
License
    This file is part of superIbmFoam, distributed under the GNU General
    Public License v3 or later (as OpenFOAM).
\*---------------------------------------------------------------------------*/

#include "iterationExtrapolation.H"

// * * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * //

Foam::scalar Foam::iterationExtrapolation::dot
(
    const volVectorField& a,
    const volVectorField& b
) const
{
    return gSum(mesh_.V().field()*(a.primitiveField() & b.primitiveField()));
}


void Foam::iterationExtrapolation::hold
(
    const volVectorField& U,
    const volScalarField& p,
    const surfaceScalarField& phi
)
{
    if (held_ == U_.size())
    {
        for (label j = 0; j + 1 < held_; ++j)
        {
            U_[j] = std::move(U_[j + 1]);
            p_[j] = std::move(p_[j + 1]);
            phi_[j] = std::move(phi_[j + 1]);
        }
        --held_;
    }
    const word tag("_extrapolation" + Foam::name(held_));
    U_[held_].reset(new volVectorField(U.name() + tag, U));
    p_[held_].reset(new volScalarField(p.name() + tag, p));
    phi_[held_].reset(new surfaceScalarField(phi.name() + tag, phi));
    ++held_;
}


Foam::scalarList Foam::iterationExtrapolation::limitWeights() const
{
    // Changes u_j between the held snapshots
    PtrList<volVectorField> u(held_ - 1);
    forAll(u, j)
    {
        u.set(j, new volVectorField(U_[j + 1]() - U_[j]()));
    }
    const label n = u.size();
    const scalar unn = dot(u[n - 1], u[n - 1]);

    if (n == 3)
    {
        // Two modes: c0 u0 + c1 u1 + u2 = 0 in the least-squares sense
        const scalar a00 = dot(u[0], u[0]), a01 = dot(u[0], u[1]);
        const scalar a11 = dot(u[1], u[1]);
        const scalar b0 = -dot(u[0], u[2]), b1 = -dot(u[1], u[2]);
        const scalar det = a00*a11 - a01*a01;
        if (det > SMALL*a00*a11)
        {
            const scalar c0 = (b0*a11 - b1*a01)/det;
            const scalar c1 = (a00*b1 - a01*b0)/det;
            // |c0 u0 + c1 u1 + u2|^2 = |u2|^2 - c.b at the minimum (A c = b)
            const scalar residual = sqrt(max(unn - (c0*b0 + c1*b1), scalar(0)));
            const scalar disc = c1*c1 - 4*c0;
            if (disc >= 0)
            {
                const scalar q1 = 0.5*(-c1 + sqrt(disc));
                const scalar q2 = 0.5*(-c1 - sqrt(disc));
                const bool ratiosOk =
                    q1 > 0 && q1 <= maxRatio_ && q2 > 0 && q2 <= maxRatio_;
                if (ratiosOk && residual <= (1 - minCosine_)*sqrt(unn))
                {
                    const scalar sum = c0 + c1 + 1;
                    Info<< "iterationExtrapolation: two modes, ratios " << q1
                        << " and " << q2 << " (fit residual "
                        << residual/max(sqrt(unn), VSMALL) << ")" << endl;
                    return scalarList({0, c0/sum, c1/sum, 1/sum});
                }
            }
        }
    }

    // One mode: the last change a multiple q of the one before
    const volVectorField& u1 = u[n - 2];
    const volVectorField& u2 = u[n - 1];
    const scalar d11 = dot(u1, u1);
    const scalar d12 = dot(u1, u2);
    const scalar cosine = d12/max(sqrt(d11*unn), VSMALL);
    const scalar q = d12/max(d11, VSMALL);
    if (cosine < minCosine_ || !(q > 0) || q > maxRatio_)
    {
        Info<< "iterationExtrapolation: not one mode (cosine " << cosine
            << ", ratio " << q << ")" << (n == 3 ? " nor two" : "")
            << ", no jump" << endl;
        return scalarList();
    }
    Info<< "iterationExtrapolation: one mode, ratio " << q << " (cosine "
        << cosine << ")" << endl;
    // x_last + q/(1 - q) (x_last - x_prev)
    scalarList w(held_, Zero);
    w[held_ - 1] = 1/(1 - q);
    w[held_ - 2] = -q/(1 - q);
    return w;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::iterationExtrapolation::iterationExtrapolation
(
    const fvMesh& mesh,
    const dictionary& dict
)
:
    mesh_(mesh),
    interval_(0),
    maxRatio_(0.98),
    minCosine_(0.98),
    count_(0),
    held_(0)
{
    if (dict.empty())
    {
        return;
    }
    for (const entry& e : dict)
    {
        const word& k = e.keyword();
        if (k != "interval" && k != "maxRatio" && k != "minCosine")
        {
            FatalIOErrorInFunction(dict)
                << "extrapolation: unknown entry " << k
                << " (known: interval, maxRatio, minCosine)"
                << exit(FatalIOError);
        }
    }
    interval_ = dict.get<label>("interval");
    maxRatio_ = dict.lookupOrDefault<scalar>("maxRatio", maxRatio_);
    minCosine_ = dict.lookupOrDefault<scalar>("minCosine", minCosine_);
    if (interval_ < 2)
    {
        FatalIOErrorInFunction(dict)
            << "extrapolation: interval " << interval_ << " must be >= 2"
            << exit(FatalIOError);
    }
    if (!(maxRatio_ > 0 && maxRatio_ < 1))
    {
        FatalIOErrorInFunction(dict)
            << "extrapolation: maxRatio " << maxRatio_ << " outside (0, 1)"
            << exit(FatalIOError);
    }
    if (!(minCosine_ > 0 && minCosine_ <= 1))
    {
        FatalIOErrorInFunction(dict)
            << "extrapolation: minCosine " << minCosine_ << " outside (0, 1]"
            << exit(FatalIOError);
    }
    const word ddt(mesh.ddtScheme("ddt(U)"));
    if (ddt != "steadyState")
    {
        FatalIOErrorInFunction(dict)
            << "extrapolation is for a steady iteration (ddt steadyState),"
            << " not for ddt " << ddt << exit(FatalIOError);
    }
    Info<< "iterationExtrapolation: every " << interval_
        << " iterations, U, p, phi jump to the limit when the changes of U"
        << " are one or two geometric modes (ratios <= " << maxRatio_
        << ", fit to " << 1 - minCosine_ << ")" << nl << endl;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::iterationExtrapolation::update
(
    volVectorField& U,
    volScalarField& p,
    surfaceScalarField& phi
)
{
    if (!active() || ++count_ < interval_)
    {
        return false;
    }
    count_ = 0;
    hold(U, p, phi);
    if (held_ < 3)
    {
        return false;
    }

    const scalarList w(limitWeights());
    if (w.empty())
    {
        return false;
    }

    // The limit as a weighted sum of the snapshots (weights sum to 1)
    U = w[held_ - 1]*U_[held_ - 1]();
    p = w[held_ - 1]*p_[held_ - 1]();
    phi = w[held_ - 1]*phi_[held_ - 1]();
    for (label j = 0; j + 1 < held_; ++j)
    {
        if (w[j] != 0)
        {
            U += w[j]*U_[j]();
            p += w[j]*p_[j]();
            phi += w[j]*phi_[j]();
        }
    }
    U.correctBoundaryConditions();
    p.correctBoundaryConditions();

    // The error is no longer the same mixture of modes: start again
    held_ = 0;
    hold(U, p, phi);
    return true;
}


// ************************************************************************* //
