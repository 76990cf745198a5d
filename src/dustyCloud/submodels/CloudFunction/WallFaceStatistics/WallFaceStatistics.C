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

#include "WallFaceStatistics.H"
#include "thetaBins.H"
#include "unitConversion.H"
#include "surfaceFields.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

template<class CloudType>
const Foam::wordList Foam::WallFaceStatistics<CloudType>::sumNames
({
    "sumW", "sumW2", "sumWEin", "sumWdE", "sumWAlpha", "sumWAlpha2",
    "sumWSpeed", "sumWSpeed2", "sumWContacts", "sumWContacts2"
});


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<class CloudType>
Foam::WallFaceStatistics<CloudType>::WallFaceStatistics
(
    const dictionary& dict,
    CloudType& owner,
    const word& name
)
:
    CloudFunction<CloudType>(dict, owner, name),
    patches_(),
    sampled_(owner.mesh().boundaryMesh().size(), false),
    sums_(owner.mesh(), name, sumNames),
    startTime_(owner.mesh().time().startTime().value())
{
    patches_ = thetaBins::selectPatches(owner.mesh().boundaryMesh(), dict);
    for (const label patchi : patches_)
    {
        sampled_[patchi] = true;
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class CloudType>
void Foam::WallFaceStatistics<CloudType>::wallImpact
(
    const typename CloudType::parcelType& p,
    const label patchi,
    const vector& nw,
    const wallImpactResult& r
)
{
    if (!sampled_[patchi])
    {
        return;
    }

    const label facei =
        this->owner_.mesh().boundaryMesh()[patchi].whichFace(p.face());
    const scalar w = p.nParticle();
    const scalar speed = mag(r.Uin);
    const scalar alpha =
        speed > VSMALL ? radToDeg(asin(min(1.0, (r.Uin & nw)/speed))) : 0;

    const scalar add[NSUMS] =
    {
        w, w*w, w*r.Ein, w*(r.Ein - r.Eout), w*alpha, w*sqr(alpha),
        w*speed, w*sqr(speed), w*r.nContacts, w*sqr(scalar(r.nContacts))
    };
    for (label i = 0; i < NSUMS; ++i)
    {
        sums_.add(i, patchi, facei, add[i]);
    }
}


template<class CloudType>
void Foam::WallFaceStatistics<CloudType>::writeMean
(
    const word& field,
    const label wq,
    const label wq2
) const
{
    tmp<volScalarField> tMean(sums_.newField(field, dimless));
    tmp<volScalarField> tErr(sums_.newField(field + "StdErr", dimless));
    for (const label patchi : patches_)
    {
        const scalarField& w = sums_.sum(W, patchi);
        const scalarField& w2 = sums_.sum(W2, patchi);
        const scalarField& q = sums_.sum(wq, patchi);
        const scalarField& q2 = sums_.sum(wq2, patchi);
        scalarField& mean = tMean.ref().boundaryFieldRef()[patchi];
        scalarField& err = tErr.ref().boundaryFieldRef()[patchi];
        forAll(w, facei)
        {
            if (w[facei] <= 0)
            {
                continue;
            }
            mean[facei] = q[facei]/w[facei];
            const scalar nEff = sqr(w[facei])/w2[facei];
            const scalar var = max(q2[facei]/w[facei] - sqr(mean[facei]), 0);
            err[facei] = nEff > 1 ? sqrt(var/(nEff - 1)) : 0;
        }
    }
    tMean().write();
    tErr().write();
}


template<class CloudType>
void Foam::WallFaceStatistics<CloudType>::write()
{
    const fvMesh& mesh = this->owner_.mesh();
    const scalar duration =
        mesh.time().value() - returnReduce(startTime_, minOp<scalar>());

    // Rates per unit area and time
    const wordList rates
    ({
        "impactRate", "impactRateStdErr", "incomingEnergyFlux",
        "lostEnergyFlux"
    });
    forAll(rates, k)
    {
        tmp<volScalarField> tf(sums_.newField(rates[k], dimless));
        for (const label patchi : patches_)
        {
            const scalarField& area = mesh.magSf().boundaryField()[patchi];
            scalarField s(sums_.sum(k == 2 ? WEIN : k == 3 ? WDE : W, patchi));
            if (k == 1)
            {
                s = sqrt(sums_.sum(W2, patchi));
            }
            tf.ref().boundaryFieldRef()[patchi] =
                (duration > 0 ? 1/duration : 0)*s/area;
        }
        tf().write();
    }

    writeMean("meanImpactAngle", WALPHA, WALPHA2);
    writeMean("meanImpactSpeed", WSPEED, WSPEED2);
    writeMean("meanContacts", WCONTACTS, WCONTACTS2);
    sums_.write();
}


// ************************************************************************* //
