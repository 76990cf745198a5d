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

#include "MaxwellianBoxInjection.H"
#include "checkedRead.H"
#include "serialCellIndex.H"
#include "particleShape.H"
#include "mathematicalConstants.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

template<class CloudType>
void Foam::MaxwellianBoxInjection<CloudType>::addParcel
(
    const point& x,
    const label celli,
    const scalar w,
    Random& rnd
)
{
    CloudType& cloud = this->owner();
    const scalar r = 0.5*d_;
    const scalar m = density_*constant::mathematical::pi*4.0/3.0*r*r*r;
    const scalar I = 0.4*m*r*r;
    const scalar su = sqrt(Ttr_/m);
    const scalar so = sqrt(Trot_/I);

    vector U(U0_);
    vector omega(Zero);
    for (direction c = 0; c < vector::nComponents; ++c)
    {
        U[c] += su*rnd.GaussNormal<scalar>();
    }
    for (direction c = 0; c < vector::nComponents; ++c)
    {
        omega[c] = so*rnd.GaussNormal<scalar>();
    }

    cloud.addParcel
    (
        new typename CloudType::parcelType
        (
            cloud.mesh(), x, celli, U, omega, quaternion::I,
            vector(r, r, r), density_, r, w,
            static_cast<label>(particleShape::shapeType::sphere)
        )
    );
}


template<class CloudType>
void Foam::MaxwellianBoxInjection<CloudType>::injectGlobal()
{
    const fvMesh& mesh = this->owner().mesh();

    const boundBox bb(mesh.points(), true);
    const boundBox localBb(mesh.points(), false);
    const bool twoD = mesh.nSolutionD() == 2;
    const scalar zMid = 0.5*(bb.min().z() + bb.max().z());
    const scalar Vmesh = gSum(mesh.V());

    // Weight factors first (the same on every rank): sum(w) = n V exactly
    scalarField f(nParcels_, 1.0);
    if (weightSpread_ > 0)
    {
        forAll(f, i)
        {
            Random rnd(label((seed_*2654435761u + i*40503u + 7u) % 2147483647u));
            f[i] = 1 + weightSpread_*(2*rnd.sample01<scalar>() - 1);
        }
    }
    const scalar w0 = numberDensity_*Vmesh/sum(f);

    label nFound = 0;
    for (label i = 0; i < nParcels_; ++i)
    {
        Random rnd(label((seed_*2654435761u + i*40503u) % 2147483647u));
        point x
        (
            bb.min().x() + bb.span().x()*rnd.sample01<scalar>(),
            bb.min().y() + bb.span().y()*rnd.sample01<scalar>(),
            bb.min().z() + bb.span().z()*rnd.sample01<scalar>()
        );
        if (twoD)
        {
            x.z() = zMid;
        }
        if (!localBb.contains(x))
        {
            continue;
        }
        const label celli = mesh.findCell(x);
        if (celli < 0)
        {
            continue;
        }
        ++nFound;
        addParcel(x, celli, w0*f[i], rnd);
    }

    const label nFoundTotal = returnReduce(nFound, sumOp<label>());
    if (nFoundTotal != nParcels_)
    {
        FatalErrorInFunction
            << nFoundTotal << " of " << nParcels_ << " parcels inside the"
            << " mesh: nParcels needs a box-shaped mesh (or use"
            << " parcelsPerCell)" << exit(FatalError);
    }

    Info<< "maxwellianBox: " << nFoundTotal << " parcels, "
        << w0 << " particles per parcel (mean), n = " << numberDensity_
        << " 1/m^3 in V = " << Vmesh << " m^3" << endl;
}


