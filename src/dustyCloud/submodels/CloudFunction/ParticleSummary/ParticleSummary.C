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

\*---------------------------------------------------------------------------*/

#include "ParticleSummary.H"
#include "OFstream.H"
#include "OSspecific.H"
#include "dustyFoamVersion.H"

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class CloudType>
void Foam::ParticleSummary<CloudType>::write()
{
    const CloudType& cloud = this->owner_;
    const dictionary c(cloud.counters(true));
    const label inFlight = cloud.nParcelsTotal();
    const label impacts = cloud.nImpactsTotal();
    if (!Pstream::master())
    {
        return;
    }

    const Time& runTime = cloud.mesh().time();
    const polyBoundaryMesh& pbm = cloud.mesh().boundaryMesh();
    const labelList escaped(c.get<labelList>("escaped"));

    OStringStream os;
    os.precision(std::numeric_limits<scalar>::max_digits10);
    os  << "{" << nl
        << "  \"cloud\": \"" << cloud.cloudName().c_str() << "\"," << nl
        << "  \"time\": " << runTime.value() << "," << nl
        << "  \"injected\": " << c.get<label>("injected") << "," << nl
        << "  \"in_flight\": " << inFlight << "," << nl
        << "  \"escaped\": " << sum(escaped) << "," << nl
        << "  \"deposited\": " << c.get<label>("deposited") << "," << nl
        << "  \"lost\": " << c.get<label>("lost") << "," << nl
        << "  \"impacts\": " << impacts << "," << nl
        << "  \"injected_mass_kg\": " << c.get<scalar>("injectedMass") << ","
        << nl
        << "  \"injected_energy_J\": " << c.get<scalar>("injectedEnergy")
        << "," << nl
        << "  \"escaped_per_patch\": {";
    forAll(escaped, patchi)
    {
        os  << (patchi ? ", " : "") << "\"" << pbm[patchi].name().c_str()
            << "\": " << escaped[patchi];
    }
    os  << "}," << nl
        << "  \"ranks\": " << Pstream::nProcs() << "," << nl
        << "  \"version\": \"" << dustyFoamVersion().c_str() << "\"" << nl
        << "}" << nl;

    const fileName dir(this->outputDir());
    mkDir(dir);
    OFstream(dir/runTime.timeName() + ".json")() << os.str().c_str();
    OFstream(dir + ".json")() << os.str().c_str();
}


// ************************************************************************* //
