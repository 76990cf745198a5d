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
    Foam::WallFaceStatistics

Description
    Cloud function: the wall statistics per wall face, as fields on the
    body for ParaView and pyvista (any body: no centre or angle needed).
    From every impact's record (wallImpactResult; weights w = real
    particles per parcel), over the time T since the sampling began and
    the face area A, written in every written time as <name>_<field>:
    - impactRate [1/(m^2 s)] = sum w/(A T), and impactRateStdErr
      = sqrt(sum w^2)/(A T);
    - incomingEnergyFlux, lostEnergyFlux [W/m^2]: sum w E_in/(A T),
      sum w (E_in - E_out)/(A T) (E: kinetic energy with rotation, the
      Delta E_p of sect. 7 of Tsirkunov, Romanyuk & Panfilov);
    - meanImpactAngle [deg] (90: normal), meanImpactSpeed [m/s],
      meanContacts (contacts per rebound): means weighted by w, each with
      its standard error <field>StdErr = sqrt(var/(n_eff - 1)),
      n_eff = (sum w)^2/sum w^2 (0 where n_eff <= 1).
    The sums are fields too (<name>_sum<...>), so a restart continues them
    on any number of ranks.

Usage
    \verbatim
    cloudFunctions
    {
        wallFaces { type wallFaceStatistics; patches (cylinder); }
    }
    \endverbatim

SourceFiles
    WallFaceStatistics.C

\*---------------------------------------------------------------------------*/

#ifndef WallFaceStatistics_H
#define WallFaceStatistics_H

#include "CloudFunction.H"
#include "wallFaceFields.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                     Class WallFaceStatistics Declaration
\*---------------------------------------------------------------------------*/

template<class CloudType>
class WallFaceStatistics
:
    public CloudFunction<CloudType>
{
public:

    //- The sums per face, in the order of sumNames
    enum sumIndex
    {
        W, W2, WEIN, WDE, WALPHA, WALPHA2, WSPEED, WSPEED2, WCONTACTS,
        WCONTACTS2, NSUMS
    };

    static const wordList sumNames;


private:

    // Private Data

        //- Sampled patches (default: all wall patches)
        labelList patches_;

        //- patch index -> sampled
        boolList sampled_;

        wallFaceFields sums_;

        //- When the sampling began [s]
        scalar startTime_;


    // Private Member Functions

        //- Write the mean of sum wq and its standard error
        void writeMean
        (
            const word& field,
            const label wq,
            const label wq2
        ) const;


public:

    //- Runtime type information
    TypeName("wallFaceStatistics");


    // Constructors

        WallFaceStatistics
        (
            const dictionary& dict,
            CloudType& owner,
            const word& name
        );


    // Member Functions

        virtual bool hasState() const { return true; }

        virtual void wallImpact
        (
            const typename CloudType::parcelType& p,
            const label patchi,
            const vector& nw,
            const wallImpactResult& r
        );

        virtual void write();

        virtual void writeState(dictionary& dict, const bool total) const
        {
            dict.add("startTime", startTime_);
        }

        virtual void readState(const dictionary& dict)
        {
            startTime_ = dict.get<scalar>("startTime");
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "WallFaceStatistics.C"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
