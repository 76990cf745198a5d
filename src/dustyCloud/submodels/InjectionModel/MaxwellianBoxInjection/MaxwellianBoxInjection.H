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
    Foam::MaxwellianBoxInjection

Description
    A uniform "gas" of spherical particles in the whole mesh at time SOI,
    with Maxwellian translational and rotational velocities: the initial
    state of the homogeneous-cooling verification of the DSMC collisions
    (paper sect. 5; tutorials/validation/homogeneousCooling).

    Real particles: number density n [1/m^3] over the mesh volume sum(V)
    (a 2D mesh: area x thickness), diameter d, density rho_p, mass
    m = rho_p pi d^3/6, I = m d^2/10.  Velocities U + sqrt(T_tr/m) xi and
    spins sqrt(T_rot/I) xi' with xi, xi' standard normal 3-vectors, so that
    T_tr = m <|v - U|^2>/3 and T_rot = I <|Omega|^2>/3 [J per particle].

    Two placements:
      - nParcels N: N candidates uniformly in the mesh's bounding box (the
        mesh must be a box), each drawn from its own random stream
        (seed, i): the same cloud on any number of ranks; each rank keeps
        the candidates inside its part.
      - parcelsPerCell K: K parcels uniformly in every cell's bounding box
        (hexahedral, axis-aligned cells, as blockMesh makes; others by
        rejection), streams (seed, cell, k) of the local cell: fast for
        large clouds, but the cloud depends on the decomposition.

    Weights: w_k = w0 (1 + s (2 u_k - 1)) with the spread s = weightSpread
    in [0, 1) and u_k uniform, w0 normalised so that sum(w) = n sum(V)
    exactly (over the mesh, or over each cell with parcelsPerCell).

Usage
    \verbatim
    injectionModel  maxwellianBox;
    maxwellianBoxCoeffs
    {
        SOI             0;          // time of injection [s]
        numberDensity   1.9e12;     // real particles per m^3
        nParcels        8000;       // or: parcelsPerCell 50;
        weightSpread    0;          // [0, 1)
        density         2650;       // rho_p [kg/m^3]
        d               10e-6;      // diameter [m]
        U               (0 0 0);    // mean velocity [m/s]
        Ttr             1.4e-10;    // T_tr [J per particle], > 0
        Trot            1.4e-10;    // T_rot [J per particle], >= 0
        seed            1;
    }
    \endverbatim

    \table
        Property      | Description                          | Required | Default
        SOI           | injection time [s]                   | no  | 0
        numberDensity | real particles per m^3, > 0          | yes |
        nParcels      | parcels in the mesh, >= 1            | one of the two |
        parcelsPerCell | parcels per cell, >= 1              | one of the two |
        weightSpread  | relative spread of weights, [0, 1)   | no  | 0
        density       | particle density, > 0                | yes |
        d             | diameter [m], > 0                    | yes |
        U             | mean velocity [m/s]                  | no  | (0 0 0)
        Ttr           | translational temperature [J], > 0   | yes |
        Trot          | rotational temperature [J], >= 0     | no  | 0
        seed          | random stream, >= 0                  | no  | 1
    \endtable

SourceFiles
    MaxwellianBoxInjection.C

\*---------------------------------------------------------------------------*/

#ifndef MaxwellianBoxInjection_H
#define MaxwellianBoxInjection_H

#include "DustyInjectionModel.H"
#include "Random.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                   Class MaxwellianBoxInjection Declaration
\*---------------------------------------------------------------------------*/

template<class CloudType>
class MaxwellianBoxInjection
:
    public DustyInjectionModel<CloudType>
{
    // Private Data

        scalar SOI_;
        scalar numberDensity_;
        label nParcels_;
        label parcelsPerCell_;
        scalar weightSpread_;
        scalar density_;
        scalar d_;
        vector U0_;
        scalar Ttr_;
        scalar Trot_;
        label seed_;

        //- Injected already (from the cloud's state at a restart)
        bool injected_;


    // Private Member Functions

        //- Add a parcel at x in celli with weight w, velocities from rnd
        void addParcel
        (
            const point& x,
            const label celli,
            const scalar w,
            Random& rnd
        );

        void injectGlobal();

        void injectPerCell();


public:

    //- Runtime type information
    TypeName("maxwellianBox");

    //- Construct from the cloud's properties and the cloud
    MaxwellianBoxInjection(const dictionary& dict, CloudType& cloud);

    //- Destructor
    virtual ~MaxwellianBoxInjection() = default;

    //- Inject the whole cloud at SOI
    virtual void inject();

    virtual bool finished() const { return injected_; }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "MaxwellianBoxInjection.C"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
