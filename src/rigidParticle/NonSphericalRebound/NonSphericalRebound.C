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

#include "NonSphericalRebound.H"
#include "checkedRead.H"

// * * * * * * * * * * * * * * * Static Data  * * * * * * * * * * * * * * * //

constexpr Foam::scalar Foam::NonSphericalRebound::approachTolerance;
constexpr Foam::scalar Foam::NonSphericalRebound::flightTolerance;

const Foam::Enum<Foam::NonSphericalRebound::normalRestitutionType>
Foam::NonSphericalRebound::normalRestitutionNames
({
    { normalRestitutionType::lashkov, "lashkov" },
    { normalRestitutionType::constant, "constant" },
});

const Foam::Enum<Foam::NonSphericalRebound::frictionType>
Foam::NonSphericalRebound::frictionNames
({
    { frictionType::exponential, "exponential" },
    { frictionType::constant, "constant" },
    { frictionType::none, "none" },
});


// * * * * * * * * * * * * * * * * * Macros  * * * * * * * * * * * * * * * * //

// The kernel (rebound for each shape type, with contact inlined into it,
// locateTouch for each type, and what they inline) is compiled twice by
// GCC's function multi-versioning on x86-64: for x86-64-v3 (AVX2, FMA:
// three-operand VEX forms and fused multiply-adds) and for the baseline,
// the loader choosing the one the processor runs.  The fused multiply-adds
// round once where the baseline rounds twice, so the two differ by
// round-off (the statistics do not: benchmarks/README.md, section
// Rebound); on one machine the results stay the same for any number of
// threads.
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) \
 && (__GNUC__ >= 11)
    #define reboundKernelClones \
        __attribute__((target_clones("arch=x86-64-v3", "default"), flatten))
#else
    #define reboundKernelClones
#endif


// * * * * * * * * * * * * * * * Local Functions  * * * * * * * * * * * * * //

