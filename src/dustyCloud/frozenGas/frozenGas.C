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
#include "physicoChemicalConstants.H"

// * * * * * * * * * * * * * * * Static Data  * * * * * * * * * * * * * * * //

const Foam::Enum<Foam::frozenGas::interpolationType>
Foam::frozenGas::interpolationTypeNames
({
    { interpolationType::cell, "cell" },
    { interpolationType::cellPoint, "cellPoint" },
});


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

template<class FieldType>
Foam::tmp<FieldType> Foam::frozenGas::readGasField
(
    const word& name,
    const dictionary& dict
) const
{
    IOobject io
    (
        name,
        gasTime_,
        mesh_,
        IOobject::MUST_READ,
        IOobject::NO_WRITE,
        false
    );

    if (!io.typeHeaderOk<FieldType>(true))
    {
        FatalIOErrorInFunction(dict)
            << "gas field " << name << " not found in time directory "
            << gasTime_ << " (entry gasTime of " << dict.name() << ")" << nl
            << "    copy the gas solution into the particle case first"
            << exit(FatalIOError);
    }

    return tmp<FieldType>::New(io, mesh_);
}


void Foam::frozenGas::readThermo(const dictionary& cloudDict)
{
    IOdictionary thermoDict
    (
        IOobject
        (
            "thermophysicalProperties",
            mesh_.time().constant(),
            mesh_,
            IOobject::MUST_READ,
            IOobject::NO_WRITE,
            false
        )
    );

    const dictionary& type = thermoDict.subDict("thermoType");
    const word transport(type.get<word>("transport"));
    const word thermo(type.get<word>("thermo"));
    const word eos(type.get<word>("equationOfState"));

    // Both transports give mu by Sutherland's law from As, Ts (they differ
    // in the conductivity only, which the particles do not use)
    const bool sutherlandMu =
        transport == "sutherland" || transport == "constantPrSutherland";
    if (!sutherlandMu || thermo != "hConst" || eos != "perfectGas")
    {
        FatalIOErrorInFunction(type)
            << "the frozen gas needs transport sutherland or"
            << " constantPrSutherland, thermo hConst and equationOfState"
            << " perfectGas; found " << transport << ", " << thermo << ", "
            << eos << exit(FatalIOError);
    }

    const dictionary& mix = thermoDict.subDict("mixture");
    const scalar W = mix.subDict("specie").get<scalar>("molWeight");
    const scalar Cp = mix.subDict("thermodynamics").get<scalar>("Cp");
    As_ = mix.subDict("transport").get<scalar>("As");
    Ts_ = mix.subDict("transport").get<scalar>("Ts");

    // Universal gas constant in OpenFOAM's units [J/kmol/K]
    R_ = 1e3*constant::physicoChemical::R.value()/W;
    if (W <= 0 || Cp <= R_ || As_ <= 0 || Ts_ < 0)
    {
        FatalIOErrorInFunction(mix)
            << "need molWeight > 0, Cp > R (= " << R_ << "), As > 0, Ts >= 0"
            << exit(FatalIOError);
    }
    gamma_ = Cp/(Cp - R_);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::frozenGas::frozenGas(const fvMesh& mesh, const dictionary& dict)
:
    mesh_(mesh),
    gasTime_
    (
        mesh.time().timeName
        (
            dict.getOrDefault<scalar>("gasTime", mesh.time().startTime().value())
        )
    ),
    gamma_(1.4),
    R_(287),
    As_(0),
    Ts_(0),
    interpolation_
    (
        interpolationTypeNames.getOrDefault
        (
            "interpolation", dict, interpolationType::cell
        )
    ),
    U_(readGasField<volVectorField>("U", dict)),
    T_(readGasField<volScalarField>("T", dict)),
    p_(readGasField<volScalarField>("p", dict)),
    rho_
    (
        IOobject("rhoGas", gasTime_, mesh, IOobject::NO_READ, IOobject::NO_WRITE),
        mesh,
        dimensionedScalar(dimDensity, Zero)
    ),
    mu_
    (
        IOobject("muGas", gasTime_, mesh, IOobject::NO_READ, IOobject::NO_WRITE),
        mesh,
        dimensionedScalar(dimDynamicViscosity, Zero)
    ),
    a_
    (
        IOobject("aGas", gasTime_, mesh, IOobject::NO_READ, IOobject::NO_WRITE),
        mesh,
        dimensionedScalar(dimVelocity, Zero)
    ),
    Omega_
    (
        IOobject("OmegaGas", gasTime_, mesh, IOobject::NO_READ, IOobject::NO_WRITE),
        0.5*fvc::curl(U_)
    )
{
    // Check the gas time exists at all (a clearer message than a missing U)
    readThermo(dict);

    if (gMin(T_.primitiveField()) <= 0 || gMin(p_.primitiveField()) <= 0)
    {
        FatalIOErrorInFunction(dict)
            << "gas field T or p of time " << gasTime_
            << " is not positive (min T " << gMin(T_.primitiveField())
            << ", min p " << gMin(p_.primitiveField()) << ")"
            << exit(FatalIOError);
    }

    IOobject rhoIo("rho", gasTime_, mesh, IOobject::MUST_READ, IOobject::NO_WRITE, false);
    if (rhoIo.typeHeaderOk<volScalarField>(true))
    {
        rho_ = volScalarField(rhoIo, mesh);
    }
    else
    {
        rho_ = p_/(dimensionedScalar("R", dimGasConstant, R_)*T_);
    }

    forAll(T_, celli)
    {
        mu_[celli] = mu(T_[celli]);
        a_[celli] = sqrt(gamma_*R_*T_[celli]);
    }
    mu_.correctBoundaryConditions();
    a_.correctBoundaryConditions();

    cellStates_.setSize(mesh.nCells());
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
    }

    Info<< "Frozen gas: time " << gasTime_ << ", gamma " << gamma_
        << ", R " << R_ << ", interpolation "
        << interpolationTypeNames[interpolation_] << nl
        << "    |U| max " << gMax(mag(U_.primitiveField())())
        << ", T " << gMin(T_.primitiveField()) << " .. "
        << gMax(T_.primitiveField()) << " K" << nl << endl;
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
    s.mu = mu(s.T);
    s.a = sqrt(gamma_*R_*s.T);
    return s;
}


// ************************************************************************* //
