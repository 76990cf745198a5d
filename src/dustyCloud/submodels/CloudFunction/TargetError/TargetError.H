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
