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

//- Read a scalar entry and check lower < value (<=) upper; FatalIOError
//  names the entry and the allowed range
Foam::scalar readInRange
(
    const Foam::dictionary& dict,
    const Foam::word& key,
    const Foam::scalar deflt,
    const Foam::scalar lower,
    const Foam::scalar upper,
    const bool lowerInclusive,
    const Foam::string& rangeText
)
{
    const Foam::scalar value = dict.getOrDefault<Foam::scalar>(key, deflt);
    const bool lowerOk = lowerInclusive ? (value >= lower) : (value > lower);
    if (!(lowerOk && value <= upper))
    {
        FatalIOErrorInFunction(dict)
            << "Entry '" << key << "' = " << value << " is out of range;"
            << " allowed: " << rangeText.c_str()
            << Foam::exit(Foam::FatalIOError);
    }
    return value;
}

} // End anonymous namespace


// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

const Foam::scalar Foam::particleShapePopulation::minAcceptance = 1e-3;


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::scalar Foam::particleShapePopulation::sampleRatio(Random& rnd) const
{
    // The constructor ensures an acceptance of at least minAcceptance, so
    // this bound is never reached by a valid law (probability < 1e-43)
    for (label attempt = 0; attempt < 100000; ++attempt)
    {
        const scalar r =
            ratioMean_ + ratioStandardDeviation_*rnd.GaussNormal<scalar>();
        if (r >= ratioMin_ && r <= ratioMax_)
        {
            return r;
        }
    }
    FatalErrorInFunction
        << "100000 draws of the truncated normal ratio law outside [ratioMin,"
        << " ratioMax] = [" << ratioMin_ << ", " << ratioMax_ << "]"
        << exit(FatalError);
    return ratioMean_;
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
    a_(readInRange(dict, "a", 5e-6, 0, GREAT, false, "a > 0 [m]")),
    cut_
    (
        readInRange
        (
            dict, "cut", particleShape::defaultCut, 0, 1, false,
            "0 < cut <= 1"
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
    bByA_(readInRange(dict, "bByA", 0.8, 0, 1, false, "0 < bByA <= 1")),
    cByB_(readInRange(dict, "cByB", 1, 0, 1, false, "0 < cByB <= 1")),
    ratioMean_(dict.getOrDefault<scalar>("ratioMean", 0.8)),
    ratioStandardDeviation_
    (
        readInRange
        (
            dict, "ratioStandardDeviation", 0.04, 0, GREAT, false,
            "ratioStandardDeviation > 0"
        )
    ),
    ratioMin_
    (
        readInRange(dict, "ratioMin", 0.5, 0, 1, false, "0 < ratioMin <= 1")
    ),
    ratioMax_
    (
        readInRange
        (
            dict, "ratioMax", 1, ratioMin_, 1, false, "ratioMin < ratioMax <= 1"
        )
    )
{
    if (!(ratioMean_ >= ratioMin_ && ratioMean_ <= ratioMax_))
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'ratioMean' = " << ratioMean_ << " is out of range;"
            << " allowed: ratioMin <= ratioMean <= ratioMax ("
            << ratioMin_ << ", " << ratioMax_ << ")" << exit(FatalIOError);
    }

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
            readInRange
            (
                fracDict, e.keyword(), 0, 0, GREAT, true,
                "fraction >= 0"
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
    if (type == particleShape::shapeType::sphere)
    {
        return vector(a, a, a);
    }

    scalar bByA = bByA_;
    scalar cByB = cByB_;
    if (ratioDistribution_ == ratioDistributionType::truncatedNormal)
    {
        bByA = sampleRatio(rnd);
        cByB = sampleRatio(rnd);
    }
    return vector(a, bByA*a, cByB*bByA*a);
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