namespace
{

using namespace Foam;

constexpr scalar approachTolerance = NonSphericalRebound::approachTolerance;
constexpr scalar flightTolerance = NonSphericalRebound::flightTolerance;

//- Component-wise product
inline vector cmul(const vector& a, const vector& b)
{
    return vector(a.x()*b.x(), a.y()*b.y(), a.z()*b.z());
}

//- Rotate v by the unit quaternion q (= q.transform(v))
inline vector rotate(const quaternion& q, const vector& v)
{
    const vector& u = q.v();
    const vector uv(u ^ v);
    return v + 2*(q.w()*uv + (u ^ uv));
}

//- Rotate v by the inverse of the unit quaternion q (= q.invTransform(v))
inline vector invRotate(const quaternion& q, const vector& v)
{
    const vector& u = q.v();
    const vector uv(u ^ v);
    return v + 2*(-q.w()*uv + (u ^ uv));
}

//- Kinetic energy per unit mass, translational + rotational
inline scalar specificKineticEnergy
(
    const vector& V,
    const vector& Lb,
    const vector& invJm
)
{
    return 0.5*(magSqr(V) + (Lb & cmul(invJm, Lb)));
}

//- State of the free flight between contacts
struct flightState
{
    vector nb;          // wall normal in the body frame
    vector Lb;          // angular momentum per unit mass, body frame
    vector Lw;          // the same in the world frame (constant in flight)
    scalar twoE;        // 2 x rotational energy per unit mass, Lb.J^-1 Lb
    quaternion q;       // body-to-world orientation
    scalar z;           // height of the centre above the wall
    scalar t;           // time since the first touch
    vector displacement;
};

//- Right-hand side of the torque-free motion for the Runge-Kutta stages:
//  Euler's equations dL/dt = L x J^-1 L and q' = 1/2 q (0, J^-1 L), in
//  plain scalars (L: 3, q: w, x, y, z)
inline void freeRate
(
    const scalar L[3],
    const scalar q[4],
    const vector& invJm,
    scalar dL[3],
    scalar dq[4]
)
{
    const scalar ox = invJm.x()*L[0];
    const scalar oy = invJm.y()*L[1];
    const scalar oz = invJm.z()*L[2];
    dL[0] = L[1]*oz - L[2]*oy;
    dL[1] = L[2]*ox - L[0]*oz;
    dL[2] = L[0]*oy - L[1]*ox;
    dq[0] = -0.5*(q[1]*ox + q[2]*oy + q[3]*oz);
    dq[1] = 0.5*(q[0]*ox + q[2]*oz - q[3]*oy);
    dq[2] = 0.5*(q[0]*oy + q[3]*ox - q[1]*oz);
    dq[3] = 0.5*(q[0]*oz + q[1]*oy - q[2]*ox);
}

//- 1/|q| of a nearly unit quaternion q (w, x, y, z): |q|^2 = 1 + eps,
//  eps ~ (|Omega| dt)^6/1000 after a step (and the interpolation error
//  inside one): 1/sqrt(1 + eps) by its series to round-off for |eps| <=
//  1e-4 (error 35/128 eps^4), without a square root and a division
inline scalar inverseNorm(const scalar q[4])
{
    const scalar eps =
        q[0]*q[0] + q[1]*q[1] + q[2]*q[2] + q[3]*q[3] - 1;
    return
        mag(eps) <= 1e-4
      ? 1 + eps*(-0.5 + eps*(0.375 - 0.3125*eps))
      : 1/Foam::sqrt(1 + eps);
}


//- Set the orientation of s from the nearly unit quaternion q (w, x, y,
//  z): q normalised, the body-frame angular momentum taken as R^T Lw from
//  the constant world one Lw (conserved exactly), and q turned in the body
//  frame by the small rotation along Lb x Omega that brings the rotational
//  energy back to its value (projection onto the invariant, which keeps
//  the order of the method; Newton steps to round-off); nb from q
inline void setOrientation
(
    flightState& s,
    const scalar q[4],
    const vector& invJm,
    const vector& n
)
{
    const scalar norm = inverseNorm(q);
    quaternion qn(norm*q[0], vector(norm*q[1], norm*q[2], norm*q[3]));
    vector Lb(invRotate(qn, s.Lw));
    {
        // One Newton step: the method's energy error (~1e-7 relative)
        // falls to its square, below round-off
        const vector Omega(cmul(invJm, Lb));
        const scalar e = (Lb & Omega) - s.twoE;
        const vector g(Lb ^ Omega);
        const scalar g2 = magSqr(g);
        // Lb' = Lb - delta x Lb changes 2E by -2 delta.(Lb x Omega); a
        // correction far beyond the method's error (about 1e-6 rad at
        // maxStepAngle 0.25; near a steady spin about a principal axis,
        // where Lb x Omega vanishes) is not made
        if (mag(e) > flightTolerance*s.twoE && g2 > VSMALL*s.twoE*s.twoE)
        {
            const vector halfDelta((0.25*e/g2)*g);
            const scalar x = magSqr(halfDelta);
            if (x <= 1e-6)
            {
                // 1/sqrt(1 + x) = 1 - x/2 + 3/8 x^2 to round-off, x <= 1e-6
                const scalar cNorm = 1 + x*(-0.5 + 0.375*x);
                const quaternion c(cNorm, cNorm*halfDelta);
                qn = qn*c;
                Lb = invRotate(c, Lb);
            }
        }
    }
    s.q = qn;
    s.Lb = Lb;
    s.nb = invRotate(s.q, n);
}


//- Advance torque-free flight by dt from s0 into s (every member of s
//  set: the two alternate without copies): the classical fourth-order
//  Runge-Kutta method for Euler's equations and the orientation
//  q' = 1/2 q (0, Omega), then setOrientation.  Translation at the
//  constant world velocity V
inline void advance
(
    const flightState& s0,
    flightState& s,
    const scalar dt,
    const vector& invJm,
    const vector& n,
    const vector& V
)
{
    const scalar L0[3] = {s0.Lb.x(), s0.Lb.y(), s0.Lb.z()};
    const scalar q0[4] =
        {s0.q.w(), s0.q.v().x(), s0.q.v().y(), s0.q.v().z()};
    scalar L[3], q[4], kL[3], kq[4], sL[3], sq[4];

    const scalar h2 = 0.5*dt;
    freeRate(L0, q0, invJm, kL, kq);
    for (int i = 0; i < 3; ++i) { sL[i] = kL[i]; L[i] = L0[i] + h2*kL[i]; }
    for (int i = 0; i < 4; ++i) { sq[i] = kq[i]; q[i] = q0[i] + h2*kq[i]; }
    freeRate(L, q, invJm, kL, kq);
    for (int i = 0; i < 3; ++i) { sL[i] += 2*kL[i]; L[i] = L0[i] + h2*kL[i]; }
    for (int i = 0; i < 4; ++i) { sq[i] += 2*kq[i]; q[i] = q0[i] + h2*kq[i]; }
    freeRate(L, q, invJm, kL, kq);
    for (int i = 0; i < 3; ++i) { L[i] = L0[i] + dt*kL[i]; }
    for (int i = 0; i < 4; ++i) { sq[i] += 2*kq[i]; q[i] = q0[i] + dt*kq[i]; }
    freeRate(L, q, invJm, kL, kq);
    const scalar h6 = dt/6;
    for (int i = 0; i < 4; ++i) { q[i] = q0[i] + h6*(sq[i] + kq[i]); }
    s.Lw = s0.Lw;
    s.twoE = s0.twoE;
    setOrientation(s, q, invJm, n);

    const scalar Vn = n & V;
    s.z = s0.z + Vn*dt;
    s.t = s0.t + dt;
    s.displacement = s0.displacement + dt*V;
}


//- Largest |Omega| = |J^-1 L| the torque-free motion can reach: the
//  maximum of sum_i y_i/J_i^2 over y_i = L_i^2 >= 0 with the conserved
//  sum_i y_i = |L|^2 and sum_i y_i/J_i = 2 E_rot, a linear programme whose
//  optimum is at a vertex (two non-zero y_i); never above |L|/J_min.
//  With w_i = y_i/|L|^2 a distribution of the a_i = 1/J_i of fixed mean
//  2 E_rot/|L|^2, the objective is |L|^2 times its second moment, largest
//  (Bhatia-Davis) for the two-point distribution on the largest and the
//  smallest a_i: that vertex alone is evaluated (the others, which the
//  kernel before compared too, are never larger but by round-off; where
//  round-off makes it infeasible, all three are compared as before).
//  A margin of 1e-9 covers the round-off of the conserved quantities.
//  The vertex's constants depend on the body only: inertiaVertex, once
//  per rebound
struct inertiaVertex
{
    //- The largest and the smallest 1/J_i differ (else the three vertices
    //  are compared)
    bool extreme;
    //- Their indices, i < j (the order in which the three are compared)
    direction i, j;
    //- 1/J_i, 1/J_j, their difference, its use (not below SMALL 1/J_i),
    //  their squares and the largest 1/J
    scalar ai, aj, d;
    bool useD;
    scalar ai2, aj2, aMax;

    explicit inertiaVertex(const vector& invJm)
    {
        direction iMax = 0, iMin = 0;
        for (direction k = 1; k < 3; ++k)
        {
            if (invJm[k] > invJm[iMax]) iMax = k;
            if (invJm[k] < invJm[iMin]) iMin = k;
        }
        extreme = iMax != iMin;
        i = min(iMax, iMin);
        j = max(iMax, iMin);
        ai = invJm[i];
        aj = invJm[j];
        d = ai - aj;
        useD = mag(d) > SMALL*ai;
        ai2 = sqr(ai);
        aj2 = sqr(aj);
        aMax = cmptMax(invJm);
    }
};

inline scalar maxAngularSpeed
(
    const vector& Lb,
    const vector& invJm,
    const inertiaVertex& iv
)
{
    const scalar L2 = magSqr(Lb);
    if (L2 == 0)
    {
        // Not rotating (what the vertices give too)
        return 0;
    }
    const scalar twoE = Lb & cmul(invJm, Lb);

    // y_i + y_j = L2, y_i/J_i + y_j/J_j = twoE for the pair (i, j)
    auto pair = [&](const direction i, const direction j, scalar& value)
    {
        const scalar d = invJm[i] - invJm[j];
        const scalar yi =
            mag(d) > SMALL*invJm[i]
          ? (twoE - invJm[j]*L2)/d
          : 0.5*L2;
        const scalar yj = L2 - yi;
        value = max(yi, 0)*sqr(invJm[i]) + max(yj, 0)*sqr(invJm[j]);
        return yi >= -1e-9*L2 && yj >= -1e-9*L2;
    };

    // The vertex of the largest and the smallest 1/J_i (the same
    // arithmetic as pair(iv.i, iv.j) with the constants of the body)
    scalar best = 0;
    bool feasible = false;
    if (iv.extreme)
    {
        const scalar yi = iv.useD ? (twoE - iv.aj*L2)/iv.d : 0.5*L2;
        const scalar yj = L2 - yi;
        best = max(yi, 0)*iv.ai2 + max(yj, 0)*iv.aj2;
        feasible = yi >= -1e-9*L2 && yj >= -1e-9*L2;
    }
    if (!feasible)
    {
        best = 0;
        for (direction i = 0; i < 3; ++i)
        {
            for (direction j = i + 1; j < 3; ++j)
            {
                scalar value = 0;
                if (pair(i, j, value))
                {
                    best = max(best, value);
                }
            }
        }
    }
    return min
    (
        (1 + 1e-9)*Foam::sqrt(best),
        Foam::sqrt(L2)*iv.aMax
    );
}


//- The bounds of the torque-free flight between two contacts, which
//  depend on its conserved |L| and rotational energy only: computed once
//  per contact instead of once per step
struct flightBounds
{
    //- The largest |Omega| (maxAngularSpeed)
    scalar omegaMax;
    //- The largest sink rate of the lowest point, omegaMax Rb, and its
    //  reciprocal (0 where it vanishes)
    scalar sinkRate, invSinkRate;
    //- The longest step, maxStepAngle/omegaMax
    scalar dtMax;
    //- The third-order coefficient E of the gap's lower bound
    //  (taylorGapBound)
    scalar E;

