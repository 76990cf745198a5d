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
    Foam::DSMCCollision

Description
    Particle-particle collisions of the "collisional gas" of particles
    (sect. 5 of Tsirkunov, Romanyuk & Panfilov, ICAS) by Direct Simulation
    Monte Carlo: Bird's no-time-counter (NTC) scheme (G.A. Bird, Molecular
    Gas Dynamics and the Direct Simulation of Gas Flows, 1994, sect. 11.1)
    in every cell, with the binary collision of rough inelastic hard
    spheres of eqs. (13)-(15) (roughSphereCollision, librigidParticle).
    Every particle is a hard sphere of its volume-equivalent radius rEq
    (doc/model-readings.md sect. 9), mass m = rho 4/3 pi rEq^3 and I = 2/5 m rEq^2.

    Sign convention: eq. (15) as printed, U_t+ = a_pt U_t-; the
    kinetic-theory literature's tangential restitution is beta = -a_pt
    (a_pt = 1: smooth, a_pt = -1: perfectly rough), e_n = a_pn.

    NTC with parcel weights.  A cell of volume V (mesh.V(); a cell of a 2D
    mesh is the one-cell-thick column, V = area x thickness, consistent with
    the number density n = sum(w)/V of the weights w = nParticle) holding
    N parcels of weights w_k draws

    \f[
        N_{cand} = \frac{1}{2} N (N - 1) \, w_{max} (\sigma g)_{max}
                   \frac{\Delta t}{V}
    \f]

    candidate pairs (i, j) uniformly among the distinct pairs (the fraction
    rounded stochastically, so no remainder is carried), with
    sigma = pi (r_i + r_j)^2, g = |v_j - v_i| and w_max the cell's largest
    weight.  A candidate is accepted with probability

    \f[
        P = \frac{\sigma g}{(\sigma g)_{max}}
            \frac{\max(w_i, w_j)}{w_{max}}
    \f]

    (a candidate above the majorant raises it, see below) and the contact
    normal is drawn for a hard-sphere collision
    (roughSphereCollision::sampleContactNormal).  On acceptance parcel i is
    updated with probability w_j/max(w_i, w_j) and parcel j with
    w_i/max(w_i, w_j): the lighter parcel always, the heavier one sometimes
    (Bird's scheme for weighted particles).  Each real particle of i thus
    collides with the real particles of j at the rate w_j sigma g/V of the
    real gas.

    What is conserved: with equal weights in a cell (the usual case: one
    weight per injection) both parcels are updated, the linear momentum
    sum(w m v) is conserved to round-off and the energy too for elastic
    collisions (a_pn = 1, |a_pt| = 1).  (The pair's angular momentum about
    its contact point is conserved by the kernel; the DSMC partners are
    anywhere in the cell, so the total, orbital plus spin, is not, as in
    any DSMC.)  With unequal weights momentum and energy are conserved in
    expectation only: with the impulse P on
    j, the lighter parcel (weight w_s) changes sum(w m v) by w_s P and the
    heavier one (w_l) by -w_l P with probability w_s/w_l, so the expected
    change is zero and the total momentum does a zero-mean random walk.

    The majorant (sigma g)_max of a cell: every resetInterval steps (by
    default every step) and whenever unset, the cell's strict bound
    pi (2 r_max)^2 2 max_k |v_k - <v>| (above every pair's sigma g, so the
    collision rate is never under-sampled, e.g. when fast rebounded parcels
    enter a cell of slow ones); between those steps it is Bird's adaptive
    one: raised to sigma g whenever a candidate exceeds it.  The strict
    bound costs one pass over the cell's parcels; its extra rejected
    candidates cost little (a candidate is ~10 ns).  The majorant is
    written as the field dsmcSigmaGMax at write times and read back at a
    restart.

    Subcells (optional, subcellParcels > 0): partners are kept close, as
    in Bird's subcells.  A cell of N >= 2 subcellParcels parcels is divided
    into s^nD subcells of its bounding box along the solved directions,
    s = floor((N/subcellParcels)^(1/nD)), re-made every step from the
    parcels' positions (transient adaptive subcells); the first parcel of a
    candidate pair is drawn from the cell, its partner from the same
    subcell, or from the cell if it is alone there.  The candidate count
    and the acceptance are those of the cell, so the cell's collision rate
    is unchanged where the parcels' velocities do not depend on their
    position in the cell.  Costs the parcels' positions (barycentric to
    Cartesian) and one more sort: about 50 ns per parcel-step more
    (benchmarks/collisions).

    Collision steps (maxCourant > 0, the default 0.25).  Collisions are
    computed at the parcels' positions after their motion, so a parcel
    that crosses a cell in less than a step is never a partner there: in
    the thin dense layer of slowly rebounded particles ahead of a wall
    (wall cells a few um high, incoming parcels at ~600 m/s) the
    incoming parcels then skip most of the layer before hitting the wall,
    and the shielding depends on the step (measured on the
    cylinder case: the wall-energy fraction of 10 um spheres at
    alpha 1e-3 fell from 0.51 to 0.32 as dt went from 0.1 to 0.025 us on
    the medium gas).  The DSMC requirement that a particle move a
    fraction of a cell per step (Bird 1994, sect. 11.1) is therefore
    enforced: every time step dt is divided into n collision steps of
    dt/n, each a motion of the whole cloud followed by the collisions,
    with

    \f[
        n = \lceil \max_p Co_p / Co_{max} \rceil, \qquad
        Co_p = \frac{\Delta t}{2 V_c} \sum_{f \in c} |S_f \cdot v_p|
    \f]

    over all parcels p, c the cell of p (V_c over the cell's area
    projected along v_p is the mean chord of the cell along v_p, so Co_p
    is the fraction of the cell p crosses in dt; all parcels, not only
    those sharing a cell: a fast parcel alone in its cell may cross a
    crowded one within the step, and bounding only the parcels in
    crowded cells left the sphereRebound case 20 % high at maxCourant
    0.5).  n
    is evaluated from the state at the start of the step (reduced over
    the ranks), so a restart continues exactly.  The cost of a collision
    step is that of a time step (motion and collisions of all parcels).
    maxCourant 0 restores one collision per time step.  On the cylinder
    case (coarse gas, 10 um spheres at alpha 1e-3, sphereRebound, 0.1 us
    steps) the wall-energy fraction is 0.41 colliding once per step, 0.266
    with maxCourant 0.5, 0.280 with 0.25, against 0.284 of undivided steps
    of 0.0125 us (tests/test_shielding.py); maxCourant 0.25 cost 3.2 times
    the undivided 0.1 us step there, the undivided 0.0125 us step 7.2 times.

    Parcel weights.  A parcel of nParticle = w real particles collides as
    one: an accepted collision moves all w of them.  Its statistics are
    those of the real particles only where a parcel's optical depth

    \f[
        X_p = \frac{w_p \pi (2 r_p)^2}{A_p}
    \f]

    is small, A_p the area of its cell projected along its velocity (X_p
    is the expected number of collisions of a particle that crosses the
    cell with the parcel's w particles spread over it).  Where the
    parcels are few per cell and X_p is of order one, as in the wall cells
    of the rebounded layer ahead of a stagnation point, the collisions
    depend on the number of parcels, and through the parcels per cell on
    the cells (the cylinder's wall-energy fraction at alpha 1e-3: 0.194 on
    the coarse and 0.303 on the medium gas with 3000 parcels, 0.106 and
    0.108 with 48 000; doc/paper-claims.md); the run reports the largest
    X_p of a parcel sharing its cell and warns once above
    opticalDepthWarning.

    Random numbers: a counter-based hash (splitmix64) of (seed, time index,
    cell, draw number), no generator state: a run is reproducible, and a
    restart continues the uninterrupted run's random sequence exactly (the
    same parcels in the same order; bitwise with writeFormat binary).
    The cell is its index in the undecomposed mesh (serialCellIndex,
    libdustyCloud: decomposePar's cellProcAddressing): a cell draws the
    serial run's stream on any number of ranks, and no two cells of
    different ranks draw the same numbers (keyed by the local cell label,
    as before, they did: correlated collisions across the ranks; on the
    cylinder with prisms at alpha 1e-3 the impacts per theta bin of serial
    and 3-rank runs scattered with an overdispersion of 35-45, now 7.5-11.6
    over three seeds, that of two serial seeds, ~9).  The parcels' order
    in a cell follows their arrival, which depends on the decomposition,
    so decomposed runs equal the serial run statistically, not bitwise.
    Collisions are cell-local, so they work decomposed.

    Cost: one pass over the cloud per step gathers (v, Omega, r, m, w) in
    cloud order, a counting sort by cell packs them cell by cell, the cells'
    collisions work on that packed array and the changed velocities are
    written back; no per-cell lists, nothing reallocated once the arrays
    have grown to the cloud's size.  35-40 ns per parcel-step at 10^4
    parcels, 65-80 ns at 10^5-10^6, independent of the parcels per cell
    (benchmarks/collisions, 0.05 collisions per parcel-step).

    Output at write times (volScalarFields, averages since the last write):
      - dsmcCollisions: accepted collisions per cell per step;
      - dsmcCollisionFrequency: collisions per real particle per second,
        nu = sum(w of the updated parcels)/sum(w dt), which equals
        n pi d^2 <g> = 4 n d^2 sqrt(pi T_tr/m) in a dilute Maxwellian gas
        (T_tr = m <|v - w|^2>/3 in joules per particle);
      - dsmcSigmaGMax: the majorant (restart state).

    Optionally (writeGranularTemperature) every temperatureInterval steps
    one row of postProcessing/granularTemperature.csv

        t,T_tr,T_rot,collisions

    with T_tr = sum(w m |v - <v>|^2)/(3 sum w) (<v> mass-weighted mean),
    T_rot = sum(w I |Omega|^2)/(3 sum w) [J per particle], and collisions
    the mean number of collisions per real particle since the start; and
    postProcessing/cloudMomentum.csv: t,Px,Py,Pz,Lx,Ly,Lz,E (sum of w m v,
    of the spins' w I Omega, and the kinetic energy, all real particles).
    A fresh run (time index 1) first writes the state before its first
    collisions.

Usage
    \verbatim
    collisionModel  dsmc;

    dsmcCoeffs
    {
        apn             0.5;    // normal restitution a_pn, [0, 1]
        apt             0.9;    // tangential restitution a_pt, [-1, 1]
        seed            1;      // random stream, >= 0
        resetInterval   1;      // steps between strict (sigma g)_max
                                // bounds (adaptive between); 0: only
                                // when unset
        maxCourant      0.25;   // colliding parcels cross at most this
                                // fraction of their cell per collision
                                // step; 0: one per time step
        subcellParcels  0;      // target parcels per subcell; 0: none
        writeGranularTemperature false;
        temperatureInterval 1;  // steps between csv rows
    }
    \endverbatim

    \table
        Property        | Description                        | Required | Default
        apn             | normal restitution, [0, 1]         | no  | 0.5
        apt             | tangential restitution, [-1, 1]    | no  | 0.9
        seed            | random stream, >= 0                | no  | 1
        resetInterval   | steps between strict bounds, >= 0  | no  | 1
        maxCourant      | Courant bound of collision steps, >= 0 | no | 0.25
        subcellParcels  | parcels per subcell, 0 or >= 1     | no  | 0
        writeGranularTemperature | csv of T_tr, T_rot        | no  | false
        temperatureInterval | steps between rows, >= 1       | no  | 1
    \endtable

SourceFiles
    DSMCCollision.C

\*---------------------------------------------------------------------------*/

#ifndef DSMCCollision_H
#define DSMCCollision_H

#include "DustyCollisionModel.H"
#include "roughSphereCollision.H"
#include "streamSeed.H"
#include "scalarField.H"
#include "vectorField.H"
#include <cstdint>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                        Class DSMCCollision Declaration
\*---------------------------------------------------------------------------*/

template<class CloudType>
class DSMCCollision
:
    public DustyCollisionModel<CloudType>
{
public:

    typedef typename CloudType::parcelType parcelType;

    //- Optical depth of a parcel above which the run warns (see
    //  Description: Parcel weights)
    static constexpr scalar opticalDepthWarning = 0.3;


    //- Counter-based random numbers: splitmix64 of a key and a counter
    class counterRandom
    {
        uint64_t key_;
        uint64_t count_;

    public:

        static inline uint64_t mix(uint64_t z)
        {
            return splitMix64(z);
        }

        //- The stream of (seed, time index, cell)
        counterRandom(uint64_t seed, uint64_t timeIndex, uint64_t celli)
        :
            key_(mix(mix(mix(seed) ^ timeIndex) ^ celli)),
            count_(0)
        {}

        //- Uniform in [0, 1)
        inline scalar sample01()
        {
            return scalar(mix(key_ + (count_++)*0xD1B54A32D192ED03ull) >> 11)
               *(1.0/9007199254740992.0);
        }
    };


    //- What the collisions need of a parcel, packed
    struct packedParcel
    {
        vector v;
        vector omega;
        scalar r;
        scalar m;
        scalar w;
    };


private:

    // Private Data

        //- The binary collision of eqs. (13)-(15)
        roughSphereCollision kernel_;

        uint64_t seed_;

        //- Each cell's index in the undecomposed mesh, the key of its
        //  random stream (serialCellIndex: no two cells of a decomposed
        //  case share a stream)
        labelList streamCell_;

        label resetInterval_;

        //- Bound on the Courant number of a colliding parcel per
        //  collision step; 0: one collision step per time step
        scalar maxCourant_;

        //- Target parcels per subcell; 0: no subcells
        scalar subcellParcels_;

        // With subcells: each cell's bounding box
        pointField cellMin_;
        vectorField cellSpan_;

        bool writeTemperature_;

        label temperatureInterval_;

        //- Majorant (sigma g)_max per cell [m^3/s]
        scalarField sigmaGMax_;

        // Averages since the last write
        scalarField nCollAccum_;
        scalarField realCollAccum_;
        scalarField weightTimeAccum_;
        label nStepsAccum_;

        //- Real particle-collisions of this rank since the last csv row
        scalar realCollSinceRow_;

        //- Mean collisions per real particle since the start (global)
        scalar collisionsPerParticle_;

        // Work arrays (capacity kept between steps)

            //- Start of each cell's parcels in P_ (nCells + 1)
            labelList cellStart_;
            labelList cursor_;

            //- The parcels in cloud order, and their cells
            List<parcelType*> parcels_;
            labelList cellOf_;

            //- Packed data in cloud order
            List<packedParcel> raw_;

            //- Packed data sorted by cell, the cloud-order index of each,
            //  and whether it changed
            List<packedParcel> P_;
            labelList src_;
            List<char> touched_;

            // Subcells of one cell: start of each subcell, subcell of each
            // parcel (cell order), positions (cloud order) and the sorting
            // buffers
            labelList subStart_;
            labelList subOf_;
            pointField xRaw_;
            List<packedParcel> subP_;
            labelList subSrc_;

        // Cost accounting
        scalar collideTime_;
        scalar parcelSteps_;
        scalar nCollisionsTotal_;
        label nSteps_;
        label nCollisionStepsTotal_;
        label stepsMax_;
        scalar courantMax_;
        //- Largest optical depth of a parcel sharing its cell (this rank)
        scalar opticalDepthMax_;

        //- A cell had more than one collision per particle in a step
        bool warnedDt_;

        //- A parcel's optical depth exceeded opticalDepthWarning
        bool warnedDepth_;


    // Private Member Functions

        //- Grow the work arrays to hold n parcels
        void reserve(const label n);

        //- Sort the n parcels of a cell from k0 by subcell; the number of
        //  subcells (1: none)
        label sortSubcells(const label celli, const label k0, const label n);

        //- Append the global granular temperatures etc. to the csv files
        void writeTemperatures(const scalar t, const bool before);

        //- Step 1 of collide: the parcels' data in cloud order, then a
        //  counting sort by cell into P_
        void packByCell();

        //- A strict majorant of sigma g among the n parcels from k0 (the
        //  largest radius rMax)
        scalar sigmaGBound
        (
            const label k0,
            const label n,
            const scalar rMax
        ) const;

        //- The collision partner of parcel i among the n parcels of its
        //  cell from k0: from i's subcell (of nSub) unless i is alone there
        label partner
        (
            const label i,
            const label k0,
            const label n,
            const label nSub,
            counterRandom& rnd
        ) const;

        //- Collide the accepted pair (i, j) along nij: both parcels if
        //  the weights are equal, else each with the probability of the
        //  weight ratio (Bird's weighted scheme); adds the real collisions
        //  to realColl.
        //  False if the kernel found the pair separating.
        bool collidePair
        (
            const label i,
            const label j,
            const vector& nij,
            const bool equalWeights,
            const scalar wPair,
            counterRandom& rnd,
            scalar& realColl
        );

        //- Bird's NTC in one cell (see Description), the binary collision
        //  of eqs. (13)-(15); the number of collisions
        label collideInCell
        (
            const label celli,
            const bool reset,
            const scalar dt,
            const uint64_t timeIndex
        );


public:

    //- Runtime type information
    TypeName("dsmc");


    // Constructors

        DSMCCollision(const dictionary& dict, CloudType& cloud);


    //- Destructor: reports the cost per parcel-step
    virtual ~DSMCCollision();


    // Member Functions

        //- The binary collision kernel
        const roughSphereCollision& kernel() const { return kernel_; }

        //- The collision steps of a time step dt: the largest Courant
        //  number of a parcel sharing its cell over maxCourant, rounded up
        virtual label nCollisionSteps(const scalar dt);

        //- Collide the parcels after the motion of a collision step
        virtual void collide
        (
            const scalar dt,
            const label subStep,
            const label nSteps
        );

        //- Write the fields and put the state in the cloud's state
        virtual void write() const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "DSMCCollision.C"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
