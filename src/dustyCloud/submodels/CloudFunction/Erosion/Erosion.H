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
    Foam::Erosion

Description
    Cloud function: the erosion of the wall by the impacts, from an erosion
    correlation (erosionModel: finnie, oka) applied to every impact's
    incident speed and angle (wallImpactResult; first and later impacts
    alike, so it follows the impacts whatever the wall model) and the
    parcel's volume-equivalent diameter. Per theta bin (thetaBins) and per
    wall face: the eroded wall mass, its rate per unit area [kg/(m^2 s)]
    over the time since the sampling began, and the recession of the wall
    [um/h] = rate/rho_w.

    Output: postProcessing/<name>/<time>/<patch>.csv (per bin: wall area,
    particles, eroded mass and its standard error, rate and its standard
    error, recession); in every written time the face fields
    <name>_rate [kg/(m^2 s)], <name>_recession [um/h] and the sum
    <name>_mass [kg] (continued at a restart). The standard error of a sum
    of independent parcel contributions w_i e_i is sqrt(sum (w_i e_i)^2).

Usage
    \verbatim
    cloudFunctions
    {
        erosion
        {
            type                erosion;
            model               finnie;      // finnie | oka
            wallMaterial        aluminium;   // aluminium | steel
            patches             (cylinder);
            centre (0 0 0); stagnationDirection (-1 0 0); binWidth 5;
        }
    }
    \endverbatim

SourceFiles
    Erosion.C

\*---------------------------------------------------------------------------*/

#ifndef Erosion_H
#define Erosion_H

#include "CloudFunction.H"
#include "erosionModel.H"
#include "thetaBins.H"
#include "wallFaceFields.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                           Class Erosion Declaration
\*---------------------------------------------------------------------------*/

template<class CloudType>
class Erosion
:
    public CloudFunction<CloudType>
{
    // Private Data

        autoPtr<erosionModel> model_;

        thetaBins bins_;

        //- Per patch slot, per bin: w, w e, (w e)^2 (e: eroded mass of
        //  one particle's impact [kg])
        List<scalarList> sums_;

        //- Per face: the eroded mass [kg]
        wallFaceFields faceSums_;

        //- When the sampling began (the first run's start time) [s]
        scalar startTime_;


public:

    //- Runtime type information
    TypeName("erosion");


    // Constructors

        Erosion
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

        virtual void writeState(dictionary& dict, const bool total) const;

        virtual void readState(const dictionary& dict);
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "Erosion.C"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