    flightBounds
    (
        const vector& Lb,
        const vector& invJm,
        const inertiaVertex& iv,
        const scalar Rb,
        const scalar maxStepAngle,
        const scalar sinkJerk
    )
    :
        omegaMax(maxAngularSpeed(Lb, invJm, iv)),
        sinkRate(omegaMax*Rb),
        invSinkRate(sinkRate > 0 ? 1/sinkRate : 0),
        dtMax(maxStepAngle/max(omegaMax, VSMALL)),
        E(sinkJerk*pow3(omegaMax)*Rb/6)
    {}
};


//- Separated for good: moving away (Vn > 0) with the lowest point above
//  the wall, and it can never reach the wall again.  The support distance
//  sigma (the centre's height over the lowest point) changes at
//  d sigma/dt = Omega . (x_s x d) <= omegaMax sqrt(Rb^2 - sigma^2), x_s
//  the support point, d its direction, |x_s| <= Rb, so with
//  sigma = Rb sin(phi) the angle phi grows at most at omegaMax:
//    gap(tau) >= z + Vn tau - Rb sin(min(phi0 + omegaMax tau, pi/2)).
//  Its minimum over tau >= 0 is at tau = 0 when Vn >= omegaMax Rb
//  cos(phi0), otherwise where cos(phi0 + omegaMax tau) = Vn/(omegaMax Rb)
//  (z the height of the centre, gap that of the lowest point).
//  Sharper where the shape bounds |x_s|^2 - sigma^2 by k^2 (Rb^2 - sigma^2),
//  k < 1: sigma grows at most at k omegaMax sqrt(Rb^2 - sigma^2), so omegaMax
//  is replaced by k omegaMax (separationRate; k = 1 for the prisms, whose
//  farthest vertices lie at Rb: no such k).  The ellipsoid (a >= b >= c, Rb = a): its support
//  point is x_s = A d/sigma, A = diag(a^2, b^2, c^2), sigma^2 = d.A d = m,
//  and d.A^2 d <= (a^2 + c^2) m - a^2 c^2 (each eigenvalue of A in
//  [c^2, a^2]), so |x_s|^2 - sigma^2 <= (a^2 - m)(m - c^2)/m
//  <= (a^2 - sigma^2)(1 - c^2/a^2): k = sqrt(1 - c^2/a^2)
struct separationRate
{
    //- k omegaMax, k sinkRate and the reciprocal of the latter (0 where it
    //  vanishes)
    scalar omega, sinkRate, invSinkRate;

    separationRate(const flightBounds& fb, const scalar k, const scalar invK)
    :
        omega(k*fb.omegaMax),
        sinkRate(k*fb.sinkRate),
        invSinkRate(invK*fb.invSinkRate)
    {}
};


inline bool leftForGood
(
    const scalar z,
    const scalar gap,
    const scalar Vn,
    const vector& V,
    const separationRate& sr,
    const scalar Rb,
    const scalar invRb
)
{
    const scalar sinkRate = sr.sinkRate;
    if (sinkRate <= SMALL*mag(V) || z >= Rb)
    {
        return true;
    }
    if (gap < 0)
    {
        return false;
    }
    // The tests below multiplied out by the positive sinkRate and
    // omegaMax (no divisions but by the constants' reciprocals)
    const scalar sigma = z - gap;
    if (Vn*(Rb - sigma) >= (Rb - z)*sinkRate)
    {
        // Enough with the looser linear bound sigma0 + omegaMax Rb tau
        return true;
    }
    const scalar sinPhi0 = min(sigma*invRb, 1);
    const scalar cosPhi0 = Foam::sqrt(1 - sqr(sinPhi0));
    if (Vn >= cosPhi0*sinkRate)
    {
        return true;
    }
    // The minimum at phiMin = acos(c), c = Vn/sinkRate, after phiMin - phi0
    // = asin(y), y = sin(phiMin - phi0); asin(y) >= y + y^3/6 for y in
    // [0, 1] gives a lower bound of the centre's rise there without
    // inverse functions (short of it by about 3/40 y^5: slightly
    // conservative)
    const scalar c = Vn*sr.invSinkRate;
    const scalar sinPhiMin = Foam::sqrt(1 - sqr(c));
    const scalar y = max(sinPhiMin*cosPhi0 - c*sinPhi0, 0);
    return
        (z - Rb*sinPhiMin)*sr.omega + Vn*(y*(1 + y*y/6)) >= 0;
}


//- Lower bound of the gap over the coming flight to third order:
//    gap(t) >= z + Vn t - h(p(t)) - E t^3,  p(t) = d0 + t d0' + t^2/2 d0'',
//  since x.d(t) <= x.p(t) + |x| sup|d'''| t^3/6 for each point x of the
//  body (|x| <= Rb; E = Rb sup|d'''|/6).  Over [0, T] the curve p is the
//  quadratic Bezier curve of the control points P0 = d0, P1 = d0 + T/2 d0',
//  P2 = d0 + T d0' + T^2/2 d0'', so by the convexity of h
//    h(p) <= (1 - u)^2 h(P0) + 2u(1 - u) h(P1) + u^2 h(P2),  u = t/T,
//  and the bound is a cubic in u whose Bernstein coefficients, all above
//  the level, prove it above the level over [0, T].  Where one vertex
//  stays the lowest (e.g. the one that has just touched and leaves), the
//  Bezier bound is exact: its own curvature enters, not a worst case over
//  the body (the second-order bound z + Vn t - h(d0 + t d0') - B t^2/2,
//  B >= Rb |d''|, before: twice as many minimum steps).  Type: the shape's
template<particleShape::shapeType Type>
struct taylorGapBound
{
    const particleShape& shape;
    const vector d0;
    const vector d1;
    const vector d2;
    const scalar z, Vn, h0, E;

