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
    Foam::particleShape

Description
    Geometry and mass properties of one rigid particle of the shapes of
    Fig. 2 of Tsirkunov, Romanyuk & Panfilov ("Modeling and simulation of
    dusty gas flow in aerodynamics", ICAS): sphere, ellipsoid, rectangular
    parallelepiped ("prism") and parallelepiped with cut vertices
    ("cutPrism"), as read in doc/model-readings.md sect. 4.

    Body frame: origin at the centre of mass, axes xi, eta, zeta (x, y, z)
    along the principal axes of inertia; half-axes a >= b >= c > 0 along
    them, so L_xi = 2a is the particle's "size".
      - sphere:    radius a (b and c are set to a).
      - ellipsoid: (x/a)^2 + (y/b)^2 + (z/c)^2 <= 1.
      - prism:     |x| <= a, |y| <= b, |z| <= c.
      - cutPrism:  the prism with each of its 8 corners cut off by the plane
                   through the three points at distance cut*a, cut*b, cut*c
                   from the corner along its three edges, i.e. the prism
                   intersected with |x|/a + |y|/b + |z|/c <= 3 - cut,
                   0 < cut <= 1 (cut = 1: the planes meet at the edges'
                   mid-points).  Default cut = 0.5.

    Exact properties (m = rho*V; moments about the body axes):
      - sphere:    V = 4/3 pi a^3,  J = 2/5 m a^2
      - ellipsoid: V = 4/3 pi a b c, J_xi = m (b^2 + c^2)/5 (cyclic)
      - prism:     V = 8 a b c,      J_xi = m (b^2 + c^2)/3 (cyclic)
      - cutPrism:  V = 8 a b c (1 - cut^3/6),
                   J_xi = m (b^2 + c^2) [8/3 - k^3(20 - 10k + 2k^2)/15]
                          / [8 (1 - k^3/6)],   k = cut
                   (the prism minus 8 corner tetrahedra, whose second
                   moments are V_t/20 [sum_i v_i v_i + (sum_i v_i)^2];
                   doc/derivations.md sect. 5).

    Contact point (doc/model-readings.md sect. 3): for a flat wall with unit normal n
    (body frame, pointing from the wall into the gas) the point of the body
    lowest along n, i.e. the support point in direction -n.  Where an edge
    or a face of a prism or cutPrism is lowest (to within a relative
    tolerance featureTolerance = 1e-9 on the direction's components) its
    geometric centre is returned; the ellipsoid's point is the analytic
    support point D^2 d/|D d|, D = diag(a, b, c).

    Compact storage for a parcel: typeIndex() (a label), halfAxes() (a
    vector) and cut(); particleShape(label, vector, cut) re-constructs the
    shape in a few flops.

Usage
    From a dictionary:
    \verbatim
    shape       cutPrism;        // sphere | ellipsoid | prism | cutPrism
    halfAxes    (5e-6 4e-6 3.2e-6);  // a >= b >= c > 0 [m]
    cut         0.5;             // cutPrism only, 0 < cut <= 1 (default 0.5)
    \endverbatim

SourceFiles
    particleShape.C
    particleShapeI.H

\*---------------------------------------------------------------------------*/

#ifndef particleShape_H
#define particleShape_H

#include "vector.H"
#include "tensor.H"
#include "Enum.H"
#include "dictionary.H"
#include "mathematicalConstants.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                        Class particleShape Declaration
\*---------------------------------------------------------------------------*/

class particleShape
{
public:

    // Public Data Types

        //- The shapes of Fig. 2
        enum class shapeType : label
        {
            sphere = 0,
            ellipsoid = 1,
            prism = 2,
            cutPrism = 3
        };

        //- Names of the shapes, as used in dictionaries
        static const Enum<shapeType> shapeTypeNames;

        //- Number of shape types
        static constexpr label nShapeTypes = 4;

        //- Default cut depth of cutPrism (fraction of each half-edge)
        static const scalar defaultCut;

        //- Relative tolerance on the direction's components below which an
        //  edge or face is taken as touching (its centre is the contact)
        static const scalar featureTolerance;


private:

    // Private Data

        shapeType type_;

        //- Half-axes (a b c) along xi, eta, zeta
        vector halfAxes_;

        //- Cut depth of cutPrism (fraction of each half-edge)
        scalar cut_;

        //- Volume
        scalar volume_;

        //- Principal moments of inertia per unit mass (body frame)
        vector inertiaPerMass_;

        //- Radius of the smallest centred sphere holding the body
        scalar boundingRadius_;


    // Private Member Functions

        //- Check a >= b >= c > 0 and the cut; FatalIOError names the entry
        //  when a dictionary is given, FatalError otherwise
        void check(const dictionary* dictPtr) const;

        //- Volume, inertia and bounding radius from type and half-axes
        inline void calcProperties();

        //- The half-axes and cut are in range (check() reports them if
        //  not)
        inline bool inRange() const;


public:

    // Constructors

        //- Construct from type, half-axes (a b c) and cut depth
        inline particleShape
        (
            const shapeType type,
            const vector& halfAxes,
            const scalar cut = defaultCut
        );

        //- Construct from type, a, b, c and cut depth
        particleShape
        (
            const shapeType type,
            const scalar a,
            const scalar b,
            const scalar c,
            const scalar cut = defaultCut
        );

        //- Re-construct from compact storage (typeIndex(), halfAxes(), cut())
        particleShape
        (
            const label typeIndex,
            const vector& halfAxes,
            const scalar cut = defaultCut
        );

        //- Construct from a dictionary (see Usage)
        explicit particleShape(const dictionary& dict);


    // Member Functions

        // Access

            shapeType type() const { return type_; }
            label typeIndex() const { return static_cast<label>(type_); }
            const word& typeName() const { return shapeTypeNames[type_]; }
            const vector& halfAxes() const { return halfAxes_; }
            scalar a() const { return halfAxes_.x(); }
            scalar b() const { return halfAxes_.y(); }
            scalar c() const { return halfAxes_.z(); }
            scalar cut() const { return cut_; }


        // Mass properties

            //- Exact volume
            scalar volume() const { return volume_; }

            //- Mass for material density rho
            scalar mass(const scalar rho) const { return rho*volume_; }

            //- Principal moments of inertia (J_xi, J_eta, J_zeta) for rho
            vector momentOfInertia(const scalar rho) const
            {
                return mass(rho)*inertiaPerMass_;
            }

            //- Principal moments of inertia per unit mass
            const vector& inertiaPerMass() const { return inertiaPerMass_; }

            //- Inertia tensor in the body frame (diagonal) for rho
            tensor inertiaTensor(const scalar rho) const;

            //- Radius of the sphere of the same volume
            scalar volumeEquivalentRadius() const;

            //- Radius of the smallest centred sphere holding the body
            scalar boundingRadius() const { return boundingRadius_; }


        // Geometry (body frame)

            //- Support distance max_{x in body} x & d for a unit vector d:
            //  the height of the centre above a wall of normal -d touched
            //  by the body
            inline scalar supportDistance(const vector& d) const;

            //- supportDistance for a shape known to be of type Type (the
            //  same arithmetic without the dispatch on the type: the
            //  rebound kernel is compiled once per type)
            template<shapeType Type>
            inline scalar supportDistanceOf(const vector& d) const;

            //- Support point: the body's farthest point in the unit
            //  direction d (centre of the edge/face where not unique)
            inline vector supportPoint(const vector& d) const;

            //- supportPoint for a shape known to be of type Type
            template<shapeType Type>
            inline vector supportPointOf(const vector& d) const;

            //- Contact point with a flat wall of unit normal n (from the
            //  wall into the gas): the lowest point, supportPoint(-n)
            vector contactPoint(const vector& n) const
            {
                return supportPoint(-n);
            }

            //- True if the body-frame point p is in the body (or on it)
            bool contains(const vector& p) const;


        // Write

            //- Write the dictionary entries of the Usage section
            void writeEntries(Ostream& os) const;
};


//- Output as its dictionary entries
Ostream& operator<<(Ostream& os, const particleShape& shape);


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#include "particleShapeI.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
