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
    Foam::SphereRebound

Description
    The paper's particle-wall collision model (sect. 2, eqs. 1-5) for a
    sphere, in its closed form (one contact; librigidParticle's
    NonSphericalRebound::reboundSphere): normal restitution of the contact
    point by Lashkov's law (doc/model-readings.md sect. 1, A = 0.1, n = 0.61),
    tangential impulse proportional to the normal one and to the mean
    tangential slip, C_f = exp(r_c.V/|r_c||V|). The parcel's spin enters
    and leaves the rebound. Coefficients: see NonSphericalRebound.H.

Usage
    \verbatim
    wallInteractionModel sphereRebound;
    sphereReboundCoeffs
    {
        // entries of NonSphericalRebound (librigidParticle), e.g.
        normalRestitution   lashkov;    // lashkov | constant
        A                   0.1;
        n                   0.61;
    }
    \endverbatim

SourceFiles
    SphereRebound.C

\*---------------------------------------------------------------------------*/

#ifndef SphereRebound_H
#define SphereRebound_H

#include "DustyWallInteractionModel.H"
#include "NonSphericalRebound.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                          Class SphereRebound Declaration
\*---------------------------------------------------------------------------*/

template<class CloudType>
class SphereRebound
:
    public DustyWallInteractionModel<CloudType>
{
    // Private Data

        //- The rebound kernel
        NonSphericalRebound model_;

public:

    //- Runtime type information
    TypeName("sphereRebound");

    //- Construct from the cloud's properties and the cloud
    SphereRebound(const dictionary& dict, CloudType& cloud);

    //- Destructor
    virtual ~SphereRebound() = default;

    //- Apply to a parcel at the wall (nw: outward normal)
    virtual bool correct
    (
        typename CloudType::parcelType& p,
        const vector& nw,
        label& nContacts
    );
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "SphereRebound.C"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
