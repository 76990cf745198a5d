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

Description
    The frozen gas of dustyParcelFoam: the fields of the time directory
    gasTime (entry of frozenGas in the cloud's properties; default the start
    time) with the gas thermo built the standard way (psiThermo of
    constant/thermophysicalProperties), handed to the cloud as
    frozenGas. The run's time is set to gasTime while they are read and
    back to the start time after; the thermo's fields are never written
    (the particle case's written times link the gas of 0/ instead).

\*---------------------------------------------------------------------------*/

const IOdictionary cloudProperties
(
    IOobject
    (
        cloudName + "Properties",
        runTime.constant(),
        mesh,
        IOobject::MUST_READ,
        IOobject::NO_WRITE,
        false
    )
);
const dictionary& frozenGasDict = cloudProperties.subOrEmptyDict("frozenGas");
const word gasTimeName(frozenGas::gasTimeName(runTime, frozenGasDict));

const instant startInstant(runTime.value(), runTime.timeName());
const label startIndex = runTime.timeIndex();
runTime.setTime(instant(gasTimeName), startIndex);

// A missing gas field: named, with the entry that chose the time
for (const word& name : wordList({"U", "T", "p"}))
{
    IOobject io
    (
        name, runTime.timeName(), mesh, IOobject::MUST_READ,
        IOobject::NO_WRITE, false
    );
    if (!io.typeHeaderOk<regIOobject>(false))
    {
        FatalIOErrorInFunction(frozenGasDict)
            << "gas field " << name << " not found in time directory "
            << gasTimeName << " (entry gasTime of " << frozenGasDict.name()
            << ")" << nl << "    copy the gas solution into the particle"
            << " case first" << exit(FatalIOError);
    }
}

// T and p positive before the thermo sees them (it aborts on T <= 0)
for (const word& name : wordList({"T", "p"}))
{
    const volScalarField f
    (
        IOobject
        (
            name, runTime.timeName(), mesh, IOobject::MUST_READ,
            IOobject::NO_WRITE, false
        ),
        mesh
    );
    if (gMin(f.primitiveField()) <= 0)
    {
        FatalIOErrorInFunction(frozenGasDict)
            << "gas field " << name << " of time " << gasTimeName
            << " is not positive (min " << gMin(f.primitiveField()) << ")"
            << exit(FatalIOError);
    }
}

autoPtr<psiThermo> pThermo(psiThermo::New(mesh));
psiThermo& thermo = pThermo();
thermo.T().writeOpt() = IOobject::NO_WRITE;
thermo.p().writeOpt() = IOobject::NO_WRITE;
thermo.he().writeOpt() = IOobject::NO_WRITE;

const volVectorField U
(
    IOobject
    (
        "U", runTime.timeName(), mesh, IOobject::MUST_READ,
        IOobject::NO_WRITE, false
    ),
    mesh
);

// The gas solver's density where written, else the thermo's p psi
const volScalarField rhoGas
(
    IOobject
    (
        "rho", runTime.timeName(), mesh, IOobject::READ_IF_PRESENT,
        IOobject::NO_WRITE, false
    ),
    thermo.rho()
);

const volScalarField muGas("muGas", thermo.mu());

// Speed of sound of the perfect gas, a = sqrt(gamma R T), R = RR/W
const volScalarField gammaGas("gammaGas", thermo.gamma());
volScalarField aGas
(
    IOobject
    (
        "aGas", runTime.timeName(), mesh, IOobject::NO_READ,
        IOobject::NO_WRITE, false
    ),
    mesh,
    dimensionedScalar(dimVelocity, Zero)
);
{
    const volScalarField W(thermo.W());
    const scalarField& T = thermo.T().primitiveField();
    forAll(aGas, celli)
    {
        const scalar R = constant::thermodynamic::RR/W[celli];
        aGas[celli] = Foam::sqrt(gammaGas[celli]*R*T[celli]);
    }
    aGas.correctBoundaryConditions();
}

// The drag's gamma (unless its dictionary gives one): the gas's, or its
// mean where it varies
const scalar gammaMin = gMin(gammaGas.primitiveField());
const scalar gammaMax = gMax(gammaGas.primitiveField());
const scalar gamma =
    gammaMax == gammaMin ? gammaMax : gAverage(gammaGas.primitiveField());
if (gammaMax - gammaMin > 1e-9*gamma)
{
    WarningInFunction
        << "gamma of the gas varies (" << gammaMin << " .. " << gammaMax
        << "): the drag takes its mean " << gamma << " unless the drag"
        << " dictionary gives one" << endl;
}

runTime.setTime(startInstant, startIndex);

const frozenGas gas
(
    frozenGasDict, U, thermo.T(), thermo.p(), rhoGas, muGas, aGas, gamma
);


// ************************************************************************* //
