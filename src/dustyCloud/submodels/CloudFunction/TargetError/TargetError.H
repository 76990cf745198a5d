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

Class
    Foam::TargetError

Description
    Cloud function: run until a requested statistical error. Each time the
    cloud has gone (the injection finished, no parcel left), the largest
    relative standard error of the per-bin mean of Delta E_p/E_p (the wall
    statistics of sect. 7, Fig. 10; the wallStatistics function named by
    statistics) over the theta bins up to thetaMax is compared with
    relative: above it, the injection starts a further independent
    realisation of the cloud (the same scenario with new random streams,
    from the current time); at or below it, the run ends (with
    stopWhenFinished). maxRealisations caps the realisations, endTime the
    time: a run that stops before the target says so with a warning.

    The reached error, the realisations and the verdict are written to
    postProcessing/<name>.json at every write time. The realisations are
    independent: realisation k draws candidate i from stream (seed, i, k)
    and numbers it k nParcels + i, so the statistics of k realisations are
    those of one cloud of k nParcels parcels injected in k passes.

    errorEstimate chooses the standard error:
    - parcels (default): that of the wall statistics, from the scatter of
      the impacts as if independent;
    - realisations: from the scatter of the realisations' own per-bin
      means, the ratio estimator over K independent realisations,
      \f[
          \sigma^2(\hat R) = \frac{K}{K - 1}
              \frac{\sum_k (S_k - \hat R W_k)^2}{(\sum_k W_k)^2},
          \qquad \hat R = \frac{\sum_k S_k}{\sum_k W_k}
      \f]
      (W_k, S_k: realisation k's weight and weighted Delta E_p/E_p in the
      bin), judged from minRealisations on. It is right also where the
      parcels of a realisation are not independent: with stratified start
      positions (cloudBlock/patchInflow positionSampling stratified) the
      per-parcel error overstates the true one (2.2-fold for 10 um spheres
      on the cylinder, little for a shape mixture), so the target is
      reached with fewer parcels. Both errors are written.

Usage
    \verbatim
    cloudFunctions
    {
        targetError
        {
            type            targetError;
            statistics      wallStatistics; // the wallStatistics function
            quantity        mean_dE_over_E; // the one supported
            thetaMax        60;             // [deg], bins up to it
            relative        0.02;           // relative standard error
            maxRealisations 100;            // cap
            errorEstimate   parcels;        // optional: parcels |
                                            // realisations
            minRealisations 4;              // optional (realisations):
                                            // judged from these on, >= 2
        }
    }
    \endverbatim

SourceFiles
    TargetError.C

\*---------------------------------------------------------------------------*/

#ifndef TargetError_H
#define TargetError_H

#include "CloudFunction.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class wallStatistics;

/*---------------------------------------------------------------------------*\
                         Class TargetError Declaration
\*---------------------------------------------------------------------------*/

template<class CloudType>
class TargetError
:
    public CloudFunction<CloudType>
{
    // Private Data

        //- The wallStatistics function whose bins are watched
        const word statisticsName_;

        const scalar thetaMax_;
        const scalar relative_;
        const label maxRealisations_;

        //- The error from the realisations' scatter (errorEstimate
        //  realisations), not the parcels'
        bool byRealisations_;
        label minRealisations_;

        //- Each realisation's own sums of energyLossSums (errorEstimate
        //  realisations): the differences of the cumulative ones
        List<scalarList> realisationSums_;

        //- The per-parcel error after the last completed realisation
        scalar parcelError_;

        //- Realisations completed
        label realisations_;

        //- The largest relative error after the last completed one
        scalar error_;

        //- Target reached; cap reached
        bool reached_;
        bool capped_;

        //- The state is the same on every rank (see postEvolve)
        bool synced_;


    // Private Member Functions

        const wallStatistics& statistics() const;

        //- The largest relative standard error over the bins from the
        //  realisations' scatter (GREAT while unknown), and that bin
        scalar realisationError(const label nBins, label& worstBin) const;


public:

    //- Runtime type information
    TypeName("targetError");


    // Constructors

        TargetError
        (
            const dictionary& dict,
            CloudType& owner,
            const word& name
        );


    // Member Functions

        virtual bool hasState() const { return true; }

        virtual void postEvolve();

        virtual void write();

        virtual void writeState(dictionary& dict, const bool total) const;

        virtual void readState(const dictionary& dict);
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "TargetError.C"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
