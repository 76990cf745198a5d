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
    Foam::wallStatistics

Description
    Statistics of the particle impacts on the wall patches, binned by the
    polar angle theta from the stagnation point along the contour (Fig. 10
    of Tsirkunov, Romanyuk & Panfilov): impacts (parcels and real particles),
    mass, impact angle and speed (means and histograms), contacts per
    rebound, and the kinetic energy loss of sect. 7
    \f[
        \Delta E_p = \tfrac12 [m v^{-2} + \Omega^- J \Omega^-]
                   - \tfrac12 [m v^{+2} + \Omega^+ J \Omega^+],
        \qquad E_p = \tfrac12 m v_{p\infty}^2
    \f]
    over the whole rebound (all its contacts). Per bin: the mean of
    Delta E_p/E_p per impacting particle with its standard error (weights
    nParticle; effective sample size (sum w)^2/sum w^2), and the energy lost
    per unit contour length and per real particle injected.

    theta is measured in the plane normal to the cylinder axis, between the
    stagnation direction and the impact point as seen from the centre,
    folded to [0, 180] deg (both halves of a symmetric body together).

    Output: postProcessing/wallStatistics/<time>/<patch>.csv (bins),
    <patch>_impactAngle.csv and <patch>_impactSpeed.csv (histograms); the
    raw sums are kept in the cloud's state for restarts. Parallel: sums are
    per rank and reduced on output.

Usage
    \verbatim
    wallStatistics
    {
        patches             (cylinder);     // default: all wall patches
        centre              (0 0 0);        // of the body [m]
        stagnationDirection (-1 0 0);       // centre -> stagnation point
        axis                (0 0 1);        // of the cylinder
        binWidth            5;              // [deg]
        referenceSpeed      600;            // v_p_infinity for E_p [m/s]
        speedBins           60;             // histogram 0..1.2 v_p_inf
    }
    \endverbatim

SourceFiles
    wallStatistics.C

\*---------------------------------------------------------------------------*/

#ifndef wallStatistics_H
#define wallStatistics_H

#include "fvMesh.H"
#include "dictionary.H"
#include "scalarList.H"
#include "wallImpactResult.H"
#include "thetaBins.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*                       Class wallStatistics Declaration
\*---------------------------------------------------------------------------*/

class wallStatistics
{
public:

    //- Sums per bin, in the order of sumNames
    enum sumIndex
    {
        PARCELS, W, W2, WM, WDE, WDE2, WALPHA, WSPEED, WCONTACTS, WDEJ,
        NSUMS
    };

    static const char* sumNames[NSUMS];


private:

    // Private Data

        const fvMesh& mesh_;

        //- Output folder under postProcessing/
        const word name_;

        //- The patches and the theta bins
        thetaBins bins_;

        scalar referenceSpeed_;
        label nSpeedBins_;

        //- [slot][bin*NSUMS + sum]
        List<scalarList> sums_;

        //- Impact-angle histogram, 1 deg bins [slot][bin] (weights)
        List<scalarList> angleHist_;

        //- Impact-speed histogram [slot][bin] (weights)
        List<scalarList> speedHist_;


    // Private Member Functions

        //- The sums of patch slot over all ranks, on every rank
        //  (collective)
        scalarList totalSums(const label slot) const;

        //- The number of bins from theta = 0 whose upper edge is at most
        //  thetaMax (the bins the errors are judged over)
        label binsUpTo(const scalar thetaMax) const;

        //- The mean of Delta E_p/E_p per particle of a bin's sums b (with
        //  impacts) and its standard error
        static void meanEnergyLoss(const scalar* b, scalar& mean, scalar& se);


public:

    // Constructors

        //- Construct from the mesh, the coefficients and the name of the
        //  output folder under postProcessing/
        wallStatistics
        (
            const fvMesh& mesh,
            const dictionary& dict,
            const word& name = "wallStatistics"
        );


    // Member Functions

        scalar referenceSpeed() const { return referenceSpeed_; }

        const thetaBins& bins() const { return bins_; }

        //- The largest relative standard error of the mean Delta E_p/E_p
        //  over the bins of every patch up to thetaMax [deg] (their upper
        //  edge), and that bin; GREAT while such a bin has fewer than two
        //  impacts (collective)
        scalar maxRelativeError(const scalar thetaMax, label& worstBin) const;

        //- The bins of every patch up to thetaMax [deg], in the order of
        //  maxRelativeError (patch by patch), as pairs of sums over all
        //  ranks: the weight W and the weighted Delta E_p/E_p of each,
        //  (W_0 S_0 W_1 S_1 ...); nBins is set to the bins per patch
        //  (collective)
        scalarList energyLossSums(const scalar thetaMax, label& nBins) const;

        //- Record one impact of a parcel at x: outward wall normal nw, the
        //  wall model's record r (per particle) and the parcel's weight w
        void record
        (
            const label patchi,
            const point& x,
            const vector& nw,
            const wallImpactResult& r,
            const scalar w
        );

        //- Raw sums for the restart state: this rank's, or the totals over
        //  all ranks (collective)
        void writeState(dictionary& dict, const bool total) const;
        void readState(const dictionary& dict);

        //- Write the CSV files of the current time (master)
        void write(const Time& runTime) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
