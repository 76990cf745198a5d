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
    Foam::WallStatistics

Description
    Cloud function: the wall statistics binned by the polar angle theta
    about a centre (Fig. 10 of Tsirkunov, Romanyuk & Panfilov; see
    wallStatistics for the quantities, the relation of sect. 7 for
    Delta E_p/E_p and the output files, written to postProcessing/<name>/).
    The sums are kept in the cloud's state, so a restart continues them.

Usage
    \verbatim
    cloudFunctions
    {
        wallStatistics
        {
            type                wallStatistics;
            patches             (cylinder);     // default: all wall patches
            centre              (0 0 0);
            stagnationDirection (-1 0 0);
            axis                (0 0 1);
            binWidth            5;              // [deg]
            referenceSpeed      600;            // v_p_infinity [m/s]
        }
    }
    \endverbatim

SourceFiles
    WallStatistics.H

\*---------------------------------------------------------------------------*/

#ifndef WallStatistics_H
#define WallStatistics_H

#include "CloudFunction.H"
#include "wallStatistics.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                       Class WallStatistics Declaration
\*---------------------------------------------------------------------------*/

template<class CloudType>
class WallStatistics
:
    public CloudFunction<CloudType>
{
    // Private Data

        wallStatistics stats_;


public:

    //- Runtime type information
    TypeName("wallStatistics");


    // Constructors

        WallStatistics
        (
            const dictionary& dict,
            CloudType& owner,
            const word& name
        )
        :
            CloudFunction<CloudType>(dict, owner, name),
            stats_(owner.mesh(), dict, name)
        {}


    // Member Functions

        //- The statistics (for the targetError function)
        const wallStatistics& statistics() const { return stats_; }

        virtual bool hasState() const { return true; }

        virtual void wallImpact
        (
            const typename CloudType::parcelType& p,
            const label patchi,
            const vector& nw,
            const wallImpactResult& r
        )
        {
            stats_.record(patchi, p.position(), nw, r, p.nParticle());
        }

        virtual void write() { stats_.write(this->owner_.mesh().time()); }

        virtual void writeState(dictionary& dict, const bool total) const
        {
            stats_.writeState(dict, total);
        }

        virtual void readState(const dictionary& dict)
        {
            stats_.readState(dict);
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