    taylorGapBound
    (
        const particleShape& shape,
        const flightState& s,
        const scalar gap,
        const scalar Vn,
        const vector& invJm,
        const scalar E
    )
    :
        shape(shape),
        d0(-s.nb),
        d1(d0 ^ cmul(invJm, s.Lb)),
        d2
        (
            (d1 ^ cmul(invJm, s.Lb))
          + (d0 ^ cmul(invJm, s.Lb ^ cmul(invJm, s.Lb)))
        ),
        z(s.z),
        Vn(Vn),
        h0(s.z - gap),
        E(E)
    {}

    scalar h(const vector& d) const
    {
        return
            Type == particleShape::shapeType::sphere
          ? shape.a()*mag(d)
          : shape.supportDistanceOf<Type>(d);
    }

    //- The smallest of the Bernstein coefficients b1, b2, b3 of the bound
    //  over [0, T] (above a level thr: the gap stays above thr over
    //  [0, T] if also b0 = gap > thr) and the bound at T, gEnd = b3
    scalar margin(const scalar T, scalar& gEnd) const
    {
        const scalar h1 = h(d0 + (0.5*T)*d1);
        const scalar h2 = h(d0 + T*(d1 + (0.5*T)*d2));
        const scalar VT = Vn*T;
        gEnd = z + VT - h2 - E*T*T*T;
        const scalar b1 = z + (VT - h0 - 2*h1)/3;
        const scalar b2 = z + (2*VT - 2*h1 - h2)/3;
        return min(min(b1, b2), gEnd);
    }
};


//- The longest step (up to dtMax) over which the third-order bound
//  (taylorGapBound) proves the gap above thr: dtMax, or the best of two
//  bisections (each candidate proven on its own interval)
template<class GapBound>
inline scalar taylorSafeStep
(
    const GapBound& g,
    const scalar gap,
    const scalar thr,
    const scalar dtMax,
    const scalar mMax
)
{
    const scalar m0 = gap - thr;
    if (!(m0 > 0))
    {
        return 0;
    }
    const scalar mHi0 = mMax - thr;
    if (mHi0 > 0)
    {
        return dtMax;
    }
    // Bisection (regula falsi fails just after a touch, where the margin
    // at 0 is only eps)
    scalar lo = 0, hi = dtMax;
    for (label iter = 0; iter < 2; ++iter)
    {
        const scalar t = 0.5*(lo + hi);
        scalar gEnd;
        if (g.margin(t, gEnd) > thr)
        {
            lo = t;
        }
        else
        {
            hi = t;
        }
    }
    return lo;
}


//- The orientation over a free-flight step as the quintic Hermite
//  interpolant of the quaternion from its values, rates and second rates
//  at both ends (q' = 1/2 q (0, Omega), q'' = 1/2 q' (0, Omega) + 1/2 q
//  (0, dOmega/dt), dOmega/dt = J^-1 (Lb x Omega)): error of sixth order in
//  the step, far below the fourth-order method's, so a state inside the
//  step costs a polynomial instead of a new Runge-Kutta step
struct stepInterpolant
{
    scalar c[6][4];

    static void rates
    (
        const flightState& s,
        const vector& invJm,
        const scalar dt,
        scalar q[4],
        scalar v[4],
        scalar a[4]
    )
    {
        const scalar L[3] = {s.Lb.x(), s.Lb.y(), s.Lb.z()};
        q[0] = s.q.w();
        q[1] = s.q.v().x();
        q[2] = s.q.v().y();
        q[3] = s.q.v().z();
        scalar dL[3], dq[4];
        freeRate(L, q, invJm, dL, dq);
        // dq'' = 1/2 dq (0, Omega) + 1/2 q (0, J^-1 dL): freeRate's q part
        // is linear in q and in Omega
        scalar unused[3], ddq1[4], ddq2[4];
        freeRate(L, dq, invJm, unused, ddq1);
        freeRate(dL, q, invJm, unused, ddq2);
        for (int i = 0; i < 4; ++i)
        {
            v[i] = dt*dq[i];
            a[i] = dt*dt*(ddq1[i] + ddq2[i]);
        }
    }

    stepInterpolant
    (
        const flightState& s0,
        const flightState& s1,
        const vector& invJm,
        const scalar dt
    )
    {
        scalar p0[4], v0[4], a0[4], p1[4], v1[4], a1[4];
        rates(s0, invJm, dt, p0, v0, a0);
        rates(s1, invJm, dt, p1, v1, a1);
        for (int i = 0; i < 4; ++i)
        {
            const scalar d = p1[i] - p0[i];
            c[0][i] = p0[i];
            c[1][i] = v0[i];
            c[2][i] = 0.5*a0[i];
            c[3][i] = 10*d - 6*v0[i] - 4*v1[i] - 1.5*a0[i] + 0.5*a1[i];
            c[4][i] = -15*d + 8*v0[i] + 7*v1[i] + 1.5*a0[i] - a1[i];
            c[5][i] = 6*d - 3*v0[i] - 3*v1[i] - 0.5*a0[i] + 0.5*a1[i];
        }
    }

