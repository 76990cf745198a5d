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


void Foam::particlePhaseFields::writeFields
(
    const word& suffix,
    const scalarField& w,
    const scalarField& wV,
    const scalarField& wm,
    const scalarField& wmUU,
    const vectorField& wmU,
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
    volVectorField wp
    (
        IOobject("w_p" + suffix, t, mesh_, IOobject::NO_READ, IOobject::NO_WRITE, false),
        mesh_,
        dimensioned<vector>(dimVelocity, Zero)
    );

    const scalar scale = nSamples > 0 ? 1/nSamples : 0;
    const scalarField& V = mesh_.V();
    forAll(np, celli)
    {
        np[celli] = scale*w[celli]/V[celli];
        alphap[celli] = scale*wV[celli]/V[celli];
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
    averagingStart_(dict.getOrDefault<scalar>("averagingStart", 0)),
    sumW_(newScalar("phaseSumsW", dimless)),
    sumWV_(newScalar("phaseSumsWV", dimVolume)),
    sumWM_(newScalar("phaseSumsWM", dimMass)),
    sumWMUU_(newScalar("phaseSumsWMUU", dimEnergy)),
    sumWMU_(newVector("phaseSumsWMU", dimMass*dimVelocity)),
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
}


// ************************************************************************* //
