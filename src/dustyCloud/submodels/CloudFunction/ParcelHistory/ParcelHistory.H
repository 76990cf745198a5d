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
    Foam::ParcelHistory

Description
    Cloud function: every time step, the state (position, velocity,
    angular velocity) of the first nParcels injection candidates (origProc
    0, origId = the candidate index: the same parcels on any number of
    ranks), appended to postProcessing/<name>.csv, sorted by parcel id
    (columns id,t,x,y,z,Ux,Uy,Uz,omegax,omegay,omegaz). A restarted run
    drops the rows after its start time and continues the file.

Usage
    \verbatim
    cloudFunctions
    {
        parcelHistory { type parcelHistory; nParcels 4; }
    }
    \endverbatim

SourceFiles
    ParcelHistory.C

\*---------------------------------------------------------------------------*/

#ifndef ParcelHistory_H
#define ParcelHistory_H

#include "CloudFunction.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                        Class ParcelHistory Declaration
\*---------------------------------------------------------------------------*/

template<class CloudType>
class ParcelHistory
:
    public CloudFunction<CloudType>
{
    // Private Data

        //- Parcels followed: the candidates 0 .. nParcels-1
        const label nParcels_;


public:

    //- Runtime type information
    TypeName("parcelHistory");


    // Constructors

        ParcelHistory
        (
            const dictionary& dict,
            CloudType& owner,
            const word& name
        );


    // Member Functions

        virtual bool outputOnly() const { return true; }

        virtual void postEvolve();
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "ParcelHistory.C"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
