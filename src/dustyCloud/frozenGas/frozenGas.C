/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | dustyFoam: dusty-gas flow over bodies
   \\    /   O peration     | on OpenFOAM v1912
    \\  /    A nd           |
     \\/     M anipulation  |
-------------------------------------------------------------------------------
License
    This file is part of dustyFoam, distributed under the GNU General Public
    License v3 or later, like the OpenFOAM it builds on.

\*---------------------------------------------------------------------------*/

#include "frozenGas.H"
#include "fvc.H"

// * * * * * * * * * * * * * * * Static Data  * * * * * * * * * * * * * * * //

const Foam::Enum<Foam::frozenGas::interpolationType>
Foam::frozenGas::interpolationTypeNames
({
    { interpolationType::cell, "cell" },
    { interpolationType::cellPoint, "cellPoint" },
});


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::frozenGas::frozenGas
(
    const dictionary& dict,
    const volVectorField& U,
    const volScalarField& T,
    const volScalarField& p,
    const volScalarField& rho,
    const volScalarField& mu,
    const volScalarField& a,
    const scalar gamma
)
:
    mesh_(U.mesh()),
    gasTime_(U.instance()),
    gamma_(gamma),
    interpolation_
    (
        interpolationTypeNames.getOrDefault
        (
            "interpolation", dict, interpolationType::cell
        )
    ),
    U_(U),
    T_(T),
    p_(p),
    rho_(rho),
    mu_(mu),
    a_(a),
    Omega_
    (
        IOobject
        (
            "OmegaGas", gasTime_, mesh_, IOobject::NO_READ,
            IOobject::NO_WRITE, false
        ),
        0.5*fvc::curl(U_)
    )
{
    if
    (
        gMin(T_.primitiveField()) <= 0 || gMin(p_.primitiveField()) <= 0
     || gMin(rho_.primitiveField()) <= 0
    )
    {
        FatalIOErrorInFunction(dict)
            << "gas field T, p or rho of time " << gasTime_
            << " is not positive (min T " << gMin(T_.primitiveField())
            << ", min p " << gMin(p_.primitiveField()) << ", min rho "
            << gMin(rho_.primitiveField()) << ")" << exit(FatalIOError);
    }

    cellStates_.setSize(mesh_.nCells());
    forAll(cellStates_, celli)
    {
        state& s = cellStates_[celli];
        s.U = U_[celli];
        s.Omega = Omega_[celli];
        s.rho = rho_[celli];
        s.mu = mu_[celli];
        s.a = a_[celli];
        s.T = T_[celli];
    }

    if (interpolation_ == interpolationType::cellPoint)
    {
        UInterp_.reset(new interpolationCellPoint<vector>(U_));
        OmegaInterp_.reset(new interpolationCellPoint<vector>(Omega_));
        rhoInterp_.reset(new interpolationCellPoint<scalar>(rho_));
        TInterp_.reset(new interpolationCellPoint<scalar>(T_));
        muInterp_.reset(new interpolationCellPoint<scalar>(mu_));
        aInterp_.reset(new interpolationCellPoint<scalar>(a_));
    }

    Info<< "Frozen gas: time " << gasTime_ << ", gamma " << gamma_
        << ", interpolation " << interpolationTypeNames[interpolation_] << nl
        << "    |U| max " << gMax(mag(U_.primitiveField())())
        << ", T " << gMin(T_.primitiveField()) << " .. "
        << gMax(T_.primitiveField()) << " K" << nl << endl;
}


Foam::word Foam::frozenGas::gasTimeName
(
    const Time& runTime,
    const dictionary& dict
)
{
    return runTime.timeName
    (
        dict.getOrDefault<scalar>("gasTime", runTime.startTime().value())
    );
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::frozenGas::state Foam::frozenGas::stateAt
(
    const barycentric& coordinates,
    const tetIndices& tetIs,
    const label celli
) const
{
    if (interpolation_ == interpolationType::cell)
    {
        return cellStates_[celli];
    }

    state s(cellStates_[celli]);
    s.U = UInterp_->interpolate(coordinates, tetIs);
    s.Omega = OmegaInterp_->interpolate(coordinates, tetIs);
    s.rho = max(rhoInterp_->interpolate(coordinates, tetIs), SMALL);
    s.T = max(TInterp_->interpolate(coordinates, tetIs), SMALL);
    s.mu = max(muInterp_->interpolate(coordinates, tetIs), SMALL);
    s.a = max(aInterp_->interpolate(coordinates, tetIs), SMALL);
    return s;
}


// ************************************************************************* //
