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
    Foam::reboundSampler

Description
    Monte Carlo statistics of particles rebounding from a flat wall
    (Tsirkunov, Romanyuk & Panfilov, "Modeling and simulation of dusty gas
    flow in aerodynamics", ICAS, sections 2-3, Figs. 4, 5 and 7): for each
    impact angle alpha1 and each shape of a Foam::particleShapePopulation,
    nTrials rebounds through Foam::NonSphericalRebound (eqs. 1-5) of
    particles with a uniformly random orientation
    (Foam::uniformRandomOrientationMarsaglia) and shape ratios drawn from the
    population, all with the same impact speed |V_p^-| and angular
    velocity Omega_p^-.  A sphere, whose rebound does not depend on its
    orientation, rebounds by the closed form
    NonSphericalRebound::reboundSphere (one contact; the general code's
    result to ~1e-15, tests/unit/Test-rigidParticle) and draws no
    orientation; its size and impact are the same in every trial (the
    population draws nothing for it), so the closed form and what a trial
    adds to the tallies are computed once per block and added trial by
    trial (the same sums to the bit).  The other shapes' trials go in
    chunks of 256: their shapes and orientations are drawn in trial order
    (the same draws as one trial after another), their rebounds computed by
    NonSphericalRebound::reboundBatch (four at a time in the AVX2 lanes
    where the processor has them), and their tallies added in trial order.

    Impact frame (doc/model-readings.md sect. 6, Fig. 6): Y the wall normal
    (into the gas), X the incident velocity's forward tangential direction
    (for alpha1 = 90 deg the fixed X axis), Z = X x Y;
    V_p^- = |V_p^-| (cos alpha1, -sin alpha1, 0).  Rebound angles:
    alpha2 = atan2(v, u) in [0, pi] (in the plane of impact, from the wall
    on the forward side), beta2 = asin(w/|V_p^+|) in [-pi/2, pi/2].

    Tallies per (angle, shape): sums of the velocity ratios to |V_p^-|
    (V = |V_p^+|, v normal, u tangential in the plane of impact, w across
    it) and of their squares, of the energy ratio (kinetic energy after
    over before, rotation included), of the spin |Omega_p^+| a/|V_p^-| and
    of the contacts; integer histograms of V, v, u (bins of binWidth on
    [-1.2, 1.2], the end bins holding the values beyond), of the number of
    contacts and of (alpha2, beta2) on the 1 deg grid.  statistics() gives
    a shape's or the mixture's means, standard errors of the means, modes
    (vertex of the parabola through the fullest bin and its neighbours)
    and distributions; the mixture combines the shapes with the
    population's fractions (stratified: the same as drawing the shape per
    trial, with nTrials trials per shape).  write() writes them as the CSV
    files of the reboundStatistics utility:
    - summary.csv: alpha1_deg,shape,speed_m_s,N,mean_V,mean_v,mean_u,
      mode_V,mode_v,mode_u,mean_contacts,se_V,se_v,se_u,mean_w,
      mean_energy_ratio,mean_spin,n_unseparated,n_unconverged
    - contacts.csv: alpha1_deg,shape,contacts,fraction
    - indicatrix2D_<alpha1>.csv: shape,alpha2_deg,F with
      F_i = sum_j N_ij/(N dalpha2) (bin centres, rad^-1)
    - indicatrix3D_<alpha1>.csv: shape,alpha2_deg,beta2_deg,I with
      I_ij = N_ij/(N dalpha2 dbeta2 cos beta2_j) (doc/model-readings.md
      sect. 6, reading of the cosine's index; doc/derivations.md sect. 6).

    Random streams: the trials of every (angle, shape) are cut into blocks
    of blockSize trials; block b draws from its own Foam::Random seeded by
    Foam::streamSeed of (seed, run, b), run = angle index x number of shapes
    + shape index (its draws made by an inline copy of Foam::Random: the
    same stream, up to the round-off of the x86-64-v3 clone's fused
    multiply-adds).  Blocks are shared out to the worker threads
    and reduced in block order, so the results depend on the seed and
    blockSize only, never on the number of threads.  The tallies' angle
    bins are found against tables of the bins' edges (atan2 and asin only
    next to an edge: the same bins as from the angles).

