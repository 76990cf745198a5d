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
    Foam::CloudBlockInjection

Description
    The particle cloud of Fig. 8 of Tsirkunov, Romanyuk & Panfilov: a block
    of length L (along x, the free stream) and width B (along y), spanning
    the mesh in z, filled at time SOI with nParcels parcels at uniformly
    random positions, particle volume fraction alpha_p (real particles per
    parcel nParticle = alpha_p V_block / sum of the parcels' particle
    volumes, the same for every parcel), sizes from a sizeDistribution,
    shapes from a particleShapePopulation (librigidParticle) with a
    uniformly random orientation on SO(3), and the velocity of the local gas
    (or a given one).

    Every candidate parcel i draws its properties from its own random
    stream (seed, i), so the cloud is the same whatever the number of ranks
    and is never re-drawn at a restart (the injection state is kept in the
    cloud's state dictionary).

    positionSampling stratified places the same candidates by Latin
    hypercube sampling: each of the nParcels equal slices of the block along
    x, along y (and along z in 3D) holds exactly one candidate; which slice
    is a random permutation per direction (streams (seed, -1 - direction)),
    where in its slice is the candidate's own uniform draw. The positions
    are still uniform in the block, so every mean is unbiased, but a
    wall statistic that depends smoothly on where a parcel starts (the
    impact angle theta on y) has a much smaller variance than with
    independent positions; sizes, shapes and orientations are those of the
    random sampling. A standard error computed from the parcels as if
    independent (targetError, the wall statistics' stderr) overstates the
    error of a stratified run; the spread over independent seeds, or over
    targetError's realisations (errorEstimate realisations), is exact.

    Candidates are located by a walk from the previous candidate's cell
    (positions sorted in strips), the octree only as a fall-back: a few
    microseconds per parcel. A candidate found on no rank is counted as lost
    and reported.

Usage
    \verbatim
    injectionModel  cloudBlock;
    cloudBlockCoeffs
    {
        SOI             0;              // time of injection [s]
        origin          (-0.12 -0.01 0);// corner of smallest x, y [m]
        length          0.1;            // L [m]
        width           0.02;           // B [m]
        volumeFraction  1e-4;           // alpha_p in (0, 1)
        nParcels        10000;
        density         2650;           // rho_p [kg/m^3]
        velocity        gas;            // gas | (Ux Uy Uz) [m/s]
        omega           (0 0 0);        // [rad/s]
        seed            1;
        positionSampling random;        // optional: random (default) |
                                        // stratified (Latin hypercube)
        sizeDistribution { type fixed; d 10e-6; }
        maxParticleSize 1e-3;           // optional [m]; default 1 % of the
                                        // mesh's smallest extent: larger
                                        // particles are refused
        shapes                          // particleShapePopulation
        {
            fractions { sphere 1; }
            ratioDistribution fixed; bByA 0.8; cByB 1;
        }
    }
    \endverbatim

SourceFiles
    CloudBlockInjection.C

\*---------------------------------------------------------------------------*/

#ifndef CloudBlockInjection_H
#define CloudBlockInjection_H

#include "DustyInjectionModel.H"
#include "sizeDistribution.H"
#include "particleShapePopulation.H"
#include "meshSearch.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*                     Class CloudBlockInjection Declaration
\*---------------------------------------------------------------------------*/

template<class CloudType>
class CloudBlockInjection
:
    public DustyInjectionModel<CloudType>
{
protected:

    // Protected Data

        scalar SOI_;
        vector origin_;
        scalar length_;
        scalar width_;
        scalar volumeFraction_;
        label nParcels_;
        scalar density_;
        bool gasVelocity_;
        vector U0_;
        vector omega0_;
        label seed_;

        //- Positions by Latin hypercube sampling (positionSampling
        //  stratified), independent uniform ones else
        bool stratified_;

        autoPtr<sizeDistribution> size_;
        particleShapePopulation shapes_;

        //- Injected already (from the cloud's state at a restart)
        bool injected_;

        //- The realisation (0: the first; see newRealisation): candidate i
        //  of realisation k draws from stream (seed, i, k) and is parcel
        //  k nParcels + i
        label realisation_;

        //- Time taken to locate the parcels [s]
        scalar locateTime_;

        //- The candidates' positions (the same on every rank); their other
        //  properties are drawn again from their streams when injected
        List<point> positions_;

        //- Real particles per parcel
        scalar nParticle_;

        //- Global bounds of the mesh (set by generate(), collective)
        boundBox globalBounds_;

        //- Cell search (walk from a seed cell; its octree built once)
        mutable autoPtr<meshSearch> search_;


    // Protected Member Functions

        //- The cell holding x (walk from seedCell if >= 0, octree else);
        //  -1 if not in this rank's mesh
        label findCell(const point& x, const label seedCell) const;

        //- The block's lower end lo and extent span along direction d
        //  (origin and length, width; along z the mesh's global bounds)
        void blockExtent(const direction d, scalar& lo, scalar& span) const;

        //- Draw candidate i from its own random stream (seed, i)
        void drawCandidate
        (
            const label i,
            point& x,
            label& shapeType,
            vector& halfAxes,
            quaternion& orientation
        ) const;

        //- Draw the candidates' positions and the weight nParticle
        void generate();

        //- Move each candidate of positions_ into its Latin hypercube
        //  slice of each solved direction, keeping its place in the slice
        void stratify();

        //- Refuse particles larger than maxParticleSize, warn of fewer
        //  than one real particle per parcel
        void checkSizes(const scalar maxSize) const;

        //- Add candidate i at position x in cell celli
        void addCandidate(const label i, const point& x, const label celli);

public:

    //- Runtime type information
    TypeName("cloudBlock");

    //- Construct from the cloud's properties and the cloud
    CloudBlockInjection(const dictionary& dict, CloudType& cloud);

    //- Construct for a derived model of the given type (its <type>Coeffs)
    CloudBlockInjection
    (
        const dictionary& dict,
        CloudType& cloud,
        const word& type
    );

    //- Destructor
    virtual ~CloudBlockInjection() = default;

    //- Inject the whole block at SOI
    virtual void inject();

    virtual bool finished() const { return injected_; }

    //- A further realisation from now (streams (seed, i, k + 1))
    virtual bool newRealisation();

    //- Draw the candidates and check their sizes
    virtual void check() { generate(); }

    //- Seconds spent locating parcels in the mesh
    scalar locateTime() const { return locateTime_; }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "CloudBlockInjection.C"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
