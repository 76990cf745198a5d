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

#include "TargetError.H"
#include "WallStatistics.H"
#include "checkedRead.H"
#include "jsonObject.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<class CloudType>
Foam::TargetError<CloudType>::TargetError
(
    const dictionary& dict,
    CloudType& owner,
    const word& name
)
:
    CloudFunction<CloudType>(dict, owner, name),
    statisticsName_(dict.getOrDefault<word>("statistics", "wallStatistics")),
    thetaMax_(readChecked(dict, "thetaMax", allowedScalars(0, 180, true))),
    relative_(readChecked(dict, "relative", allowedScalars::open(0, 1))),
    maxRealisations_
    (
        readCheckedOrDefault
        (
            dict, "maxRealisations", 100, allowedLabels::above(1, true)
        )
    ),
    byRealisations_(false),
    minRealisations_
    (
        readCheckedOrDefault
        (
            dict, "minRealisations", 4, allowedLabels::above(2, true)
        )
    ),
    realisationSums_(),
    parcelError_(GREAT),
    realisations_(0),
    error_(GREAT),
    reached_(false),
    capped_(false),
    synced_(false)
{
    const word quantity(dict.get<word>("quantity"));
    if (quantity != "mean_dE_over_E")
    {
        FatalIOErrorInFunction(dict)
            << "entry quantity " << quantity << " unknown; allowed:"
            << " mean_dE_over_E (the wall statistics' mean Delta E_p/E_p"
            << " per theta bin)" << exit(FatalIOError);
    }

    byRealisations_ =
        readCheckedOrDefault
        (
            dict, "errorEstimate", "parcels", {"parcels", "realisations"}
        ) == "realisations";
    if (byRealisations_ && minRealisations_ > maxRealisations_)
    {
        FatalIOErrorInFunction(dict)
            << "entry minRealisations " << minRealisations_ << " is above"
            << " maxRealisations " << maxRealisations_
            << exit(FatalIOError);
    }
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

template<class CloudType>
const Foam::wallStatistics&
Foam::TargetError<CloudType>::statistics() const
{
    wordList names;
    for (const CloudFunction<CloudType>& f : this->owner().functions())
    {
        if (f.name() == statisticsName_)
        {
            const auto* ws = dynamic_cast<const WallStatistics<CloudType>*>(&f);
            if (ws)
            {
                return ws->statistics();
            }
        }
        if (isA<WallStatistics<CloudType>>(f))
        {
            names.append(f.name());
        }
    }
    FatalIOErrorInFunction(this->dict())
        << "entry statistics " << statisticsName_ << ": no wallStatistics"
        << " function of that name in cloudFunctions; the cloud has "
        << names << exit(FatalIOError);
    return NullObjectRef<wallStatistics>();
}


template<class CloudType>
Foam::scalar Foam::TargetError<CloudType>::realisationError
(
    const label nBins,
    label& worstBin
) const
{
    worstBin = -1;
    const label K = realisationSums_.size();
    if (K < minRealisations_)   // (>= 2: its allowed range)
    {
        return GREAT;
    }

    scalar worst = 0;
    const label n = realisationSums_[0].size()/2;
    for (label j = 0; j < n; ++j)
    {
        scalar Wt = 0, St = 0;
        for (const scalarList& r : realisationSums_)
        {
            Wt += r[2*j];
            St += r[2*j + 1];
        }
        scalar err = GREAT;
        if (Wt > 0 && mag(St) > VSMALL*Wt)
        {
            const scalar R = St/Wt;
            scalar d2 = 0;
            for (const scalarList& r : realisationSums_)
            {
                d2 += sqr(r[2*j + 1] - R*r[2*j]);
            }
            err = sqrt(K/(K - 1.0)*d2)/Wt/mag(R);
        }
        if (err > worst || worstBin < 0)
        {
            worst = err;
            worstBin = nBins > 0 ? j % nBins : -1;
        }
    }
    return worst;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class CloudType>
void Foam::TargetError<CloudType>::postEvolve()
{
    const wallStatistics& stats = statistics();
    if (!synced_)
    {
        // After a restart on other ranks only the master read the state
        Pstream::scatter(realisations_);
        Pstream::scatter(error_);
        Pstream::scatter(reached_);
        Pstream::scatter(capped_);
        Pstream::scatter(parcelError_);
        Pstream::scatter(realisationSums_);
        synced_ = true;
    }
    if (reached_ || capped_ || !this->owner().finished())
    {
        return;
    }

    ++realisations_;
    label bin = -1;
    parcelError_ = stats.maxRelativeError(thetaMax_, bin);
    error_ = parcelError_;

    if (byRealisations_)
    {
        // This realisation's own sums: the cumulative ones less the
        // earlier realisations'
        label nBins = 0;
        scalarList own(stats.energyLossSums(thetaMax_, nBins));
        for (const scalarList& r : realisationSums_)
        {
            forAll(own, i)
            {
                own[i] -= r[i];
            }
        }
        realisationSums_.append(own);
        error_ = realisationError(nBins, bin);
    }

    Info<< this->name() << ": realisation " << realisations_
        << " done, largest relative standard error of mean_dE_over_E up to"
        << " theta " << thetaMax_ << " deg";
    if (byRealisations_)
    {
        Info<< " (over the realisations)";
    }
    Info<< ": ";
    if (error_ < GREAT)
    {
        Info<< error_;
    }
    else if (byRealisations_ && realisations_ < minRealisations_)
    {
        Info<< "unknown before " << minRealisations_ << " realisations";
    }
    else
    {
        Info<< "unknown (fewer than two impacts)";
    }
    if (bin >= 0)
    {
        Info<< " (bin " << stats.bins().thetaMin(bin) << "-"
            << stats.bins().thetaMax(bin) << " deg)";
    }
    if (byRealisations_)
    {
        Info<< ", per parcel " << parcelError_;
    }
    Info<< ", target " << relative_ << endl;

    if (error_ <= relative_)
    {
        reached_ = true;
        Info<< this->name() << ": target reached after " << realisations_
            << " realisations" << endl;
    }
    else if (realisations_ >= maxRealisations_)
    {
        capped_ = true;
        WarningInFunction
            << this->name() << ": target " << relative_ << " NOT reached:"
            << " maxRealisations " << maxRealisations_ << " done, error "
            << error_ << endl;
    }
    else if (!this->owner().injection().newRealisation())
    {
        FatalIOErrorInFunction(this->dict())
            << "the injection model "
            << this->owner().injection().modelType()
            << " cannot start further realisations (cloudBlock and"
            << " patchInflow can)" << exit(FatalIOError);
    }
}


template<class CloudType>
void Foam::TargetError<CloudType>::write()
{
    const Time& runTime = this->owner().mesh().time();
    const bool atEnd =
        runTime.value() + 0.5*runTime.deltaTValue() > runTime.endTime().value();
    if (atEnd && !reached_ && !capped_)
    {
        WarningInFunction
            << this->name() << ": target " << relative_ << " NOT reached"
            << " by endTime " << runTime.endTime().value() << " ("
            << realisations_ << " realisations done, error "
            << error_ << ")" << endl;
    }
    if (!Pstream::master())
    {
        return;
    }

    jsonObject json;
    json.add("quantity", string("mean_dE_over_E"));
    json.add("theta_max_deg", thetaMax_);
    json.add("target_relative_error", relative_);
    json.add("relative_error", error_ < GREAT ? error_ : -1);
    json.add
    (
        "error_estimate",
        string(byRealisations_ ? "realisations" : "parcels")
    );
    json.add
    (
        "relative_error_parcels",
        parcelError_ < GREAT ? parcelError_ : -1
    );
    json.add("min_realisations", minRealisations_);
    json.add("realisations", realisations_);
    json.add("max_realisations", maxRealisations_);
    json.add("reached", reached_);
    json.add("capped", capped_);
    json.add("time", runTime.value());
    json.write(this->localPath() + ".json");
}


template<class CloudType>
void Foam::TargetError<CloudType>::writeState
(
    dictionary& dict,
    const bool total
) const
{
    dict.add("realisations", realisations_);
    dict.add("error", error_);
    dict.add("reached", reached_);
    dict.add("capped", capped_);
    dict.add("parcelError", parcelError_);
    if (byRealisations_)
    {
        dict.add("realisationSums", realisationSums_);
    }
}


template<class CloudType>
void Foam::TargetError<CloudType>::readState(const dictionary& dict)
{
    realisations_ = dict.get<label>("realisations");
    error_ = dict.get<scalar>("error");
    reached_ = dict.get<bool>("reached");
    capped_ = dict.get<bool>("capped");
    parcelError_ = dict.getOrDefault<scalar>("parcelError", error_);
    realisationSums_.clear();
    dict.readIfPresent("realisationSums", realisationSums_);
    if (byRealisations_ && realisationSums_.size() != realisations_)
    {
        FatalIOErrorInFunction(dict)
            << this->name() << ": errorEstimate realisations, but the state"
            << " holds the sums of " << realisationSums_.size() << " of the "
            << realisations_ << " realisations done (a run without them?):"
            << " the realisations' scatter is not known; start anew"
            << exit(FatalIOError);
    }
}


// ************************************************************************* //