    //- The (nearly unit) quaternion at the fraction u of the step
    void operator()(const scalar u, scalar q[4]) const
    {
        for (int i = 0; i < 4; ++i)
        {
            q[i] =
                c[0][i] + u*(c[1][i] + u*(c[2][i] + u*(c[3][i]
              + u*(c[4][i] + u*c[5][i]))));
        }
    }
};


//- Locate a touch within the step of length dt from s0 to s that ended
//  below the wall (f = gap - target < 0 at its end) on the step's
//  interpolant (stepInterpolant): first guess the root of the cubic
//  Hermite interpolant of the height of the lowest point at the step's
//  end, x, over the step (values and rates of z + x.nb at both ends:
//  smooth, where the gap has kinks when the lowest vertex changes), then
//  Newton on the step length (the gap's rate is the lowest point's normal
//  velocity), safeguarded by the bracket [lo, hi] with a bisection where
//  Newton leaves it.  Leaves s at the touch (the interpolant's orientation
//  set by setOrientation); returns the number of iterations.  Type: the
//  shape's (one clone per type)
template<particleShape::shapeType Type>
reboundKernelClones
label locateTouch
(
    const particleShape& shape,
    const flightState& s0,
    const scalar dt,
    scalar f,
    const scalar target,
    const scalar eps,
    const scalar Vn,
    const vector& invJm,
    const vector& n,
    const vector& V,
    flightState& s
)
{
    label nSteps = 0;
    scalar lo = 0, hi = dt;
    scalar tau = dt;
    {
        const vector x(shape.supportPointOf<Type>(-s.nb));
        const scalar f1 = f;
        const scalar r1 = dt*(Vn + (x & (s.nb ^ cmul(invJm, s.Lb))));
        const scalar f0 = s0.z + (x & s0.nb) - target;
        const scalar r0 = dt*(Vn + (x & (s0.nb ^ cmul(invJm, s0.Lb))));
        if (f0 > 0)
        {
            // p(u) = f0 + r0 u + c2 u^2 + c3 u^3 on u = tau/dt in [0, 1]
            const scalar c2 = 3*(f1 - f0) - 2*r0 - r1;
            const scalar c3 = 2*(f0 - f1) + r0 + r1;
            scalar u = f0/(f0 - f1);
            for (label iter = 0; iter < 3; ++iter)
            {
                const scalar p = f0 + u*(r0 + u*(c2 + u*c3));
                const scalar dp = r0 + u*(2*c2 + 3*u*c3);
                const scalar next = (dp < 0) ? u - p/dp : -1;
                if (!(next > 0 && next < 1))
                {
                    break;
                }
                u = next;
            }
            tau = u*dt;
        }
        else
        {
            tau = 0.5*dt;
        }
    }

    const stepInterpolant qi(s0, s, invJm, dt);
    const scalar invDt = 1/dt;
    scalar q[4];
    for (label iter = 0; iter < 100; ++iter)
    {
        ++nSteps;
        qi(tau*invDt, q);
        const scalar norm = inverseNorm(q);
        const quaternion qn
        (
            norm*q[0], vector(norm*q[1], norm*q[2], norm*q[3])
        );
        const vector nb(invRotate(qn, n));
        f = s0.z + Vn*tau - shape.supportDistanceOf<Type>(-nb) - target;
        if (mag(f) <= 0.25*eps || (hi - lo) <= SMALL*dt)
        {
            break;
        }
        if (f > 0)
        {
            lo = tau;
        }
        else
        {
            hi = tau;
        }

        const vector Omega(cmul(invJm, invRotate(qn, s0.Lw)));
        const vector x(shape.supportPointOf<Type>(-nb));
        const scalar rate = Vn + (x & (nb ^ Omega));
        scalar next = (rate < 0) ? tau - f/rate : -1;
        if (!(next > lo && next < hi))
        {
            next = 0.5*(lo + hi);
        }
        tau = next;
    }

    // s has s0's Lw and twoE (a step keeps them): the rest from s0 and the
    // interpolant
    setOrientation(s, q, invJm, n);
    s.z = s0.z + Vn*tau;
    s.t = s0.t + tau;
    s.displacement = s0.displacement + tau*V;

    return nSteps;
}


//- Velocity change of the contact point r per velocity change x of the
//  centre (eq. 3 with eq. 1), per unit mass: K x = x + (J^-1 (r x x)) x r
inline vector contactMobility
(
    const vector& r,
    const vector& invJm,
    const vector& x
)
{
    return x + (cmul(invJm, r ^ x) ^ r);
}


//- Eqs. (3)-(5) of one contact with friction in the tangent basis (t1, t2)
//  of the wall (t1 along the contact point's tangential velocity): the
//  normal change s of the centre velocity and its tangential change
//  (T1, T2)
struct contactEquations
{
    vector t1, t2;
    scalar Knn, Knt1, Knt2, K11, K12, K22, Ktn1, Ktn2, g1, g2;
    scalar dvc, Cf, magVc;

    contactEquations
    (
        const vector& r,
        const vector& nb,
        const vector& invJm,
        const vector& Vc,
        const scalar vn,
        const scalar magVc,
        const vector& Kn,
        const scalar Knn,
        const scalar dvc,
        const scalar Cf
    )
    :
        Knn(Knn),
        dvc(dvc),
        Cf(Cf),
        magVc(magVc)
    {
        const vector Vct(Vc - vn*nb);
        t1 = Vct;
        if (magSqr(t1) <= sqr(1e-12*magVc))
        {
            // Any direction normal to nb
            const direction iMin =
                (mag(nb.x()) < mag(nb.y()))
              ? (mag(nb.x()) < mag(nb.z()) ? 0 : 2)
              : (mag(nb.y()) < mag(nb.z()) ? 1 : 2);
            vector e(Zero);
            e[iMin] = 1;
            t1 = e - (e & nb)*nb;
        }
        t1 /= mag(t1);
        t2 = nb ^ t1;

        const vector Kt1(contactMobility(r, invJm, t1));
        const vector Kt2(contactMobility(r, invJm, t2));
        Knt1 = nb & Kt1;
        Knt2 = nb & Kt2;
        K11 = t1 & Kt1;
        K12 = t1 & Kt2;
        K22 = t2 & Kt2;
        Ktn1 = t1 & Kn;
        Ktn2 = t2 & Kn;
        g1 = t1 & Vct;
        g2 = t2 & Vct;
    }

    //- Tangential change (T1, T2) for a given normal change s: eq. (5)
    //  tangential, linear in T for given s.  False if singular
    bool tangential(const scalar s, scalar& T1, scalar& T2) const
    {
        const scalar lambda = Cf*s/magVc;
        const scalar M11 = 1 + 0.5*lambda*K11;
        const scalar M12 = 0.5*lambda*K12;
        const scalar M22 = 1 + 0.5*lambda*K22;
        const scalar r1 = -lambda*(g1 + 0.5*Ktn1*s);
        const scalar r2 = -lambda*(g2 + 0.5*Ktn2*s);
        const scalar det = M11*M22 - M12*M12;
        if (mag(det) < 1e-14)
        {
            return false;
        }
        const scalar invDet = 1/det;
        T1 = (M22*r1 - M12*r2)*invDet;
        T2 = (M11*r2 - M12*r1)*invDet;
        return true;
    }

