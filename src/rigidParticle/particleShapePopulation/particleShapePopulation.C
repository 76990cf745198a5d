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

#include "particleShapePopulation.H"
#include "checkedRead.H"

// * * * * * * * * * * * * * * * Static Data  * * * * * * * * * * * * * * * //

const Foam::Enum<Foam::particleShapePopulation::ratioDistributionType>
Foam::particleShapePopulation::ratioDistributionNames
({
    { ratioDistributionType::fixed, "fixed" },
    { ratioDistributionType::truncatedNormal, "truncatedNormal" },
});


// * * * * * * * * * * * * * * * Local Functions  * * * * * * * * * * * * * //

namespace
{

} // End anonymous namespace


// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

const Foam::scalar Foam::particleShapePopulation::minAcceptance = 1e-3;


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::scalar Foam::particleShapePopulation::sampleRatio(Random& rnd) const
{
    return sampleRatioOf(rnd);
}


void Foam::particleShapePopulation::ratioDrawsFailed() const
{
    FatalErrorInFunction
        << "100000 draws of the truncated normal ratio law outside [ratioMin,"
        << " ratioMax] = [" << ratioMin_ << ", " << ratioMax_ << "]"
        << exit(FatalError);
}


Foam::scalar Foam::particleShapePopulation::ratioAcceptance() const
{
    const scalar s = ratioStandardDeviation_*std::sqrt(2.0);
    return
        0.5*(std::erf((ratioMax_ - ratioMean_)/s) - std::erf((ratioMin_ - ratioMean_)/s));
}


