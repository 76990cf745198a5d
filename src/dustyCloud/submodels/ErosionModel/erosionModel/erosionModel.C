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

#include "erosionModel.H"
#include "checkedRead.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(erosionModel, 0);
    defineRunTimeSelectionTable(erosionModel, dictionary);
}

const Foam::wordList Foam::erosionModel::materials({"aluminium", "steel"});


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::erosionModel::erosionModel(const dictionary& dict, const word& type)
:
    wallMaterial_(dict.get<word>("wallMaterial")),
    coeffs_(dict.subOrEmptyDict(type + "Coeffs")),
    wallDensity_(0)
{
    if (!materials.found(wallMaterial_))
    {
        FatalIOErrorInFunction(dict)
            << "wallMaterial " << wallMaterial_ << " unknown; materials with"
            << " defaults are " << materials << exit(FatalIOError);
    }

    // Handbook densities: aluminium alloy 6061, carbon steel
    wallDensity_ =
        readCheckedOrDefault
        (
            dict, "wallDensity", materialIndex() == 0 ? 2700 : 7850,
            allowedScalars::positive()
        );
}


// * * * * * * * * * * * * * * * * Selector  * * * * * * * * * * * * * * * * //

Foam::autoPtr<Foam::erosionModel> Foam::erosionModel::New
(
    const dictionary& dict
)
{
    const word modelType(dict.get<word>("model"));

    auto cstrIter = dictionaryConstructorTablePtr_->cfind(modelType);

    if (!cstrIter.found())
    {
        FatalIOErrorInLookup
        (
            dict,
            "erosion model",
            modelType,
            *dictionaryConstructorTablePtr_
        ) << exit(FatalIOError);
    }

    return autoPtr<erosionModel>(cstrIter()(dict, modelType));
}


// * * * * * * * * * * * * * Protected Member Functions * * * * * * * * * * //

Foam::label Foam::erosionModel::materialIndex() const
{
    return materials.find(wallMaterial_);
}


Foam::scalar Foam::erosionModel::readCoeff
(
    const word& name,
    const scalar aluminium,
    const scalar steel,
    const scalar lower,
    const scalar upper
) const
{
    return readCheckedOrDefault
    (
        coeffs_, name, materialIndex() == 0 ? aluminium : steel,
        allowedScalars::closed(lower, upper)
    );
}


// ************************************************************************* //