    //- Normal change from eq. (5) normal given the tangential change
    scalar normal(const scalar T1, const scalar T2) const
    {
        return (dvc - Knt1*T1 - Knt2*T2)/Knn;
    }

    //- Residual f(s) = Knn s + Knt.T(s) - dv_c (sets T1, T2)
    scalar residual(const scalar x, scalar& T1, scalar& T2) const
    {
        tangential(x, T1, T2);
        return Knn*x + Knt1*T1 + Knt2*T2 - dvc;
    }

    //- Newton's method on the cubic F(s) = det M(s) f(s) (M the matrix
    //  of the tangential equations, positive definite for s >= 0, so F
    //  and f have the same roots s > 0) from the frictionless value; the
    //  tangential change then from s.  True if converged to s > 0
    bool newton
    (
        const scalar tolerance,
        const label maxIterations,
        scalar& s,
        scalar& T1,
        scalar& T2,
        label& nIterations
    ) const
    {
        // lambda = k s, M = I + h s Ktt, h = k/2; det M = 1 + D1 s + D2 s^2;
        // det M T = adj(M) r, r = -k s (g + 1/2 Ktn s): N1 s + N2 s^2 + N3 s^3
        const scalar k = Cf/magVc;
        const scalar h = 0.5*k;
        const scalar D1 = h*(K11 + K22);
        const scalar D2 = h*h*(K11*K22 - K12*K12);
        const scalar a1 = -k*g1;
        const scalar b1 = -k*(0.5*Ktn1 + h*K22*g1) + k*h*K12*g2;
        const scalar c1 = 0.5*k*h*(K12*Ktn2 - K22*Ktn1);
        const scalar a2 = -k*g2;
        const scalar b2 = -k*(0.5*Ktn2 + h*K11*g2) + k*h*K12*g1;
        const scalar c2 = 0.5*k*h*(K12*Ktn1 - K11*Ktn2);
        // F = det M (Knn s - dvc) + Knt1 (det M T1) + Knt2 (det M T2)
        const scalar F0 = -dvc;
        const scalar F1 = Knn - D1*dvc + Knt1*a1 + Knt2*a2;
        const scalar F2 = D1*Knn - D2*dvc + Knt1*b1 + Knt2*b2;
        const scalar F3 = D2*Knn + Knt1*c1 + Knt2*c2;

        s = dvc/Knn;
        for (label iter = 1; iter <= maxIterations; ++iter)
        {
            nIterations = iter;
            const scalar F = F0 + s*(F1 + s*(F2 + s*F3));
            const scalar dF = F1 + s*(2*F2 + 3*s*F3);
            if (!(dF > 0))
            {
                return false;
            }
            const scalar ds = F/dF;
            s -= ds;
            if (mag(ds) <= tolerance*mag(s))
            {
                return s > 0 && tangential(s, T1, T2);
            }
        }
        return false;
    }

    //- Successive substitution s <- G(s) from the frictionless value,
    //  accelerated by the secant method on G(s) - s (the same fixed point;
    //  superlinear instead of linear convergence).  True if converged
    bool substitution
    (
        const scalar tolerance,
        const label maxIterations,
        scalar& s,
        scalar& T1,
        scalar& T2,
        label& nIterations
    ) const
    {
        s = dvc/Knn;
        scalar sPrev = s, gPrev = 0;
        bool havePrev = false;
        for (label iter = 1; iter <= maxIterations; ++iter)
        {
            nIterations = iter;
            if (!tangential(s, T1, T2))
            {
                break;
            }
            const scalar g = normal(T1, T2) - s;    // G(s) - s
            if (mag(g) <= tolerance*mag(s))
            {
                return true;
            }
            scalar sNext = s + g;                   // plain substitution
            if (havePrev && g != gPrev)
            {
                const scalar secant = s - g*(s - sPrev)/(g - gPrev);
                if (secant > 0)
                {
                    sNext = secant;
                }
            }
            sPrev = s;
            gPrev = g;
            havePrev = true;
            s = sNext;
        }
        return false;
    }

    //- The root with s > 0: the residual is -dv_c < 0 at s = 0 and grows
    //  like the Schur complement of K (> 0) for large s, so a pushing,
    //  dissipative impulse is bracketed: regula falsi (Illinois) on it.
    //  True if converged
    bool regulaFalsi
    (
        const scalar tolerance,
        const label maxIterations,
        scalar& s,
        scalar& T1,
        scalar& T2,
        label& nIterations
    ) const
    {
        scalar lo = 0, fLo = -dvc;
        scalar hi = dvc/Knn, fHi = residual(hi, T1, T2);
        for (label k = 0; k < 200 && !(fHi > 0); ++k)
        {
            lo = hi;
            fLo = fHi;
            hi *= 2;
            fHi = residual(hi, T1, T2);
        }

        bool converged = false;
        label side = 0;
        for (label iter = 1; iter <= 4*maxIterations && fHi > 0; ++iter)
        {
            ++nIterations;
            const scalar x = (lo*fHi - hi*fLo)/(fHi - fLo);
            const scalar f = residual(x, T1, T2);
            s = x;
            if (mag(f) <= tolerance*dvc || (hi - lo) <= tolerance*x)
            {
                converged = true;
                break;
            }
            if (f < 0)
            {
                lo = x;
                fLo = f;
                if (side == 1) fHi *= 0.5;
                side = 1;
            }
            else
            {
                hi = x;
                fHi = f;
                if (side == -1) fLo *= 0.5;
                side = -1;
            }
        }
        tangential(s, T1, T2);
        return converged;
    }
};


} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::NonSphericalRebound::NonSphericalRebound()
:
    NonSphericalRebound(dictionary::null)
{}


