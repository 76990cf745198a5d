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
    Foam::ParticlePhaseFields

Description
    Cloud function: the particle-phase fields of sect. 5 of Tsirkunov,
    Romanyuk & Panfilov (number density n_p, volume fraction alpha_p, mean
    velocity w_p and granular temperature e_p, after eq. 12) of the current
    parcels and averaged over the steps since averagingStart, as volFields
    of every write time (see particlePhaseFields). The running sums are
    written as fields, so the averages survive a restart.

Usage
    \verbatim
    cloudFunctions
    {
        phaseFields { type particlePhaseFields; averagingStart 0; }
    }
    \endverbatim

SourceFiles
    ParticlePhaseFields.H

\*---------------------------------------------------------------------------*/

#ifndef ParticlePhaseFields_H
#define ParticlePhaseFields_H

#include "CloudFunction.H"
#include "particlePhaseFields.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                     Class ParticlePhaseFields Declaration
\*---------------------------------------------------------------------------*/

template<class CloudType>
class ParticlePhaseFields
:
    public CloudFunction<CloudType>
{
    // Private Data

        particlePhaseFields fields_;


public:

    //- Runtime type information
    TypeName("particlePhaseFields");


    // Constructors

        ParticlePhaseFields
        (
            const dictionary& dict,
            CloudType& owner,
            const word& name
        )
        :
            CloudFunction<CloudType>(dict, owner, name),
            fields_(owner.mesh(), owner.cloudName(), dict)
        {}


    // Member Functions

        virtual bool outputOnly() const { return true; }

        virtual void postEvolve()
        {
            fields_.sample(this->owner_, this->owner_.mesh().time().value());
        }

        virtual void write() { fields_.write(this->owner_); }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
