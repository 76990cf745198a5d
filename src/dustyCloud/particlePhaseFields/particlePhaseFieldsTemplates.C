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

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class CloudType>
void Foam::particlePhaseFields::accumulate
(
    const CloudType& cloud,
    scalarField& w,
    scalarField& wV,
    scalarField& wm,
    scalarField& wmUU,
    vectorField& wmU,
    vectorField& wU
)
{
    for (const typename CloudType::parcelType& p : cloud)
    {
        const label celli = p.cell();
        const scalar r = p.rEq();
        const scalar Vp = constant::mathematical::pi*4.0/3.0*r*r*r;
        const scalar m = p.rho()*Vp;
        const scalar n = p.nParticle();
        w[celli] += n;
        wV[celli] += n*Vp;
        wm[celli] += n*m;
        wmUU[celli] += n*m*magSqr(p.U());
        wmU[celli] += n*m*p.U();
        wU[celli] += n*p.U();
    }
}


template<class CloudType>
void Foam::particlePhaseFields::sample
(
    const CloudType& cloud,
    const scalar time
)
{
    if (time < averagingStart_)
    {
        return;
    }

    scalarField& w = sumW_.primitiveFieldRef();
    scalarField& wV = sumWV_.primitiveFieldRef();
    scalarField& wm = sumWM_.primitiveFieldRef();
    scalarField& wmUU = sumWMUU_.primitiveFieldRef();
    vectorField& wmU = sumWMU_.primitiveFieldRef();
    vectorField& wU = sumWU_.primitiveFieldRef();

    accumulate(cloud, w, wV, wm, wmUU, wmU, wU);
    nSamples_ += 1;
}


template<class CloudType>
void Foam::particlePhaseFields::write(const CloudType& cloud) const
{
    // Instantaneous fields of the current parcels
    const label nCells = mesh_.nCells();
    scalarField w(nCells, Zero), wV(nCells, Zero), wm(nCells, Zero);
    scalarField wmUU(nCells, Zero);
    vectorField wmU(nCells, Zero), wU(nCells, Zero);
    accumulate(cloud, w, wV, wm, wmUU, wmU, wU);
    writeFields("", w, wV, wm, wmUU, wmU, wU, 1);

    // Averages over the window
    writeFields
    (
        "Mean",
        sumW_.primitiveField(), sumWV_.primitiveField(),
        sumWM_.primitiveField(), sumWMUU_.primitiveField(),
        sumWMU_.primitiveField(), sumWU_.primitiveField(), nSamples_
    );

    // Running sums for a restart
    const word t(mesh_.time().timeName());
    for (const volScalarField* f : {&sumW_, &sumWV_, &sumWM_, &sumWMUU_})
    {
        volScalarField g(IOobject(f->name(), t, mesh_), *f);
        g.write();
    }
    for (const volVectorField* f : {&sumWMU_, &sumWU_})
    {
        volVectorField g(IOobject(f->name(), t, mesh_), *f);
        g.write();
    }

    IOdictionary samples
    (
        IOobject
        (
            cloudName_ + "PhaseSamples", t, "uniform", mesh_,
            IOobject::NO_READ, IOobject::NO_WRITE, false
        )
    );
    samples.add("nSamples", nSamples_);
    samples.regIOobject::write();
}


// ************************************************************************* //
