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

#include "constantPrSutherlandTransport.H"
#include "IOstreams.H"
#include "checkedRead.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<class Thermo>
Foam::constantPrSutherlandTransport<Thermo>::constantPrSutherlandTransport
(
    const dictionary& dict
)
:
    Thermo(dict),
    As_
    (
        readChecked
        (
            dict.subDict("transport"), "As", allowedScalars::positive()
        )
    ),
    Ts_
    (
        readChecked
        (
            dict.subDict("transport"), "Ts", allowedScalars::positive()
        )
    ),
    Pr_
    (
        readChecked
        (
            dict.subDict("transport"), "Pr", allowedScalars::positive()
        )
    )
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class Thermo>
void Foam::constantPrSutherlandTransport<Thermo>::write(Ostream& os) const
{
    os.beginBlock(this->specie::name());

    Thermo::write(os);

    {
        os.beginBlock("transport");
        os.writeEntry("As", As_);
        os.writeEntry("Ts", Ts_);
        os.writeEntry("Pr", Pr_);
        os.endBlock();
    }

    os.endBlock();
}


// * * * * * * * * * * * * * * * IOstream Operators  * * * * * * * * * * * * //

template<class Thermo>
Foam::Ostream& Foam::operator<<
(
    Ostream& os,
    const constantPrSutherlandTransport<Thermo>& st
)
{
    st.write(os);
    return os;
}


// ************************************************************************* //
