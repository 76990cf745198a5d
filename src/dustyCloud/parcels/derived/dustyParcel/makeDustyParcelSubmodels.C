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
Description
    The one place that lists the submodels of the dustyCloud: every
    injection, wall-interaction and collision model is instantiated and
    registered here.

\*---------------------------------------------------------------------------*/

#include "dustyCloud.H"

#include "NoInjection.H"
#include "CloudBlockInjection.H"
#include "MaxwellianBoxInjection.H"
#include "PatchInflowInjection.H"

#include "NoWallInteraction.H"
#include "StickWall.H"
#include "SpecularWall.H"
#include "RestitutionWall.H"
#include "SphereRebound.H"
#include "NonSphericalReboundWall.H"

#include "WallStatistics.H"
#include "ParticleSummary.H"
#include "ParcelHistory.H"
#include "ParticlePhaseFields.H"
#include "Erosion.H"
#include "WallFaceStatistics.H"

#include "NoCollision.H"
#include "DSMCCollision.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
    typedef dustyCloud CloudType;

    makeInjectionModel(CloudType);
    makeInjectionModelType(NoInjection, CloudType);
    makeInjectionModelType(CloudBlockInjection, CloudType);
    makeInjectionModelType(MaxwellianBoxInjection, CloudType);
    makeInjectionModelType(PatchInflowInjection, CloudType);

    makeWallInteractionModel(CloudType);
    makeWallInteractionModelType(NoWallInteraction, CloudType);
    makeWallInteractionModelType(StickWall, CloudType);
    makeWallInteractionModelType(SpecularWall, CloudType);
    makeWallInteractionModelType(RestitutionWall, CloudType);
    makeWallInteractionModelType(SphereRebound, CloudType);
    makeWallInteractionModelType(NonSphericalReboundWall, CloudType);

    makeCloudFunction(CloudType);
    makeCloudFunctionType(WallStatistics, CloudType);
    makeCloudFunctionType(ParticleSummary, CloudType);
    makeCloudFunctionType(ParcelHistory, CloudType);
    makeCloudFunctionType(ParticlePhaseFields, CloudType);
    makeCloudFunctionType(Erosion, CloudType);
    makeCloudFunctionType(WallFaceStatistics, CloudType);

    makeCollisionModel(CloudType);
    makeCollisionModelType(NoCollision, CloudType);
    makeCollisionModelType(DSMCCollision, CloudType);
}


// ************************************************************************* //
