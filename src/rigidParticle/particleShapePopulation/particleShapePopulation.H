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
    Foam::particleShapePopulation

Description
    A population of particle shapes to draw from (doc/model-readings.md sect. 4,
    paper section 2 "validation mixture"): one shape or a mixture of the
    shapes of Foam::particleShape in given fractions, with the half-axis a
    fixed and the axis ratios b/a and c/b either fixed or independent
    normal variables truncated to a range.  The paper's validation mixture
    is the four shapes in equal parts with b/a, c/b ~ N(0.8, 0.04^2)
    truncated to [0.5, 1]; its cylinder case (Fig. 9) uses one shape with
    fixed b/a = c/a = 0.8, i.e. bByA 0.8, cByB 1.

    The truncated normal is sampled by rejection (mean inside the range is
    required, so at least half the draws are accepted).  Spheres draw no
    ratios.  Every draw comes from the Foam::Random given by the caller.

Usage
    \verbatim
    population
    {
        a                   5e-6;       // half-axis a [m] (L_xi = 2a)
        cut                 0.5;        // cutPrism cut depth (0, 1]
        fractions                       // relative, normalised to sum 1
        {
            sphere      1;
            ellipsoid   1;
            prism       1;
            cutPrism    1;
        }
        ratioDistribution   truncatedNormal;    // truncatedNormal | fixed

        // truncatedNormal (b/a and c/b independent), defaults:
        ratioMean               0.8;
        ratioStandardDeviation  0.04;
        ratioMin                0.5;    // > 0
        ratioMax                1;      // <= 1

        // fixed (defaults 0.8 and 1, Fig. 9):
        bByA                0.8;        // (0, 1]
        cByB                1;          // (0, 1]
    }
    \endverbatim

    Bad entries raise a FatalIOError naming the entry and its allowed range.

SourceFiles
    particleShapePopulation.C

\*---------------------------------------------------------------------------*/

#ifndef particleShapePopulation_H
#define particleShapePopulation_H

#include "particleShape.H"
#include "FixedList.H"
#include "Random.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                   Class particleShapePopulation Declaration
\*---------------------------------------------------------------------------*/

class particleShapePopulation
{
public:

    // Public Data Types

        //- How the axis ratios b/a and c/b are given
        enum class ratioDistributionType
        {
            fixed,
            truncatedNormal
        };

        static const Enum<ratioDistributionType> ratioDistributionNames;


private:

    // Private Data

        //- Half-axis a [m]
        scalar a_;

        //- cutPrism cut depth
        scalar cut_;

        //- Normalised fractions per shape type (indexed by typeIndex)
        FixedList<scalar, particleShape::nShapeTypes> fractions_;

        ratioDistributionType ratioDistribution_;

        //- Fixed ratios
        scalar bByA_;
        scalar cByB_;

        //- Truncated normal
        scalar ratioMean_;
        scalar ratioStandardDeviation_;
        scalar ratioMin_;
        scalar ratioMax_;


    // Private Member Functions

        //- One draw of the truncated normal
        scalar sampleRatio(Random& rnd) const;

        //- The same for any generator with Random's GaussNormal<scalar>()
        template<class Rng>
        inline scalar sampleRatioOf(Rng& rnd) const;

        //- FatalError: no draw of the truncated normal inside the range
        void ratioDrawsFailed() const;

        //- Probability of a normal draw inside [ratioMin, ratioMax]
        scalar ratioAcceptance() const;

        //- Normalise the fractions, FatalIOError when none is positive
        void normaliseFractions(const dictionary* dictPtr);


public:

    //- Smallest accepted probability of a normal ratio draw inside
    //  [ratioMin, ratioMax] (a broader law is refused, not sampled forever)
    static const scalar minAcceptance;


    // Constructors

        //- Construct from a dictionary (see Usage)
        explicit particleShapePopulation(const dictionary& dict);

        //- Construct a single shape with fixed ratios
        particleShapePopulation
        (
            const particleShape::shapeType type,
            const scalar a,
            const scalar bByA,
            const scalar cByB,
            const scalar cut = particleShape::defaultCut
        );


    // Member Functions

        //- Normalised fraction of a shape type
        scalar fraction(const particleShape::shapeType type) const
        {
            return fractions_[static_cast<label>(type)];
        }

        //- Shape types with a positive fraction, in typeIndex order
        List<particleShape::shapeType> shapeTypes() const;

        //- The same population restricted to one shape type (fraction 1)
        particleShapePopulation only(const particleShape::shapeType type) const;

        scalar a() const { return a_; }
        scalar cut() const { return cut_; }
        ratioDistributionType ratioDistribution() const
        {
            return ratioDistribution_;
        }

        //- Draw a shape type by the fractions
        particleShape::shapeType sampleType(Random& rnd) const;

        //- Draw the half-axes (a, b, c) of a shape of the given type with
        //  half-axis a
        vector sampleHalfAxes
        (
            const particleShape::shapeType type,
            const scalar a,
            Random& rnd
        ) const;

        //- Draw a shape: type by the fractions, then the ratios
        particleShape sample(Random& rnd) const;

        //- Draw a shape of the given type (ratios by the distribution)
        particleShape sample
        (
            const particleShape::shapeType type,
            Random& rnd
        ) const;

        //- sampleHalfAxes for any generator with Random's
        //  GaussNormal<scalar>() (the same draws, the same half-axes: the
        //  sampler's inline copy of Random calls it)
        template<class Rng>
        inline vector sampleHalfAxesOf
        (
            const particleShape::shapeType type,
            const scalar a,
            Rng& rnd
        ) const;

        //- sample(type, rnd) for any such generator
        template<class Rng>
        inline particleShape sampleOf
        (
            const particleShape::shapeType type,
            Rng& rnd
        ) const
        {
            return particleShape(type, sampleHalfAxesOf(type, a_, rnd), cut_);
        }

        //- Write the dictionary entries of the Usage section
        void writeEntries(Ostream& os) const;
};


// * * * * * * * * * * * * * Inline Member Functions * * * * * * * * * * * * //

template<class Rng>
inline scalar particleShapePopulation::sampleRatioOf(Rng& rnd) const
{
    // The constructor ensures an acceptance of at least minAcceptance, so
    // this bound is never reached by a valid law (probability < 1e-43)
    for (label attempt = 0; attempt < 100000; ++attempt)
    {
        const scalar r =
            ratioMean_
          + ratioStandardDeviation_*rnd.template GaussNormal<scalar>();
        if (r >= ratioMin_ && r <= ratioMax_)
        {
            return r;
        }
    }
    ratioDrawsFailed();
    return ratioMean_;
}


template<class Rng>
inline vector particleShapePopulation::sampleHalfAxesOf
(
    const particleShape::shapeType type,
    const scalar a,
    Rng& rnd
) const
{
    if (type == particleShape::shapeType::sphere)
    {
        return vector(a, a, a);
    }

    scalar bByA = bByA_;
    scalar cByB = cByB_;
    if (ratioDistribution_ == ratioDistributionType::truncatedNormal)
    {
        bByA = sampleRatioOf(rnd);
        cByB = sampleRatioOf(rnd);
    }
    return vector(a, bByA*a, cByB*bByA*a);
}


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