Foam::NonSphericalRebound::NonSphericalRebound(const dictionary& dict)
:
    normalRestitution_
    (
        normalRestitutionNames.getOrDefault
        (
            "normalRestitution", dict, normalRestitutionType::lashkov
        )
    ),
    A_(readCheckedOrDefault(dict, "A", 0.1, allowedScalars::positive())),
    n_(readCheckedOrDefault(dict, "n", 0.61, allowedScalars::closed(-10, 10))),
    an_(readCheckedOrDefault(dict, "an", 1, allowedScalars::unit())),
    friction_
    (
        frictionNames.getOrDefault("friction", dict, frictionType::exponential)
    ),
    Cf_(readCheckedOrDefault(dict, "Cf", 1, allowedScalars::nonNegative())),
    tolerance_
    (
        readCheckedOrDefault
        (
            dict, "tolerance", 1e-12, allowedScalars(0, 1e-3, true)
        )
    ),
    maxIterations_
    (
        readCheckedOrDefault
        (
            dict, "maxIterations", 50, allowedLabels::above(1, true)
        )
    ),
    maxContacts_
    (
        readCheckedOrDefault
        (
            dict, "maxContacts", 1000, allowedLabels::above(1, true)
        )
    ),
    maxFlightSteps_
    (
        readCheckedOrDefault
        (
            dict, "maxFlightSteps", 100000, allowedLabels::above(10, true)
        )
    ),
    maxStepAngle_
    (
        readCheckedOrDefault
        (
            dict, "maxStepAngle", 0.25, allowedScalars(0, 1, true)
        )
    ),
    minStepFraction_
    (
        readCheckedOrDefault
        (
            dict, "minStepFraction", 0.1, allowedScalars(0, 0.5, true)
        )
    ),
    contactTolerance_
    (
        readCheckedOrDefault
        (
            dict, "contactTolerance", 1e-7, allowedScalars(0, 1e-3, true)
        )
    )
{}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

inline bool Foam::NonSphericalRebound::contact
(
    const vector& r,
    const vector& nb,
    const vector& invJm,
    vector& Vb,
    vector& Lb,
    label& nIterations,
    bool& converged
) const
{
    const vector Omega(cmul(invJm, Lb));
    const vector Vc(Vb + (Omega ^ r));
    const scalar vn = nb & Vc;
    const scalar magVc = mag(Vc);

    nIterations = 0;
    converged = true;

    if (!(vn < -approachTolerance*magVc))
    {
        return false;
    }

    const scalar an = normalRestitution(magVc, -vn);
    const scalar Cf = frictionCoefficient(r, Vb);

    const vector Kn(contactMobility(r, invJm, nb));
    const scalar Knn = nb & Kn;

    // Eq. (5), normal: dv_c = -(1 + a_n) v_c^-
    const scalar dvc = -(1 + an)*vn;

    vector dV(Zero);

    if (Cf <= 0)
    {
        dV = (dvc/Knn)*nb;
        nIterations = 1;
    }
    else
    {
        const contactEquations eqs
        (
            r, nb, invJm, Vc, vn, magVc, Kn, Knn, dvc, Cf
        );

        scalar s = 0, T1 = 0, T2 = 0;
        converged = eqs.newton
        (
            tolerance_, maxIterations_, s, T1, T2, nIterations
        );
        if (!converged)
        {
            // Where Newton fails (a non-positive slope on the way, no
            // convergence, or s <= 0): the secant-accelerated substitution
            converged = eqs.substitution
            (
                tolerance_, maxIterations_, s, T1, T2, nIterations
            );
        }

        // Where neither converges (or substitution lands on s <= 0, a
        // pulling wall): the root with s > 0 by regula falsi
        if (!converged || !(s > 0))
        {
            converged = eqs.regulaFalsi
            (
                tolerance_, maxIterations_, s, T1, T2, nIterations
            );
        }

        dV = s*nb + T1*eqs.t1 + T2*eqs.t2;
    }

    // Eq. (1): dV_p = S/m, dL = r x S (per unit mass)
    Vb += dV;
    Lb += (r ^ dV);

    return true;
}


