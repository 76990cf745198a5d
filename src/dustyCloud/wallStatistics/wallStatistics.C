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

#include "wallStatistics.H"
#include "checkedRead.H"
#include "wallPolyPatch.H"
#include "OFstream.H"
#include "OSspecific.H"
#include "mathematicalConstants.H"
#include "unitConversion.H"
#include "PstreamReduceOps.H"

using namespace Foam::constant::mathematical;

// * * * * * * * * * * * * * * * Static Data  * * * * * * * * * * * * * * * //

const char* Foam::wallStatistics::sumNames[NSUMS] =
{
    "parcels", "w", "w2", "wm", "wdE", "wdE2", "walpha", "wspeed",
    "wcontacts", "wdEJ"
};


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::wallStatistics::wallStatistics
(
    const fvMesh& mesh,
    const dictionary& dict,
    const word& name
)
:
    mesh_(mesh),
    name_(name),
    bins_(mesh, dict),
    referenceSpeed_
    (
        readChecked(dict, "referenceSpeed", allowedScalars::positive())
    ),
    nSpeedBins_
    (
        readCheckedOrDefault
        (
            dict, "speedBins", 60, allowedLabels::above(1, true)
        )
    )
{

    const label nPatches = bins_.patches().size();
    sums_.setSize(nPatches, scalarList(bins_.nBins()*NSUMS, Zero));
    angleHist_.setSize(nPatches, scalarList(90, Zero));
    speedHist_.setSize(nPatches, scalarList(nSpeedBins_, Zero));
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::wallStatistics::record
(
    const label patchi,
    const point& x,
    const vector& nw,
    const wallImpactResult& r,
    const scalar w
)
{
    const vector& Uin = r.Uin;
    const scalar Ein = r.Ein;
    const scalar Eout = r.Eout;
    const scalar m = r.mass;
    const label contacts = r.nContacts;

    const label slot = bins_.slot(patchi);
    if (slot < 0)
    {
        return;
    }

    const label bin = bins_.bin(x);
    const scalar speed = mag(Uin);
    const scalar Ep = 0.5*m*sqr(referenceSpeed_);
    const scalar dE = (Ein - Eout)/Ep;
    // Impact angle between the incident velocity and the wall (90 = normal)
    const scalar alpha =
        speed > VSMALL ? radToDeg(asin(min(1.0, (Uin & nw)/speed))) : 0;

    scalar* s = &sums_[slot][bin*NSUMS];
    s[PARCELS] += 1;
    s[W] += w;
    s[W2] += w*w;
    s[WM] += w*m;
    s[WDE] += w*dE;
    s[WDE2] += w*dE*dE;
    s[WALPHA] += w*alpha;
    s[WSPEED] += w*speed;
    s[WCONTACTS] += w*contacts;
    s[WDEJ] += w*(Ein - Eout);

    angleHist_[slot][min(label(alpha), 89)] += w;
    speedHist_[slot]
    [
        min(label(speed/(1.2*referenceSpeed_)*nSpeedBins_), nSpeedBins_ - 1)
    ] += w;
}


void Foam::wallStatistics::writeState(dictionary& dict, const bool total) const
{
    forAll(bins_.patches(), slot)
    {
        scalarList s(sums_[slot]);
        scalarList a(angleHist_[slot]);
        scalarList v(speedHist_[slot]);
        if (total)
        {
            Pstream::listCombineGather(s, plusEqOp<scalar>());
            Pstream::listCombineGather(a, plusEqOp<scalar>());
            Pstream::listCombineGather(v, plusEqOp<scalar>());
            Pstream::listCombineScatter(s);
            Pstream::listCombineScatter(a);
            Pstream::listCombineScatter(v);
        }
        dictionary d;
        d.add("sums", s);
        d.add("impactAngle", a);
        d.add("impactSpeed", v);
        dict.add(mesh_.boundaryMesh()[bins_.patches()[slot]].name(), d);
    }
}


void Foam::wallStatistics::readState(const dictionary& dict)
{
    forAll(bins_.patches(), slot)
    {
        const word& name = mesh_.boundaryMesh()[bins_.patches()[slot]].name();
        if (!dict.found(name))
        {
            continue;
        }
        const dictionary& d = dict.subDict(name);
        const scalarList s(d.get<scalarList>("sums"));
        if (s.size() != sums_[slot].size())
        {
            FatalIOErrorInFunction(dict)
                << "wall statistics of patch " << name << " were written with"
                << " another binWidth; restart with the same wallStatistics"
                << exit(FatalIOError);
        }
        sums_[slot] = s;
        angleHist_[slot] = d.get<scalarList>("impactAngle");
        speedHist_[slot] = d.get<scalarList>("impactSpeed");
    }
}


Foam::scalarList Foam::wallStatistics::totalSums(const label slot) const
{
    scalarList s(sums_[slot]);
    Pstream::listCombineGather(s, plusEqOp<scalar>());
    Pstream::listCombineScatter(s);
    return s;
}


void Foam::wallStatistics::meanEnergyLoss
(
    const scalar* b,
    scalar& mean,
    scalar& se
)
{
    const scalar w = b[W];
    mean = b[WDE]/w;
    const scalar nEff = sqr(w)/b[W2];
    const scalar var = max(b[WDE2]/w - sqr(mean), 0);
    se = nEff > 1 ? sqrt(var/(nEff - 1)) : 0;
}


Foam::label Foam::wallStatistics::binsUpTo(const scalar thetaMax) const
{
    label n = 0;
    while (n < bins_.nBins() && bins_.thetaMax(n) <= thetaMax + SMALL)
    {
        ++n;
    }
    return n;
}


Foam::scalar Foam::wallStatistics::maxRelativeError
(
    const scalar thetaMax,
    label& worstBin
) const
{
    scalar worst = 0;
    worstBin = -1;
    const label nBins = binsUpTo(thetaMax);
    forAll(bins_.patches(), slot)
    {
        const scalarList s(totalSums(slot));

        for (label bin = 0; bin < nBins; ++bin)
        {
            const scalar* b = &s[bin*NSUMS];
            scalar err = GREAT;
            if (b[W] > 0)
            {
                scalar mean, se;
                meanEnergyLoss(b, mean, se);
                // Fewer than two independent impacts: no error known yet
                const scalar nEff = sqr(b[W])/b[W2];
                err =
                    nEff > 1 && mag(mean) > VSMALL
                  ? se/mag(mean)
                  : GREAT;
            }
            if (err > worst || worstBin < 0)
            {
                worst = err;
                worstBin = bin;
            }
        }
    }
    return worst;
}


Foam::scalarList Foam::wallStatistics::energyLossSums
(
    const scalar thetaMax,
    label& nBins
) const
{
    nBins = binsUpTo(thetaMax);

    scalarList out(2*nBins*bins_.patches().size(), Zero);
    forAll(bins_.patches(), slot)
    {
        const scalarList s(totalSums(slot));
        for (label bin = 0; bin < nBins; ++bin)
        {
            const label j = 2*(slot*nBins + bin);
            out[j] = s[bin*NSUMS + W];
            out[j + 1] = s[bin*NSUMS + WDE];
        }
    }
    return out;
}


void Foam::wallStatistics::write(const Time& runTime) const
{
    forAll(bins_.patches(), slot)
    {
        scalarList s(sums_[slot]);
        scalarList a(angleHist_[slot]);
        scalarList v(speedHist_[slot]);
        Pstream::listCombineGather(s, plusEqOp<scalar>());
        Pstream::listCombineGather(a, plusEqOp<scalar>());
        Pstream::listCombineGather(v, plusEqOp<scalar>());

        // Contour length of a bin per unit depth: the body's radius from the
        // patch's face centres
        const polyPatch& pp = mesh_.boundaryMesh()[bins_.patches()[slot]];
        scalar rSum = 0;
        forAll(pp.faceCentres(), i)
        {
            vector r(pp.faceCentres()[i] - bins_.centre());
            r -= (r & bins_.axis())*bins_.axis();
            rSum += mag(r);
        }
        scalar nFaces = pp.size();
        reduce(rSum, sumOp<scalar>());
        reduce(nFaces, sumOp<scalar>());
        const scalar radius = nFaces > 0 ? rSum/nFaces : 0;

        if (!Pstream::master())
        {
            continue;
        }

        const word& name = mesh_.boundaryMesh()[bins_.patches()[slot]].name();
        const fileName dir
        (
            runTime.globalPath()/"postProcessing"/name_
           /runTime.timeName()
        );
        mkDir(dir);

        OFstream os(dir/name + ".csv");
        os  << "theta_deg,theta_min_deg,theta_max_deg,parcels,particles,"
            << "mass_kg,mean_dE_over_E,stderr_dE_over_E,mean_impact_angle_deg,"
            << "mean_impact_speed_m_s,mean_contacts,energy_lost_J,"
            << "contour_length_per_depth_m" << nl;

        for (label bin = 0; bin < bins_.nBins(); ++bin)
        {
            const scalar* b = &s[bin*NSUMS];
            const scalar w = b[W];
            scalar mean = 0, se = 0, alpha = 0, speed = 0, contacts = 0;
            if (w > 0)
            {
                meanEnergyLoss(b, mean, se);
                alpha = b[WALPHA]/w;
                speed = b[WSPEED]/w;
                contacts = b[WCONTACTS]/w;
            }
            const scalar t0 = bins_.thetaMin(bin);
            const scalar t1 = bins_.thetaMax(bin);
            os  << 0.5*(t0 + t1) << ',' << t0 << ',' << t1 << ','
                << b[PARCELS] << ',' << w << ',' << b[WM] << ','
                << mean << ',' << se << ',' << alpha << ',' << speed << ','
                << contacts << ',' << b[WDEJ] << ','
                << 2*degToRad(t1 - t0)*radius << nl;
        }

        OFstream osA(dir/name + "_impactAngle.csv");
        osA << "alpha_min_deg,alpha_max_deg,particles" << nl;
        forAll(a, i)
        {
            osA << i << ',' << i + 1 << ',' << a[i] << nl;
        }

        OFstream osV(dir/name + "_impactSpeed.csv");
        osV << "speed_min_m_s,speed_max_m_s,particles" << nl;
        const scalar dv = 1.2*referenceSpeed_/nSpeedBins_;
        forAll(v, i)
        {
            osV << i*dv << ',' << (i + 1)*dv << ',' << v[i] << nl;
        }
    }
}


// ************************************************************************* //