template<class CloudType>
void Foam::MaxwellianBoxInjection<CloudType>::injectPerCell()
{
    const fvMesh& mesh = this->owner().mesh();
    const bool twoD = mesh.nSolutionD() == 2;
    const label K = parcelsPerCell_;
    scalarField f(K);

    // Each cell's stream keyed by its undecomposed index (the same parcels
    // on any number of ranks; no two cells of a decomposed case alike)
    const labelList streamCell(serialCellIndex(mesh));

    forAll(mesh.cells(), celli)
    {
        const boundBox cb(mesh.cells()[celli].points(mesh.faces(), mesh.points()), false);
        const label key = streamCell[celli];
        Random rnd(label((seed_*2654435761u + key*40503u) % 2147483647u));

        for (label k = 0; k < K; ++k)
        {
            f[k] = 1 + weightSpread_*(2*rnd.sample01<scalar>() - 1);
        }
        const scalar w0 = numberDensity_*mesh.V()[celli]/sum(f);

        for (label k = 0; k < K; ++k)
        {
            point x(mesh.C()[celli]);
            for (label attempt = 0; attempt < 100; ++attempt)
            {
                const point y
                (
                    cb.min().x() + cb.span().x()*rnd.sample01<scalar>(),
                    cb.min().y() + cb.span().y()*rnd.sample01<scalar>(),
                    twoD
                  ? mesh.C()[celli].z()
                  : cb.min().z() + cb.span().z()*rnd.sample01<scalar>()
                );
                if (mesh.pointInCell(y, celli))
                {
                    x = y;
                    break;
                }
            }
            addParcel(x, celli, w0*f[k], rnd);
        }
    }

    Info<< "maxwellianBox: " << returnReduce(mesh.nCells()*K, sumOp<label>())
        << " parcels (" << K << " per cell)" << endl;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<class CloudType>
Foam::MaxwellianBoxInjection<CloudType>::MaxwellianBoxInjection
(
    const dictionary& dict,
    CloudType& cloud
)
:
    DustyInjectionModel<CloudType>(dict, cloud, typeName),
    SOI_(this->coeffDict().template getOrDefault<scalar>("SOI", 0)),
    numberDensity_
    (
        readChecked
        (
            this->coeffDict(), "numberDensity", allowedScalars::positive()
        )
    ),
    nParcels_
    (
        readCheckedOrDefault
        (
            this->coeffDict(), "nParcels", 0, allowedLabels::nonNegative()
        )
    ),
    parcelsPerCell_
    (
        readCheckedOrDefault
        (
            this->coeffDict(), "parcelsPerCell", 0, allowedLabels::nonNegative()
        )
    ),
    weightSpread_
    (
        readCheckedOrDefault
        (
            this->coeffDict(), "weightSpread", 0,
            allowedScalars(0, 1, false, true)
        )
    ),
    density_
    (
        readChecked(this->coeffDict(), "density", allowedScalars::positive())
    ),
    d_(readChecked(this->coeffDict(), "d", allowedScalars::positive())),
    U0_(this->coeffDict().template getOrDefault<vector>("U", Zero)),
    Ttr_(readChecked(this->coeffDict(), "Ttr", allowedScalars::positive())),
    Trot_
    (
        readCheckedOrDefault
        (
            this->coeffDict(), "Trot", 0, allowedScalars::nonNegative()
        )
    ),
    seed_
    (
        readCheckedOrDefault
        (
            this->coeffDict(), "seed", 1, allowedLabels::nonNegative()
        )
    ),
    injected_(false)
{
    const dictionary& coeffs = this->coeffDict();

    if ((nParcels_ > 0) == (parcelsPerCell_ > 0))
    {
        FatalIOErrorInFunction(coeffs)
            << "give exactly one of the entries nParcels (>= 1) and"
            << " parcelsPerCell (>= 1); read nParcels " << nParcels_
            << ", parcelsPerCell " << parcelsPerCell_ << exit(FatalIOError);
    }

    injected_ =
        this->template getBaseProperty<bool>("injected", false);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class CloudType>
void Foam::MaxwellianBoxInjection<CloudType>::inject()
{
    const Time& runTime = this->owner().mesh().time();

    if (injected_ || runTime.value() + 0.5*runTime.deltaTValue() < SOI_)
    {
        return;
    }

    if (nParcels_ > 0)
    {
        injectGlobal();
    }
    else
    {
        injectPerCell();
    }

    injected_ = true;
    this->setBaseProperty("injected", true);
}


// ************************************************************************* //
