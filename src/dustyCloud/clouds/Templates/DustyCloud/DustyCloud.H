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
    Foam::DustyCloud

Description
    A cloud of solid particles moving one-way coupled on a frozen gas field
    (Tsirkunov, Romanyuk & Panfilov, ICAS): drag, Magnus lift and gas torque
    (eqs. 6-9, libparticleForces), injection, wall interaction (sect. 2-3,
    librigidParticle), particle-particle collisions (sect. 5), wall
    statistics by polar angle (Fig. 10) and the particle-phase fields of
    sect. 5 (n_p, alpha_p, w_p, e_p).

    Parcels move in 3D on 2D meshes: only the tracking displacement is
    constrained (see DustyParcel). Nothing of the particles acts on the gas.

    Counters are kept for parcels injected, escaped (per outflow patch),
    deposited on walls and lost (could not be located or tracked); a lost
    parcel is reported, never dropped silently. They, the injection state
    and the wall statistics are written to uniform/lagrangian/<cloud>/ so a
    run restarted from any written time continues as the uninterrupted one.

Usage
    constant/cloudProperties (the cloud name is the solver's -cloud option):
    \verbatim
    frozenGas       { gasTime 0; interpolation cell; }
    maxCo           0.3;         // Courant number on the parcel's cell
    maxSubSteps     10000;       // per parcel and step; beyond: lost
    trackByPosition true;        // in convex cells (false: barycentric)
    drag            { type henderson; }  // gamma: the gas's by default
    lift            { type magnus; }
    torque          { type dennis; }
    injectionModel  cloudBlock;  cloudBlockCoeffs { ... }
    wallInteractionModel nonSphericalRebound; nonSphericalReboundCoeffs {..}
    collisionModel  none;
    cloudFunctions                   // optional, none mandatory
    {
        wallStatistics  { type wallStatistics; centre (0 0 0);
                          stagnationDirection (-1 0 0); binWidth 5;
                          referenceSpeed 600; }
        particleSummary { type particleSummary; }
        phaseFields     { type particlePhaseFields; averagingStart 0; }
        parcelHistory   { type parcelHistory; nParcels 4; }
    }
    \endverbatim
    See CloudFunction for the functions. The wall-interaction model returns
    the record of each impact (wallImpactResult) and the cloud hands it to
    every function.

SourceFiles
    DustyCloudI.H
    DustyCloud.C

\*---------------------------------------------------------------------------*/

#ifndef DustyCloud_H
#define DustyCloud_H

#include "Cloud.H"
#include "fvMesh.H"
#include "IOdictionary.H"
#include "localIOdictionary.H"
#include "frozenGas.H"
#include "cloudScenario.H"
#include "dragModel.H"
#include "liftModel.H"
#include "torqueModel.H"
#include "particleShape.H"
#include "CloudFunctionList.H"
#include "cellPlanes.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

// Forward declaration of submodel families
template<class CloudType> class DustyInjectionModel;
template<class CloudType> class DustyWallInteractionModel;
template<class CloudType> class DustyCollisionModel;

/*---------------------------------------------------------------------------*\
                         Class DustyCloud Declaration
\*---------------------------------------------------------------------------*/

template<class ParcelType>
class DustyCloud
:
    public Cloud<ParcelType>
{
public:

    typedef ParcelType parcelType;
    typedef DustyCloud<ParcelType> dustyCloudType;


private:

    // Private Data

        const word cloudName_;

        const fvMesh& mesh_;

        //- constant/<cloudName>Properties
        IOdictionary properties_;

        //- Run state: counters, injection state (uniform/lagrangian/<cloud>),
        //  one file per rank
        localIOdictionary state_;

        //- The solver's frozen gas
        const frozenGas& gas_;

        //- What it samples and writes (written by the const writeFields)
        mutable CloudFunctionList<DustyCloud<ParcelType>> functions_;

        //- What this run is made with (compared at a restart)
        cloudScenario scenario_;

        scalar maxCo_;

        label maxSubSteps_;

        //- Follow parcels by position inside convex cells (cellPlanes; with
        //  cell interpolation), the barycentric state set only at boundary
        //  faces and at the end of a step
        bool trackByPosition_;

        //- Cell length for the Courant limit: V^(1/nD) of the solved
        //  directions (a 2D cell of depth dz: sqrt(V/dz))
        scalarField cellLength_;

        //- Face planes of the convex cells (the in-cell test of
        //  DustyParcel::move)
        cellPlanes cellPlanes_;

        autoPtr<dragModel> drag_;
        autoPtr<liftModel> lift_;
        autoPtr<torqueModel> torque_;

        //- The slip-independent parts of the rates of one particle size
        //  and density in one gas state (the models' prepare)
        struct preparedRates
        {
            //- The radius and density they were prepared for (-1: none)
            scalar r = -1;
            scalar rhop = -1;

            dragModel::prepared drag;
            liftModel::prepared lift;
            torqueModel::prepared torque;
        };

        //- With cell interpolation (the gas of a cell is its cell value):
        //  the prepared rates of each cell for the radius and density
        //  last used there (prepared anew for another); empty otherwise
        mutable List<preparedRates> cellRates_;

        //- Cut depth of cutPrism parcels (cloud-wide, from the injection)
        scalar cutDepth_;

        autoPtr<DustyInjectionModel<DustyCloud<ParcelType>>> injection_;
        autoPtr<DustyWallInteractionModel<DustyCloud<ParcelType>>> wallInteraction_;
        autoPtr<DustyCollisionModel<DustyCloud<ParcelType>>> collision_;

        // Counters (real-parcel counts on this rank since the start)
        label nInjected_;
        label nDeposited_;
        label nLost_;
        label nWallHits_;

        //- Impacts: wall hits moving into the wall (handed to the
        //  wall-interaction model)
        label nImpacts_;

        //- Parcels escaped per non-processor patch (the patches every rank
        //  has, in the same order)
        labelList nEscaped_;

        //- Mass and kinetic energy of the real particles injected [kg, J]
        scalar injectedMass_;
        scalar injectedEnergy_;

        //- Rate of lost-parcel warnings
        label nLostWarnings_;


    // Private Member Functions

        void calcCellLengths();

        //- Prepare the rates of parcel p in gas g
        inline void prepareRates
        (
            const parcelType& p,
            const frozenGas::state& g,
            preparedRates& pr
        ) const;

        //- Check the start time's state (a complete time must have one, made
        //  with the same inputs) and take over its counters and sums
        void readState(const bool newParameters);

        void setCounters(const dictionary& c);

        void writeState() const;

        //- Entries of the old layout (before cloudFunctions) are refused
        void checkObsoleteEntries() const;

        //- No copy
        DustyCloud(const DustyCloud&) = delete;
        void operator=(const DustyCloud&) = delete;


public:

    // Constructors

        //- Construct on the solver's frozen gas (which must outlive it);
        //  read parcels of the current time if any. A restart whose inputs
        //  differ from those its state was made with stops with the
        //  differences named, unless newParameters
        DustyCloud
        (
            const word& cloudName,
            const frozenGas& gas,
            const bool newParameters = false
        );


    //- Destructor
    virtual ~DustyCloud();


    // Member Functions

        // Access

            const word& cloudName() const { return cloudName_; }
            const fvMesh& mesh() const { return mesh_; }
            const dictionary& properties() const { return properties_; }
            const frozenGas& gas() const { return gas_; }
            scalar maxCo() const { return maxCo_; }
            label maxSubSteps() const { return maxSubSteps_; }
            bool trackByPosition() const { return trackByPosition_; }
            scalar cellLength(const label celli) const
            {
                return cellLength_[celli];
            }
            const cellPlanes& planes() const { return cellPlanes_; }
            scalar cutDepth() const { return cutDepth_; }
            void setCutDepth(const scalar c) { cutDepth_ = c; }

            const dragModel& drag() const { return *drag_; }
            const liftModel& lift() const { return *lift_; }
            const torqueModel& torque() const { return *torque_; }

            DustyInjectionModel<DustyCloud<ParcelType>>& injection()
            {
                return *injection_;
            }
            DustyWallInteractionModel<DustyCloud<ParcelType>>& wallInteraction()
            {
                return *wallInteraction_;
            }
            DustyCollisionModel<DustyCloud<ParcelType>>& collision()
            {
                return *collision_;
            }
            const CloudFunctionList<DustyCloud<ParcelType>>& functions()
            const
            {
                return functions_;
            }

            //- The run state dictionary (submodels keep their state there)
            dictionary& state() { return state_; }


        // Parcel properties

            //- The shape of a parcel
            inline particleShape shape(const parcelType& p) const;

            //- Volume-equivalent radius [m]
            inline scalar radius(const parcelType& p) const;

            //- Mass of one real particle [kg]
            inline scalar mass(const parcelType& p) const;

            //- Inertia tensor of one real particle in the world frame
            inline tensor inertia(const parcelType& p) const;

            //- Kinetic energy (translation + rotation) of one particle [J]
            inline scalar kineticEnergy(const parcelType& p) const;

            //- Rates of the parcel's motion at velocity U and spin omega:
            //  drag rate k [1/s], Magnus acceleration aM [m/s^2] and
            //  rotational rate kOmega [1/s] (see DustyParcel) in the gas
            //  of cell celli (with cell interpolation: its cell value,
            //  whose slip-independent parts are prepared once per cell and
            //  particle size)
            inline void rates
            (
                const parcelType& p,
                const label celli,
                const frozenGas::state& gas,
                const vector& U,
                const vector& omega,
                scalar& k,
                vector& aM,
                scalar& kOmega
            ) const;


        // Events (called by the parcels)

            //- A parcel reached a wall face; nw is the outward normal.
            //  Applies the wall-interaction model and records the impact.
            //  Returns false if the parcel is to be removed.
            bool wallImpact(parcelType& p, const label patchi, const vector& nw);

            //- A parcel left through an outflow patch
            void recordEscape(const parcelType& p, const label patchi);

            //- A parcel could not be tracked; it is removed and reported
            void recordLost(const parcelType& p, const char* why);

            //- A new parcel could not be located in the mesh
            void recordLostInjection(const point& position, const char* why);

            //- Add a new parcel
            void addParcel(parcelType* p);


        // Evolution

            //- One time step: inject, move, collide, sample
            void evolve();

            //- Parcels on all ranks
            label nParcelsTotal() const;

            //- Total injected (all ranks)
            label nInjectedTotal() const;

            //- Wall impacts (all ranks)
            label nImpactsTotal() const;

            //- This rank's counters (or the totals over all ranks,
            //  collective): injected, deposited, lost, wallHits, impacts,
            //  escaped (per non-processor patch), injectedMass,
            //  injectedEnergy
            dictionary counters(const bool total) const;

            //- True once injection has finished and no parcel is left
            bool finished() const;

            //- One progress line
            void info(const scalar stepWallTime) const;


        // I-O

            //- Write parcels, the state and the cloud functions' output
            virtual void writeFields() const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#include "DustyCloudI.H"

#ifdef NoRepository
    #include "DustyCloud.C"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