Usage
    \verbatim
    speed           100;            // |V_p^-| [m/s], > 0
    omega           (0 0 0);        // Omega_p^- [rad/s], impact frame
    alpha1          (15 30 45 60 70 80 90);    // [deg], 0 < alpha1 <= 90
    nTrials         100000;         // rebounds per angle and shape, >= 1
    seed            1;
    density         2650;           // [kg/m^3], energies only
    blockSize       16384;          // trials per random stream, >= 1
    binWidth        0.01;           // of the velocity-ratio histograms, > 0
    population { ... }              // Foam::particleShapePopulation
    rebound { ... }                 // Foam::NonSphericalRebound (optional)
    \endverbatim
    Bad values raise a FatalIOError naming the entry and its allowed range.

SourceFiles
    reboundSampler.C
    reboundSamplerIO.C

\*---------------------------------------------------------------------------*/

#ifndef reboundSampler_H
#define reboundSampler_H

#include "particleShapePopulation.H"
#include "NonSphericalRebound.H"
#include "scalarList.H"
#include "fileName.H"

#include <cstdint>
#include <string>
#include <vector>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                       Class reboundSampler Declaration
\*---------------------------------------------------------------------------*/

class reboundSampler
{
public:

    // Public Data Types

        //- Sums over the trials of a block or of an (angle, shape)
        struct sums
        {
            scalar V = 0, v = 0, u = 0, w = 0;
            scalar V2 = 0, v2 = 0, u2 = 0;
            scalar energyRatio = 0, spin = 0, contacts = 0;
            label n = 0, nUnseparated = 0, nUnconverged = 0;

            void operator+=(const sums& b);
        };

        //- Integer histograms of an (angle, shape): exact in any order
        struct histograms
        {
            //- (alpha2, beta2) at [i*nAngleBins + j]
            std::vector<int64_t> angles;
            std::vector<int64_t> contacts;
            std::vector<int64_t> V, v, u;

            histograms(const label nContactBins, const label nVelocityBins);

            void operator+=(const histograms& h);
        };

        //- Statistics of a shape or of the mixture at one angle
        struct rowStatistics
        {
            word name;
            scalar meanV = 0, meanv = 0, meanu = 0, meanw = 0;
            scalar meanEnergyRatio = 0, meanSpin = 0, meanContacts = 0;
            //- Variances of the means
            scalar varV = 0, varv = 0, varu = 0;
            label nUnseparated = 0, nUnconverged = 0;
            //- Weighted histograms (fractions of the trials)
            std::vector<scalar> V, v, u, contacts, angles;
        };


    // Static Data

        //- Bins of alpha2 in [0, pi] and of beta2 in [-pi/2, pi/2]
        static constexpr label nAngleBins = 180;

        //- The velocity-ratio histograms cover [-ratioRange, ratioRange]
        static const scalar ratioRange;


private:

    // Private Data

        scalar speed_;
        vector omega_;
        scalarList alpha1_;
        label nTrials_;
        label seed_;
        scalar rho_;
        label blockSize_;
        scalar binWidth_;

        particleShapePopulation population_;
        NonSphericalRebound model_;
        List<particleShape::shapeType> shapes_;

        label nContactBins_;
        label nVelocityBins_;

        //- Tallies per run (angle index x nShapes + shape index)
        std::vector<sums> sums_;
        std::vector<histograms> histograms_;

        //- Wall time of the sampling [s]
        scalar seconds_;

        //- runToError's target and the error reached (-1: not run so)
        scalar targetError_;
        scalar reachedError_;


    // Private Member Functions

        //- Check the ranges of the entries
        void check(const dictionary& dict) const;

        label nBlocksPerRun() const
        {
            return (nTrials_ + blockSize_ - 1)/blockSize_;
        }

