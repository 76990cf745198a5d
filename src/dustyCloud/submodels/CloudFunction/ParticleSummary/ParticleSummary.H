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
    Foam::ParticleSummary

Description
    Cloud function: the cloud's own counters over all ranks, as JSON, at
    every write time (postProcessing/<name>/<time>.json) and the latest
    again as postProcessing/<name>.json: parcels injected, in flight,
    escaped (in total and per patch), deposited and lost, wall impacts, the
    mass and kinetic energy of the real particles injected, the number of
    ranks and the project's version. The post-processing reads these files;
    nothing parses the log.

Usage
    \verbatim
    cloudFunctions
    {
        particleSummary { type particleSummary; }
    }
    \endverbatim

SourceFiles
    ParticleSummary.C

\*---------------------------------------------------------------------------*/

#ifndef ParticleSummary_H
#define ParticleSummary_H

#include "CloudFunction.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                       Class ParticleSummary Declaration
\*---------------------------------------------------------------------------*/

template<class CloudType>
class ParticleSummary
:
    public CloudFunction<CloudType>
{
public:

    //- Runtime type information
    TypeName("particleSummary");


    // Constructors

        ParticleSummary
        (
            const dictionary& dict,
            CloudType& owner,
            const word& name
        )
        :
            CloudFunction<CloudType>(dict, owner, name)
        {}


    // Member Functions

        virtual bool outputOnly() const { return true; }

        virtual void write();
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "ParticleSummary.C"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
