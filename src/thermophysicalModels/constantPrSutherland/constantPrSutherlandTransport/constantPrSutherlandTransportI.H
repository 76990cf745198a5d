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

#include "specie.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<class Thermo>
inline Foam::constantPrSutherlandTransport<Thermo>::constantPrSutherlandTransport
(
    const Thermo& t,
    const scalar As,
    const scalar Ts,
    const scalar Pr
)
:
    Thermo(t),
    As_(As),
    Ts_(Ts),
    Pr_(Pr)
{}


template<class Thermo>
inline Foam::constantPrSutherlandTransport<Thermo>::constantPrSutherlandTransport
(
    const word& name,
    const constantPrSutherlandTransport& st
)
:
    Thermo(name, st),
    As_(st.As_),
    Ts_(st.Ts_),
    Pr_(st.Pr_)
{}


template<class Thermo>
inline Foam::autoPtr<Foam::constantPrSutherlandTransport<Thermo>>
Foam::constantPrSutherlandTransport<Thermo>::clone() const
{
    return autoPtr<constantPrSutherlandTransport<Thermo>>::New(*this);
}


template<class Thermo>
inline Foam::autoPtr<Foam::constantPrSutherlandTransport<Thermo>>
Foam::constantPrSutherlandTransport<Thermo>::New(const dictionary& dict)
{
    return autoPtr<constantPrSutherlandTransport<Thermo>>::New(dict);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class Thermo>
inline Foam::scalar Foam::constantPrSutherlandTransport<Thermo>::mu
(
    const scalar p,
    const scalar T
) const
{
    return As_*::sqrt(T)/(1.0 + Ts_/T);
}


template<class Thermo>
inline Foam::scalar Foam::constantPrSutherlandTransport<Thermo>::kappa
(
    const scalar p,
    const scalar T
) const
{
    return mu(p, T)*this->Cp(p, T)/Pr_;
}


template<class Thermo>
inline Foam::scalar Foam::constantPrSutherlandTransport<Thermo>::alphah
(
    const scalar p,
    const scalar T
) const
{
    return mu(p, T)/Pr_;
}


// * * * * * * * * * * * * * * * Member Operators  * * * * * * * * * * * * * //

template<class Thermo>
inline void Foam::constantPrSutherlandTransport<Thermo>::operator+=
(
    const constantPrSutherlandTransport<Thermo>& st
)
{
    scalar Y1 = this->Y();

    Thermo::operator+=(st);

    if (mag(this->Y()) > SMALL)
    {
        Y1 /= this->Y();
        const scalar Y2 = st.Y()/this->Y();

        As_ = Y1*As_ + Y2*st.As_;
        Ts_ = Y1*Ts_ + Y2*st.Ts_;
        Pr_ = Y1*Pr_ + Y2*st.Pr_;
    }
}


template<class Thermo>
inline void Foam::constantPrSutherlandTransport<Thermo>::operator*=
(
    const scalar s
)
{
    Thermo::operator*=(s);
}


// * * * * * * * * * * * * * * * Friend Operators  * * * * * * * * * * * * * //

template<class Thermo>
inline Foam::constantPrSutherlandTransport<Thermo> Foam::operator+
(
    const constantPrSutherlandTransport<Thermo>& st1,
    const constantPrSutherlandTransport<Thermo>& st2
)
{
    Thermo t
    (
        static_cast<const Thermo&>(st1) + static_cast<const Thermo&>(st2)
    );

    if (mag(t.Y()) < SMALL)
    {
        return constantPrSutherlandTransport<Thermo>
        (
            t,
            st1.As_,
            st1.Ts_,
            st1.Pr_
        );
    }

    const scalar Y1 = st1.Y()/t.Y();
    const scalar Y2 = st2.Y()/t.Y();

    return constantPrSutherlandTransport<Thermo>
    (
        t,
        Y1*st1.As_ + Y2*st2.As_,
        Y1*st1.Ts_ + Y2*st2.Ts_,
        Y1*st1.Pr_ + Y2*st2.Pr_
    );
}


template<class Thermo>
inline Foam::constantPrSutherlandTransport<Thermo> Foam::operator*
(
    const scalar s,
    const constantPrSutherlandTransport<Thermo>& st
)
{
    return constantPrSutherlandTransport<Thermo>
    (
        s*static_cast<const Thermo&>(st),
        st.As_,
        st.Ts_,
        st.Pr_
    );
}


// ************************************************************************* //
