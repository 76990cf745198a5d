/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | dustyFoam: dusty-gas flow on OpenFOAM v1912
   \\    /   O peration     |
    \\  /    A nd           | Copyright (C) 2026 dustyFoam authors
     \\/     M anipulation  |
-------------------------------------------------------------------------------
License
    This file is part of dustyFoam, built on OpenFOAM.

    OpenFOAM is free software: you can redistribute it and/or modify it
    under the terms of the GNU General Public License as published by
    the Free Software Foundation, either version 3 of the License, or
    (at your option) any later version.

    OpenFOAM is distributed in the hope that it will be useful, but WITHOUT
    ANY WARRANTY; without even the implied warranty of MERCHANTABILITY or
    FITNESS FOR A PARTICULAR PURPOSE.  See the GNU General Public License
    for more details.

    You should have received a copy of the GNU General Public License
    along with OpenFOAM.  If not, see <http://www.gnu.org/licenses/>.

\*---------------------------------------------------------------------------*/

#include "constantPrSutherlandTransport.H"
#include "IOstreams.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

template<class Thermo>
Foam::scalar Foam::constantPrSutherlandTransport<Thermo>::readPositive
(
    const dictionary& dict,
    const word& name
)
{
    const dictionary& coeffs = dict.subDict("transport");
    const scalar value = coeffs.get<scalar>(name);

    if (!(value > 0))
    {
        FatalIOErrorInFunction(coeffs)
            << "constantPrSutherland transport: entry '" << name << "' = "
            << value << " in " << coeffs.name()
            << " must be positive (range (0, inf))" << nl
            << exit(FatalIOError);
    }

    return value;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<class Thermo>
Foam::constantPrSutherlandTransport<Thermo>::constantPrSutherlandTransport
(
    const dictionary& dict
)
:
    Thermo(dict),
    As_(readPositive(dict, "As")),
    Ts_(readPositive(dict, "Ts")),
    Pr_(readPositive(dict, "Pr"))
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