        //- Velocity-ratio bin of x
        inline label velocityBin(const scalar x) const;

        //- The trials of one block into its sums and the run's histograms
        void sampleBlock(const label blockI, sums& b, histograms& h) const;

        //- The rebound of a sphere in closed form
        //  (NonSphericalRebound::reboundSphere) into U, omega and r; false
        //  (U, omega unchanged) unless it is one contact that leaves the
        //  wall, which the general code then handles
        bool sphereRebound
        (
            const particleShape& shape,
            vector& U,
            vector& omega,
            reboundResult& r
        ) const;

        //- Weights of the shapes in a row: the shape, or the fractions
        std::vector<scalar> rowWeights(const label row) const;


public:

    // Constructors

        //- Construct from a dictionary (see Usage)
        explicit reboundSampler(const dictionary& dict);


    // Member Functions

        // Access

            const scalarList& alpha1() const { return alpha1_; }
            scalar speed() const { return speed_; }
            label nTrials() const { return nTrials_; }
            label blockSize() const { return blockSize_; }
            label nAngles() const { return alpha1_.size(); }
            label nShapes() const { return shapes_.size(); }
            label nBlocks() const
            {
                return nAngles()*nShapes()*nBlocksPerRun();
            }
            const List<particleShape::shapeType>& shapes() const
            {
                return shapes_;
            }
            const particleShapePopulation& population() const
            {
                return population_;
            }
            const NonSphericalRebound& model() const { return model_; }

            //- Rows of statistics per angle: the shapes, and the mixture
            //  when there are several
            label nRows() const
            {
                return nShapes() + (nShapes() > 1 ? 1 : 0);
            }

            //- Total rebounds of a run
            scalar nRebounds() const
            {
                return scalar(nAngles())*nShapes()*nTrials_;
            }

            //- Wall time of the sampling [s]
            scalar seconds() const { return seconds_; }


        // Sampling

            //- All the trials on nThreads worker threads (<= 0: all
            //  hardware threads); the tallies do not depend on nThreads.
            //  From firstBlock > 0: the blocks of every (angle, shape) from
            //  there on, added to the tallies of the earlier ones (the
            //  same tallies as one run of all). Returns the threads used
            label run(label nThreads, const label firstBlock = 0);

            //- Run until the largest relative standard error of the mean
            //  rebound speed ratio V and of the mean normal ratio v, over
            //  every angle and row, is at most target: nTrials rounded up
            //  to whole blocks, then doubled (the streams continued) until
            //  the target or maxTrials, which is said in a warning.
            //  Returns the threads used
            label runToError
            (
                label nThreads,
                const scalar target,
                const label maxTrials
            );

            //- That largest relative standard error of the tallies
            scalar maxRelativeError() const;

            //- Tallies of an (angle, shape)
            const sums& runSums(const label angleI, const label shapeI) const
            {
                return sums_[angleI*nShapes() + shapeI];
            }
            const histograms& runHistograms
            (
                const label angleI,
                const label shapeI
            ) const
            {
                return histograms_[angleI*nShapes() + shapeI];
            }


        // Statistics

            //- Statistics of a row (< nShapes(): that shape, otherwise the
            //  mixture) at an angle
            rowStatistics statistics(const label angleI, const label row)
                const;

            //- Most probable value of a weighted velocity-ratio histogram:
            //  the vertex of the parabola through the fullest bin and its
            //  neighbours; nan in an end bin (not resolved)
            scalar mode(const std::vector<scalar>& weights) const;


        // Write

            //- One rebound's result as a one-line JSON object (the
            //  utility's -single)
            static std::string json
            (
                const particleShape& shape,
                const vector& U,
                const vector& omega,
                const quaternion& q,
                const reboundResult& r
            );

            //- Write the coefficients as dictionary entries (to Info)
            void writeEntries(Ostream& os) const;

            //- Write the CSV files (see Description) into outDir
            void write(const fileName& outDir, const bool indicatrix3D)
                const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