inline Foam::scalar Foam::NonSphericalRebound::flightStep
(
    const vector& Lb,
    const scalar gap,
    const scalar Vn,
    const vector& invJm,
    const scalar omegaMax,
    const scalar Rb,
    scalar& dtMin,
    scalar& dtCap
) const
{
    // The rate bound: |Omega| now with a 20% margin for its change over
    // the step, at most omegaMax, times the bounding radius
    const scalar omegaBound = min(omegaMax, 1.2*mag(cmul(invJm, Lb)));
    const scalar invApproachBound = 1/(max(-Vn, 0) + omegaBound*Rb);
    dtMin = minStepFraction_*Rb*invApproachBound;
    scalar dt = max(max(gap, 0)*invApproachBound, dtMin);
    dtCap = GREAT;
    if (omegaBound > 0)
    {
        dtCap = maxStepAngle_/omegaBound;
        dt = min(dt, dtCap);
        dtMin = min(dtMin, dtCap);
    }
    return dt;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<Foam::particleShape::shapeType Type>
reboundKernelClones
Foam::reboundResult Foam::NonSphericalRebound::reboundOf
(
    const particleShape& shape,
    const scalar rho,
    vector& U,
    vector& omega,
    quaternion& orientation,
    const vector& wallNormal
) const
{
    reboundResult result;

    const vector n(wallNormal/mag(wallNormal));
    const vector& Jm = shape.inertiaPerMass();
    const vector invJm(1/Jm.x(), 1/Jm.y(), 1/Jm.z());
    const scalar Rb = shape.boundingRadius();
    const scalar mass = shape.mass(rho);
    const scalar eps = contactTolerance_*Rb;

    // The state now (*cur) and after the next step (*next), swapped after
    // each step (no copy of the state per step)
    flightState states[2];
    flightState* cur = &states[0];
    flightState* next = &states[1];
    {
    flightState& s = *cur;
    s.q = orientation.normalized();
    s.nb = invRotate(s.q, n);
    s.Lb = cmul(Jm, invRotate(s.q, omega));
    s.Lw = rotate(s.q, s.Lb);
    s.twoE = s.Lb & cmul(invJm, s.Lb);
    s.z = shape.supportDistanceOf<Type>(-s.nb);
    s.t = 0;
    s.displacement = Zero;
    }
    const flightState& s0 = *cur;

    vector V(U);

    result.kineticEnergyBefore =
        mass*specificKineticEnergy(V, s0.Lb, invJm);

    const scalar sinkJerk = sinkJerkFactor(Jm, invJm);

    const scalar invRb = 1/Rb;
    // The separation test's factor k of the sink rate (separationRate)
    scalar sepK = 1, invSepK = 1;
    separationFactor(shape, sepK, invSepK);
    const inertiaVertex iv(invJm);
    flightBounds fb(s0.Lb, invJm, iv, Rb, maxStepAngle_, sinkJerk);

    // The lowest point after a contact, if it no longer approaches the
    // wall (no new contact there: the test contact() would make first)
    bool leaving = false;

    // The height of the lowest point over the wall, kept with the state
    // (unchanged by a contact; that of a step's end unless a touch moved it)
    scalar gap = s0.z - shape.supportDistanceOf<Type>(-s0.nb);

    for (;;)
    {
        flightState& s = *cur;

        // Touching: a contact if the lowest point approaches the wall
        if (gap <= eps && !leaving)
        {
            vector Vb(invRotate(s.q, V));
            const vector Vb0(Vb);
            label nIter = 0;
            bool contactConverged = true;
            const vector r(shape.supportPointOf<Type>(-s.nb));
            if
            (
                contact
                (
                    r, s.nb, invJm, Vb, s.Lb, nIter, contactConverged
                )
            )
            {
                const vector Vc(Vb + (cmul(invJm, s.Lb) ^ r));
                leaving = !((s.nb & Vc) < -approachTolerance*mag(Vc));
                V += rotate(s.q, Vb - Vb0);
                ++result.nContacts;
                result.converged = result.converged && contactConverged;
                result.maxIterations = max(result.maxIterations, nIter);
                fb = flightBounds
                (
                    s.Lb, invJm, iv, Rb, maxStepAngle_, sinkJerk
                );
                s.Lw = rotate(s.q, s.Lb);
                s.twoE = s.Lb & cmul(invJm, s.Lb);

                if (result.nContacts >= maxContacts_)
                {
                    result.separated = false;
                    break;
                }
                continue;
            }
        }

        leaving = false;
        const scalar Vn = n & V;

        const separationRate sr(fb, sepK, invSepK);
        if (Vn > 0 && leftForGood(s.z, gap, Vn, V, sr, Rb, invRb))
        {
            result.separated = true;
            break;
        }

        // The lower bound of the gap over the longest step
        const scalar dtMax = fb.dtMax;
        const taylorGapBound<Type> g(shape, s, gap, Vn, invJm, fb.E);
        scalar gMax = 0;
        const scalar mMax = g.margin(dtMax, gMax);
        if (Vn > 0 && gap >= 0 && mMax > 0)
        {
            // Looking ahead: no touch over [0, dtMax] (g concave and
            // positive at both ends), and none after it by the bound of
            // leftForGood from the lowest point's largest possible sink at
            // dtMax: separated for good now
            if (leftForGood(s.z + Vn*dtMax, gMax, Vn, V, sr, Rb, invRb))
            {
                result.separated = true;
                break;
            }
        }
        if (Vn <= 0 && fb.sinkRate <= VSMALL)
        {
            // Sliding along the wall without rotating: never separates
            result.separated = false;
            break;
        }
        if (result.nFlightSteps >= maxFlightSteps_)
        {
            result.separated = false;
            break;
        }
        ++result.nFlightSteps;

        // A touch is located at a gap in [floor - eps, floor - eps/2],
        // floor = min(gap, 0): below the current gap, so a lowest point
        // that is leaving the wall is never found again
        const scalar floor = min(gap, 0);

        scalar dtMin = 0, dtCap = 0;
        scalar dt =
            flightStep(s.Lb, gap, Vn, invJm, fb.omegaMax, Rb, dtMin, dtCap);
        if (fb.omegaMax > 0)
        {
            const scalar safe =
                taylorSafeStep(g, gap, floor - eps, dtMax, mMax);
            // Proven free of touches over [0, safe]; at most one minimum
            // step beyond it unproven, as a minimum step from anywhere
            dt = max(dt, min(safe + dtMin, dtCap));
        }
        flightState& s1 = *next;
        advance(s, s1, dt, invJm, n, V);

        gap = s1.z - shape.supportDistanceOf<Type>(-s1.nb);
        if (gap < floor - eps)
        {
            const scalar target = floor - 0.75*eps;
            result.nRootSteps += locateTouch<Type>
            (
                shape, s, dt, gap - target, target, eps, Vn, invJm, n,
                V, s1
            );
            gap = s1.z - shape.supportDistanceOf<Type>(-s1.nb);
        }
        std::swap(cur, next);
    }

    const flightState& sEnd = *cur;
    U = V;
    omega = rotate(sEnd.q, cmul(invJm, sEnd.Lb));
    orientation = sEnd.q.normalized();

    result.kineticEnergyAfter =
        mass*specificKineticEnergy(V, sEnd.Lb, invJm);
    result.duration = sEnd.t;
    result.displacement = sEnd.displacement;

    return result;
}


Foam::reboundResult Foam::NonSphericalRebound::rebound
(
    const particleShape& shape,
    const scalar rho,
    vector& U,
    vector& omega,
    quaternion& orientation,
    const vector& wallNormal
) const
{
    typedef particleShape::shapeType shapeType;
    switch (shape.type())
    {
        case shapeType::sphere:
            return reboundOf<shapeType::sphere>
            (
                shape, rho, U, omega, orientation, wallNormal
            );
        case shapeType::ellipsoid:
            return reboundOf<shapeType::ellipsoid>
            (
                shape, rho, U, omega, orientation, wallNormal
            );
        case shapeType::prism:
            return reboundOf<shapeType::prism>
            (
                shape, rho, U, omega, orientation, wallNormal
            );
        case shapeType::cutPrism:
            break;
    }
    return reboundOf<shapeType::cutPrism>
    (
        shape, rho, U, omega, orientation, wallNormal
    );
}


void Foam::NonSphericalRebound::writeEntries(Ostream& os) const
{
    os.writeEntry
    (
        "normalRestitution", normalRestitutionNames[normalRestitution_]
    );
    if (normalRestitution_ == normalRestitutionType::lashkov)
    {
        os.writeEntry("A", A_);
        os.writeEntry("n", n_);
    }
    else
    {
        os.writeEntry("an", an_);
    }
    os.writeEntry("friction", frictionNames[friction_]);
    if (friction_ == frictionType::constant)
    {
        os.writeEntry("Cf", Cf_);
    }
    os.writeEntry("tolerance", tolerance_);
    os.writeEntry("maxIterations", maxIterations_);
    os.writeEntry("maxContacts", maxContacts_);
    os.writeEntry("maxFlightSteps", maxFlightSteps_);
    os.writeEntry("maxStepAngle", maxStepAngle_);
    os.writeEntry("minStepFraction", minStepFraction_);
    os.writeEntry("contactTolerance", contactTolerance_);
}


// ************************************************************************* //
