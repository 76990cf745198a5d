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

#include "Erosion.H"
#include "OFstream.H"
#include "OSspecific.H"
#include "surfaceFields.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<class CloudType>
Foam::Erosion<CloudType>::Erosion
(
    const dictionary& dict,
    CloudType& owner,
    const word& name
)
:
    CloudFunction<CloudType>(dict, owner, name),
    model_(erosionModel::New(dict)),
    bins_(owner.mesh(), dict),
    sums_(bins_.patches().size(), scalarList(3*bins_.nBins(), Zero)),
    faceSums_(owner.mesh(), name, wordList({"mass"})),
    startTime_(owner.mesh().time().startTime().value())
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class CloudType>
void Foam::Erosion<CloudType>::wallImpact
(
    const typename CloudType::parcelType& p,
    const label patchi,
    const vector& nw,
    const wallImpactResult& r
)
{
    const label slot = bins_.slot(patchi);
    if (slot < 0)
    {
        return;
    }

    const scalar speed = mag(r.Uin);
    if (speed < VSMALL)
    {
        return;
    }
    const scalar alpha = asin(min(1.0, (r.Uin & nw)/speed));
    const scalar e = r.mass*model_->massRatio(speed, alpha, 2*p.rEq());
    const scalar w = p.nParticle();

    scalar* s = &sums_[slot][3*bins_.bin(p.position())];
    s[0] += w;
    s[1] += w*e;
    s[2] += sqr(w*e);

    const polyPatch& pp = this->owner_.mesh().boundaryMesh()[patchi];
    faceSums_.add(0, patchi, pp.whichFace(p.face()), w*e);
}


template<class CloudType>
void Foam::Erosion<CloudType>::write()
{
    const fvMesh& mesh = this->owner_.mesh();
    const Time& runTime = mesh.time();
    // The master holds the first run's start time after a restart on other
    // ranks; the others their own (later) one
    const scalar duration =
        runTime.value() - returnReduce(startTime_, minOp<scalar>());
    const scalar rho = model_->wallDensity();
    // kg/(m^2 s) -> um/h
    const scalar toRecession = 1e6*3600/rho;

    // Face fields
    tmp<volScalarField> tRate(faceSums_.newField("rate", dimless));
    tmp<volScalarField> tRecession(faceSums_.newField("recession", dimless));
    for (const label patchi : bins_.patches())
    {
        const scalarField& m = faceSums_.sum(0, patchi);
        const scalarField& area = mesh.magSf().boundaryField()[patchi];
        scalarField& rate = tRate.ref().boundaryFieldRef()[patchi];
        rate = (duration > 0 ? 1/duration : 0)*m/area;
        tRecession.ref().boundaryFieldRef()[patchi] = toRecession*rate;
    }
    faceSums_.write();
    tRate().write();
    tRecession().write();

    // Theta bins
    forAll(bins_.patches(), slot)
    {
        const polyPatch& pp = mesh.boundaryMesh()[bins_.patches()[slot]];
        const scalarList areas(bins_.binAreas(pp));
        scalarList s(sums_[slot]);
        Pstream::listCombineGather(s, plusEqOp<scalar>());
        if (!Pstream::master())
        {
            continue;
        }

        const fileName dir(this->localPath()/runTime.timeName());
        mkDir(dir);
        OFstream os(dir/pp.name() + ".csv");
        os.precision(10);
        os  << "theta_deg,theta_min_deg,theta_max_deg,wall_area_m2,particles,"
            << "eroded_mass_kg,stderr_eroded_mass_kg,rate_kg_m2_s,"
            << "stderr_rate_kg_m2_s,recession_um_h" << nl;
        for (label bin = 0; bin < bins_.nBins(); ++bin)
        {
            const scalar* b = &s[3*bin];
            const scalar per =
                areas[bin] > 0 && duration > 0 ? 1/(areas[bin]*duration) : 0;
            const scalar t0 = bins_.thetaMin(bin), t1 = bins_.thetaMax(bin);
            os  << 0.5*(t0 + t1) << ',' << t0 << ',' << t1 << ','
                << areas[bin] << ',' << b[0] << ',' << b[1] << ','
                << sqrt(b[2]) << ',' << b[1]*per << ',' << sqrt(b[2])*per
                << ',' << b[1]*per*toRecession << nl;
        }
    }
}


template<class CloudType>
void Foam::Erosion<CloudType>::writeState
(
    dictionary& dict,
    const bool total
) const
{
    dict.add("startTime", startTime_);
    forAll(bins_.patches(), slot)
    {
        scalarList s(sums_[slot]);
        if (total)
        {
            Pstream::listCombineGather(s, plusEqOp<scalar>());
            Pstream::listCombineScatter(s);
        }
        dict.add
        (
            this->owner_.mesh().boundaryMesh()[bins_.patches()[slot]].name(),
            s
        );
    }
}


template<class CloudType>
void Foam::Erosion<CloudType>::readState(const dictionary& dict)
{
    startTime_ = dict.get<scalar>("startTime");
    forAll(bins_.patches(), slot)
    {
        const word& name =
            this->owner_.mesh().boundaryMesh()[bins_.patches()[slot]].name();
        const scalarList s(dict.get<scalarList>(name));
        if (s.size() != sums_[slot].size())
        {
            FatalIOErrorInFunction(dict)
                << "erosion sums of patch " << name << " were written with"
                << " another binWidth" << exit(FatalIOError);
        }
        sums_[slot] = s;
    }
}


// ************************************************************************* //
