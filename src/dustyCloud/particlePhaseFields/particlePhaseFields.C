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

#include "particlePhaseFields.H"
#include "IOdictionary.H"
#include "checkedRead.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::tmp<Foam::volScalarField> Foam::particlePhaseFields::newScalar
(
    const word& name,
    const dimensionSet& dims
) const
{
    return tmp<volScalarField>::New
    (
        IOobject
        (
            name, mesh_.time().timeName(), mesh_,
            IOobject::READ_IF_PRESENT, IOobject::NO_WRITE, false
        ),
        mesh_,
        dimensionedScalar(dims, Zero)
    );
}


Foam::tmp<Foam::volVectorField> Foam::particlePhaseFields::newVector
(
    const word& name,
    const dimensionSet& dims
) const
{
    return tmp<volVectorField>::New
    (
        IOobject
        (
            name, mesh_.time().timeName(), mesh_,
            IOobject::READ_IF_PRESENT, IOobject::NO_WRITE, false
        ),
        mesh_,
        dimensioned<vector>(dims, Zero)
    );
}


void Foam::particlePhaseFields::checkRestartSum
(
    const regIOobject& sum,
    const word& typeName
) const
{
    IOobject io(sum.name(), mesh_.time().timeName(), mesh_);
    if (!io.typeHeaderOk<volScalarField>(false) && !io.typeHeaderOk<volVectorField>(false))
    {
        FatalErrorInFunction
            << "particlePhaseFields of cloud " << cloudName_ << ": the restart"
            << " time " << mesh_.time().timeName() << " holds "
            << nSamples_ << " averaged samples (uniform/" << cloudName_
            << "PhaseSamples) but not the running sum " << sum.name()
            << " (" << typeName << "): written by an earlier version?"
            << " Restart from a time that has every phaseSums* field, or"
            << " start the averages anew (averagingStart after the restart"
            << " time, and remove uniform/" << cloudName_ << "PhaseSamples)"
            << exit(FatalError);
    }
}


void Foam::particlePhaseFields::writeFields
(
    const word& suffix,
    const scalarField& w,
    const scalarField& wV,
    const scalarField& wm,
    const scalarField& wmUU,
    const vectorField& wmU,
    const vectorField& wU,
    const scalar nSamples
) const
{
    const word t(mesh_.time().timeName());
    auto make = [&](const word& n, const dimensionSet& d)
    {
        return volScalarField
        (
            IOobject(n + suffix, t, mesh_, IOobject::NO_READ, IOobject::NO_WRITE, false),
            mesh_,
            dimensionedScalar(d, Zero)
        );
    };

    volScalarField np(make("n_p", dimless/dimVolume));
    volScalarField alphap(make("alpha_p", dimless));
    volScalarField ep(make("e_p", dimVelocity*dimVelocity));
    auto makeVector = [&](const word& n)
    {
        return volVectorField
        (
            IOobject(n + suffix, t, mesh_, IOobject::NO_READ, IOobject::NO_WRITE, false),
            mesh_,
            dimensioned<vector>(dimVelocity, Zero)
        );
    };
    volVectorField wp(makeVector("w_p"));
    volVectorField wpNumber(makeVector("w_pNumber"));

    const scalar scale = nSamples > 0 ? 1/nSamples : 0;
    const scalarField& V = mesh_.V();
    forAll(np, celli)
    {
        np[celli] = scale*w[celli]/V[celli];
        alphap[celli] = scale*wV[celli]/V[celli];
        if (w[celli] > 0)
        {
            wpNumber[celli] = wU[celli]/w[celli];
        }
        if (wm[celli] > 0)
        {
            wp[celli] = wmU[celli]/wm[celli];
            ep[celli] =
                max(0.5*(wmUU[celli]/wm[celli] - magSqr(wp[celli])), 0);
        }
    }

    np.write();
    alphap.write();
    wp.write();
    wpNumber.write();
    ep.write();
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::particlePhaseFields::particlePhaseFields
(
    const fvMesh& mesh,
    const word& cloudName,
    const dictionary& dict
)
:
    mesh_(mesh),
    cloudName_(cloudName),
    averagingStart_
    (
        readCheckedOrDefault
        (
            dict, "averagingStart", scalar(0), allowedScalars::nonNegative()
        )
    ),
    sumW_(newScalar("phaseSumsW", dimless)),
    sumWV_(newScalar("phaseSumsWV", dimVolume)),
    sumWM_(newScalar("phaseSumsWM", dimMass)),
    sumWMUU_(newScalar("phaseSumsWMUU", dimEnergy)),
    sumWMU_(newVector("phaseSumsWMU", dimMass*dimVelocity)),
    sumWU_(newVector("phaseSumsWU", dimVelocity)),
    nSamples_(0)
{
    IOdictionary samples
    (
        IOobject
        (
            cloudName + "PhaseSamples", mesh.time().timeName(), "uniform",
            mesh, IOobject::READ_IF_PRESENT, IOobject::NO_WRITE, false
        )
    );
    nSamples_ = samples.getOrDefault<scalar>("nSamples", 0);

    // A restart must find every running sum of the averages it continues
    if (nSamples_ > 0)
    {
        for (const regIOobject* f : {&sumW_, &sumWV_, &sumWM_, &sumWMUU_})
        {
            checkRestartSum(*f, volScalarField::typeName);
        }
        for (const regIOobject* f : {&sumWMU_, &sumWU_})
        {
            checkRestartSum(*f, volVectorField::typeName);
        }
    }
}


// ************************************************************************* //
