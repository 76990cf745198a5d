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

#include "NoDustyInjection.H"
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
#include "TargetError.H"
#include "ParticleSummary.H"
#include "ParcelHistory.H"
#include "ParticlePhaseFields.H"
#include "Erosion.H"
#include "WallFaceStatistics.H"

#include "NoDustyCollision.H"
#include "DSMCCollision.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
    typedef dustyCloud CloudType;

    makeDustyInjectionModel(CloudType);
    makeDustyInjectionModelType(NoDustyInjection, CloudType);
    makeDustyInjectionModelType(CloudBlockInjection, CloudType);
    makeDustyInjectionModelType(MaxwellianBoxInjection, CloudType);
    makeDustyInjectionModelType(PatchInflowInjection, CloudType);

    makeDustyWallInteractionModel(CloudType);
    makeDustyWallInteractionModelType(NoWallInteraction, CloudType);
    makeDustyWallInteractionModelType(StickWall, CloudType);
    makeDustyWallInteractionModelType(SpecularWall, CloudType);
    makeDustyWallInteractionModelType(RestitutionWall, CloudType);
    makeDustyWallInteractionModelType(SphereRebound, CloudType);
    makeDustyWallInteractionModelType(NonSphericalReboundWall, CloudType);

    makeCloudFunction(CloudType);
    makeCloudFunctionType(WallStatistics, CloudType);
    makeCloudFunctionType(ParticleSummary, CloudType);
    makeCloudFunctionType(ParcelHistory, CloudType);
    makeCloudFunctionType(ParticlePhaseFields, CloudType);
    makeCloudFunctionType(Erosion, CloudType);
    makeCloudFunctionType(WallFaceStatistics, CloudType);
    makeCloudFunctionType(TargetError, CloudType);

    makeDustyCollisionModel(CloudType);
    makeDustyCollisionModelType(NoDustyCollision, CloudType);
    makeDustyCollisionModelType(DSMCCollision, CloudType);
}


// ************************************************************************* //