void Foam::particleShapePopulation::normaliseFractions
(
    const dictionary* dictPtr
)
{
    scalar sum = 0;
    for (const scalar f : fractions_)
    {
        sum += f;
    }
    if (!(sum > 0))
    {
        if (dictPtr)
        {
            FatalIOErrorInFunction(*dictPtr)
                << "Entry 'fractions' has no positive fraction; allowed:"
                << " fractions >= 0, at least one > 0, for the shapes "
                << particleShape::shapeTypeNames << exit(FatalIOError);
        }
        FatalErrorInFunction
            << "No shape with a positive fraction" << exit(FatalError);
    }
    for (scalar& f : fractions_)
    {
        f /= sum;
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::particleShapePopulation::particleShapePopulation(const dictionary& dict)
:
    a_(readCheckedOrDefault(dict, "a", 5e-6, allowedScalars::positive())),
    cut_
    (
        readCheckedOrDefault
        (
            dict, "cut", particleShape::defaultCut, allowedScalars(0, 1, true)
        )
    ),
    fractions_(Zero),
    ratioDistribution_
    (
        ratioDistributionNames.getOrDefault
        (
            "ratioDistribution", dict, ratioDistributionType::truncatedNormal
        )
    ),
    bByA_(readCheckedOrDefault(dict, "bByA", 0.8, allowedScalars(0, 1, true))),
    cByB_(readCheckedOrDefault(dict, "cByB", 1, allowedScalars(0, 1, true))),
    ratioMean_(dict.getOrDefault<scalar>("ratioMean", 0.8)),
    ratioStandardDeviation_
    (
        readCheckedOrDefault
        (
            dict, "ratioStandardDeviation", 0.04, allowedScalars::positive()
        )
    ),
    ratioMin_
    (
        readCheckedOrDefault
        (
            dict, "ratioMin", 0.5, allowedScalars(0, 1, true)
        )
    ),
    ratioMax_
    (
        readCheckedOrDefault
        (
            dict, "ratioMax", 1, allowedScalars(ratioMin_, 1, true)
        )
    )
{
    // ratioMin <= ratioMean <= ratioMax
    checkInRange
    (
        dict, "ratioMean", ratioMean_,
        allowedScalars::closed(ratioMin_, ratioMax_)
    );

    if
    (
        ratioDistribution_ == ratioDistributionType::truncatedNormal
     && ratioAcceptance() < minAcceptance
    )
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'ratioStandardDeviation' = " << ratioStandardDeviation_
            << " leaves only " << ratioAcceptance() << " of the normal law of"
            << " mean " << ratioMean_ << " inside [ratioMin, ratioMax] = ["
            << ratioMin_ << ", " << ratioMax_ << "]; allowed: an acceptance"
            << " of at least " << minAcceptance << " (for this range about"
            << " ratioStandardDeviation <= "
            << 0.4*(ratioMax_ - ratioMin_)/minAcceptance << ")"
            << exit(FatalIOError);
    }

    const dictionary& fracDict = dict.subDict("fractions");
    for (const entry& e : fracDict)
    {
        if (!particleShape::shapeTypeNames.found(e.keyword()))
        {
            FatalIOErrorInFunction(fracDict)
                << "Entry 'fractions' has unknown shape '" << e.keyword()
                << "'; allowed: " << particleShape::shapeTypeNames
                << exit(FatalIOError);
        }
        const particleShape::shapeType type =
            particleShape::shapeTypeNames[e.keyword()];
        fractions_[static_cast<label>(type)] =
            readCheckedOrDefault
            (
                fracDict, e.keyword(), 0, allowedScalars::nonNegative()
            );
    }
    normaliseFractions(&fracDict);
}


Foam::particleShapePopulation::particleShapePopulation
(
    const particleShape::shapeType type,
    const scalar a,
    const scalar bByA,
    const scalar cByB,
    const scalar cut
)
:
    a_(a),
    cut_(cut),
    fractions_(Zero),
    ratioDistribution_(ratioDistributionType::fixed),
    bByA_(bByA),
    cByB_(cByB),
    ratioMean_(0.8),
    ratioStandardDeviation_(0.04),
    ratioMin_(0.5),
    ratioMax_(1)
{
    fractions_[static_cast<label>(type)] = 1;
    // Validates a, the ratios and the cut
    particleShape(type, a, bByA*a, cByB*bByA*a, cut);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::List<Foam::particleShape::shapeType>
Foam::particleShapePopulation::shapeTypes() const
{
    List<particleShape::shapeType> types;
    for (label i = 0; i < particleShape::nShapeTypes; ++i)
    {
        if (fractions_[i] > 0)
        {
            types.append(static_cast<particleShape::shapeType>(i));
        }
    }
    return types;
}


Foam::particleShapePopulation Foam::particleShapePopulation::only
(
    const particleShape::shapeType type
) const
{
    particleShapePopulation single(*this);
    single.fractions_ = Zero;
    single.fractions_[static_cast<label>(type)] = 1;
    return single;
}


Foam::particleShape::shapeType Foam::particleShapePopulation::sampleType
(
    Random& rnd
) const
{
    // A single shape draws nothing
    label last = -1;
    label nPositive = 0;
    for (label i = 0; i < particleShape::nShapeTypes; ++i)
    {
        if (fractions_[i] > 0)
        {
            last = i;
            ++nPositive;
        }
    }
    if (nPositive == 1)
    {
        return static_cast<particleShape::shapeType>(last);
    }

    const scalar u = rnd.sample01<scalar>();
    scalar cumulative = 0;
    for (label i = 0; i < particleShape::nShapeTypes; ++i)
    {
        cumulative += fractions_[i];
        if (fractions_[i] > 0 && u < cumulative)
        {
            return static_cast<particleShape::shapeType>(i);
        }
    }
    return static_cast<particleShape::shapeType>(last);
}


Foam::vector Foam::particleShapePopulation::sampleHalfAxes
(
    const particleShape::shapeType type,
    const scalar a,
    Random& rnd
) const
{
    return sampleHalfAxesOf(type, a, rnd);
}


Foam::particleShape Foam::particleShapePopulation::sample(Random& rnd) const
{
    return sample(sampleType(rnd), rnd);
}


Foam::particleShape Foam::particleShapePopulation::sample
(
    const particleShape::shapeType type,
    Random& rnd
) const
{
    return particleShape(type, sampleHalfAxes(type, a_, rnd), cut_);
}


void Foam::particleShapePopulation::writeEntries(Ostream& os) const
{
    os.writeEntry("a", a_);
    os.writeEntry("cut", cut_);
    os.beginBlock("fractions");
    for (label i = 0; i < particleShape::nShapeTypes; ++i)
    {
        os.writeEntry
        (
            particleShape::shapeTypeNames
            [
                static_cast<particleShape::shapeType>(i)
            ],
            fractions_[i]
        );
    }
    os.endBlock();
    os.writeEntry
    (
        "ratioDistribution", ratioDistributionNames[ratioDistribution_]
    );
    if (ratioDistribution_ == ratioDistributionType::fixed)
    {
        os.writeEntry("bByA", bByA_);
        os.writeEntry("cByB", cByB_);
    }
    else
    {
        os.writeEntry("ratioMean", ratioMean_);
        os.writeEntry("ratioStandardDeviation", ratioStandardDeviation_);
        os.writeEntry("ratioMin", ratioMin_);
        os.writeEntry("ratioMax", ratioMax_);
    }
}


// ************************************************************************* //
