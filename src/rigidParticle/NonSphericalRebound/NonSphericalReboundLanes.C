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

Description
    NonSphericalRebound::reboundBatch: the rebounds of many bodies of one
    shape type, four at a time in the four double lanes of the AVX2
    registers.  Each lane follows one body through the algorithm of
    NonSphericalRebound::rebound (NonSphericalRebound.C, eqs. 1-5 of
    Tsirkunov, Romanyuk & Panfilov): the same contact (the cubic F(s) =
    det M(s) f(s) of eqs. 3-5 by Newton's iteration, here with Halley's
    step, and the secant-accelerated substitution where it fails), the
    same flight bounds, separation tests, free-flight steps and touch
    location.  The four lanes advance together: each phase (contacts,
    separation tests, a step, touch location) runs for the lanes that need
    it, the others keep their state, and a lane whose body has separated
    takes the next body of the batch.  A lane that leaves the common path
    (a contact left to the regula falsi, a touch not located within its
    iterations, maxContacts or maxFlightSteps reached, sliding without
    rotation) hands its body to rebound(), which starts it again from its
    impact.  Every result is therefore rebound()'s, or the lanes' rendering
    of the same arithmetic, which differs from it by round-off (fused
    multiply-adds, a few sums in another order, glibc's vector exp and log
    for a_n and C_f; Halley's step converges to the same root within
    'tolerance'): the same contacts, velocities to ~1e-12
    (tests/unit/Test-rigidParticle, section Batch).

    The lanes are compiled for x86-64-v3 (AVX2, FMA); on a processor
    without them, for spheres and for friction none, reboundBatch calls
    rebound() for each body.  The lanes run with floating-point traps held
    (a lane without a body, or masked out of a phase, may divide by zero);
    the environment is restored on return.

\*---------------------------------------------------------------------------*/

#include "NonSphericalRebound.H"
#include <immintrin.h>
#include <cfenv>

// * * * * * * * * * * * * * * * * The lanes  * * * * * * * * * * * * * * * //

#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)
#pragma GCC push_options
#pragma GCC target("arch=x86-64-v3")
#define laneInline inline __attribute__((always_inline))

namespace
{

using Foam::scalar;
using Foam::label;

typedef double v4 __attribute__((vector_size(32)));
typedef long long m4 __attribute__((vector_size(32)));

laneInline v4 bc(const scalar x) { return v4{x, x, x, x}; }
laneInline v4 sel(const m4 m, const v4 a, const v4 b) { return m ? a : b; }
laneInline m4 sel(const m4 m, const m4 a, const m4 b)
{
    return (m & a) | (~m & b);
}
laneInline bool any(const m4 m)
{
    return _mm256_movemask_pd(reinterpret_cast<__m256d>(m)) != 0;
}
laneInline v4 vsqrt(const v4 x)
{
    return reinterpret_cast<v4>(_mm256_sqrt_pd(reinterpret_cast<__m256d>(x)));
}
laneInline v4 vabs(const v4 x)
{
    return reinterpret_cast<v4>
    (
        _mm256_andnot_pd(_mm256_set1_pd(-0.0), reinterpret_cast<__m256d>(x))
    );
}
// glibc's vector exp and log (libmvec, AVX2; at most 4 ulp)
extern "C" __m256d _ZGVdN4v_exp(__m256d);
extern "C" __m256d _ZGVdN4v_log(__m256d);
laneInline v4 vexp(const v4 x)
{
    return reinterpret_cast<v4>(_ZGVdN4v_exp(reinterpret_cast<__m256d>(x)));
}
laneInline v4 vlog(const v4 x)
{
    return reinterpret_cast<v4>(_ZGVdN4v_log(reinterpret_cast<__m256d>(x)));
}
// Foam::min/max: a < b ? a : b, b < a ? b : a
laneInline v4 vmin(const v4 a, const v4 b) { return a < b ? a : b; }
laneInline v4 vmax(const v4 a, const v4 b) { return a > b ? a : b; }

struct v3 { v4 x, y, z; };

laneInline v3 operator+(const v3& a, const v3& b)
{
    return {a.x + b.x, a.y + b.y, a.z + b.z};
}
laneInline v3 operator-(const v3& a, const v3& b)
{
    return {a.x - b.x, a.y - b.y, a.z - b.z};
}
laneInline v3 operator-(const v3& a) { return {-a.x, -a.y, -a.z}; }
laneInline v3 operator*(const v4 s, const v3& a)
{
    return {s*a.x, s*a.y, s*a.z};
}
laneInline v4 dot(const v3& a, const v3& b)
{
    return a.x*b.x + a.y*b.y + a.z*b.z;
}
laneInline v3 cross(const v3& a, const v3& b)
{
    return
    {
        a.y*b.z - a.z*b.y,
        a.z*b.x - a.x*b.z,
        a.x*b.y - a.y*b.x
    };
}
laneInline v3 cmul(const v3& a, const v3& b)
{
    return {a.x*b.x, a.y*b.y, a.z*b.z};
}
laneInline v4 magSqr(const v3& a) { return dot(a, a); }
laneInline v3 sel(const m4 m, const v3& a, const v3& b)
{
    return {sel(m, a.x, b.x), sel(m, a.y, b.y), sel(m, a.z, b.z)};
}

struct q4 { v4 w; v3 v; };

laneInline q4 sel(const m4 m, const q4& a, const q4& b)
{
    return {sel(m, a.w, b.w), sel(m, a.v, b.v)};
}

//- q.transform(v)
laneInline v3 rotate(const q4& q, const v3& v)
{
    const v3 uv(cross(q.v, v));
    return v + bc(2)*(q.w*uv + cross(q.v, uv));
}

//- q.invTransform(v)
laneInline v3 invRotate(const q4& q, const v3& v)
{
    const v3 uv(cross(q.v, v));
    return v + bc(2)*(cross(q.v, uv) - q.w*uv);
}

laneInline q4 operator*(const q4& a, const q4& b)
{
    return
    {
        a.w*b.w - dot(a.v, b.v),
        a.w*b.v + b.w*a.v + cross(a.v, b.v)
    };
}

// Lane i of a vector and its insertion
laneInline v3 setLane(v3 a, const int i, const Foam::vector& x)
{
    a.x[i] = x.x();
    a.y[i] = x.y();
    a.z[i] = x.z();
    return a;
}
laneInline Foam::vector lane(const v3& a, const int i)
{
    return Foam::vector(a.x[i], a.y[i], a.z[i]);
}

constexpr scalar approachTolerance = Foam::NonSphericalRebound::approachTolerance;
constexpr scalar flightTolerance = Foam::NonSphericalRebound::flightTolerance;


//- The shape's support function and point in the lanes (particleShape's
//  supportDistanceOf and supportPointOf, lane by lane)
template<Foam::particleShape::shapeType Type>
struct laneShape
{
    v3 h;       // half-axes a, b, c
    v4 cut;

    laneInline v4 distance(const v3& d) const
    {
        typedef Foam::particleShape::shapeType shapeType;
        if (Type == shapeType::ellipsoid)
        {
            const v3 e(cmul(h, d));
            return vsqrt(dot(e, e));
        }
        const v4 ex(h.x*vabs(d.x)), ey(h.y*vabs(d.y)), ez(h.z*vabs(d.z));
        if (Type == shapeType::prism)
        {
            return ex + ey + ez;
        }
        return ex + ey + ez - cut*vmin(ex, vmin(ey, ez));
    }

    laneInline v3 point(const v3& d) const
    {
        typedef Foam::particleShape::shapeType shapeType;
        if (Type == shapeType::ellipsoid)
        {
            const v3 e(cmul(h, d));
            return (bc(1)/vsqrt(dot(e, e)))*cmul(h, e);
        }
        // sign(d_i) h_i where |d_i| > featureTolerance |d| (compared
        // squared), else 0 (a free component)
        const v4 tol2
        (
            bc(Foam::sqr(Foam::particleShape::featureTolerance))*dot(d, d)
        );
        const v4 zero(bc(0));
        const m4 fx(d.x*d.x > tol2), fy(d.y*d.y > tol2), fz(d.z*d.z > tol2);
        v3 p
        {
            sel(fx, sel(d.x >= zero, h.x, -h.x), zero),
            sel(fy, sel(d.y >= zero, h.y, -h.y), zero),
            sel(fz, sel(d.z >= zero, h.z, -h.z), zero)
        };
        if (Type == shapeType::prism)
        {
            return p;
        }
        // cutPrism: the corner's vertices of the cut triangle; ties average
        const v4 ex(h.x*vabs(d.x)), ey(h.y*vabs(d.y)), ez(h.z*vabs(d.z));
        const v4 eMin(vmin(ex, vmin(ey, ez)));
        const v4 tolE(bc(Foam::particleShape::featureTolerance)*(ex + ey + ez));
        const m4 tx(ex - eMin <= tolE), ty(ey - eMin <= tolE), tz(ez - eMin <= tolE);
        const v4 one(bc(1));
        const v4 nTied(sel(tx, one, zero) + sel(ty, one, zero) + sel(tz, one, zero));
        const v4 factor(one - cut/nTied);
        const m4 corner(fx & fy & fz);
        return
        {
            sel(corner & tx, p.x*factor, p.x),
            sel(corner & ty, p.y*factor, p.y),
            sel(corner & tz, p.z*factor, p.z)
        };
    }
};


//- The state of the four lanes
struct laneFlight
{
    v3 V;           // centre velocity (world; a step leaves it, so the
                    // state after a step does not carry it)
    v3 Lb;          // angular momentum per unit mass (body)
    v3 Lw;          // the same in the world frame
    v4 twoE;
    q4 q;
    v3 nb;
    v4 z;
    v4 gap;
};

//- Constants of each lane's body
struct laneBody
{
    v3 invJm;
    v4 Rb, invRb, eps, sepK, invSepK, sinkJerk, aMax;
};

//- flightBounds in the lanes
struct laneBounds
{
    v4 omegaMax, sinkRate, invSinkRate, dtMax, E;
};


//- maxAngularSpeed, lane by lane: the largest of the three vertices (the
//  extreme one is the largest but by round-off)
laneInline v4 maxAngularSpeed(const v3& Lb, const v3& invJm, const v4 aMax)
{
    const v4 L2(magSqr(Lb));
    const v4 twoE(dot(Lb, cmul(invJm, Lb)));
    const v4 zero(bc(0));
    const v4 feasTol(bc(-1e-9)*L2);
    v4 best(zero);
    auto pair = [&](const v4 ai, const v4 aj)
    {
        const v4 d(ai - aj);
        const v4 yi(sel(vabs(d) > bc(Foam::SMALL)*ai, (twoE - aj*L2)/d, bc(0.5)*L2));
        const v4 yj(L2 - yi);
        const v4 value(vmax(yi, zero)*ai*ai + vmax(yj, zero)*aj*aj);
        const m4 feasible((yi >= feasTol) & (yj >= feasTol));
        best = sel(feasible, vmax(best, value), best);
    };
    pair(invJm.x, invJm.y);
    pair(invJm.x, invJm.z);
    pair(invJm.y, invJm.z);
    return sel
    (
        L2 == zero,
        zero,
        vmin(bc(1 + 1e-9)*vsqrt(best), vsqrt(L2)*aMax)
    );
}

laneInline laneBounds bounds
(
    const v3& Lb,
    const laneBody& b,
    const scalar maxStepAngle
)
{
    laneBounds fb;
    fb.omegaMax = maxAngularSpeed(Lb, b.invJm, b.aMax);
    fb.sinkRate = fb.omegaMax*b.Rb;
    fb.invSinkRate = sel(fb.sinkRate > bc(0), bc(1)/fb.sinkRate, bc(0));
    fb.dtMax = bc(maxStepAngle)/vmax(fb.omegaMax, bc(Foam::VSMALL));
    fb.E = b.sinkJerk*fb.omegaMax*fb.omegaMax*fb.omegaMax*b.Rb/bc(6);
    return fb;
}


//- leftForGood (NonSphericalRebound.C), lane by lane (for the lanes
//  wanted; the others may be false where they would be true)
laneInline m4 leftForGood
(
    const m4 wanted,
    const v4 z,
    const v4 gap,
    const v4 Vn,
    const v4 magV,
    const laneBounds& fb,
    const laneBody& b
)
{
    const v4 omega(b.sepK*fb.omegaMax);
    const v4 sinkRate(b.sepK*fb.sinkRate);
    const v4 invSinkRate(b.invSepK*fb.invSinkRate);
    const v4 Rb(b.Rb);
    const m4 r1((sinkRate <= bc(Foam::SMALL)*magV) | (z >= Rb));
    const m4 above(gap >= bc(0));
    const v4 sigma(z - gap);
    const m4 r2(Vn*(Rb - sigma) >= (Rb - z)*sinkRate);
    if (!any(wanted & ~r1 & above & ~r2))
    {
        return r1 | (above & r2);
    }
    const v4 sinPhi0(vmin(sigma*b.invRb, bc(1)));
    const v4 cosPhi0(vsqrt(bc(1) - sinPhi0*sinPhi0));
    const m4 r3(Vn >= cosPhi0*sinkRate);
    const v4 c(Vn*invSinkRate);
    const v4 sinPhiMin(vsqrt(vmax(bc(1) - c*c, bc(0))));
    const v4 y(vmax(sinPhiMin*cosPhi0 - c*sinPhi0, bc(0)));
    const m4 r4
    (
        (z - Rb*sinPhiMin)*omega + Vn*(y*(bc(1) + y*y/bc(6))) >= bc(0)
    );
    return r1 | (above & (r2 | r3 | r4));
}


//- taylorGapBound in the lanes
template<Foam::particleShape::shapeType Type>
struct laneGapBound
{
    const laneShape<Type>& shape;
    v3 d0, d1, d2;
    v4 z, Vn, h0, E;

    laneInline laneGapBound
    (
        const laneShape<Type>& shape,
        const laneFlight& s,
        const v3& invJm,
        const v4 Vn,
        const v4 E
    )
    :
        shape(shape),
        d0(-s.nb),
        z(s.z),
        Vn(Vn),
        h0(s.z - s.gap),
        E(E)
    {
        const v3 Omega(cmul(invJm, s.Lb));
        d1 = cross(d0, Omega);
        d2 = cross(d1, Omega) + cross(d0, cmul(invJm, cross(s.Lb, Omega)));
    }

    laneInline v4 margin(const v4 T, v4& gEnd) const
    {
        const v4 h1(shape.distance(d0 + (bc(0.5)*T)*d1));
        const v4 h2(shape.distance(d0 + T*(d1 + (bc(0.5)*T)*d2)));
        const v4 VT(Vn*T);
        gEnd = z + VT - h2 - E*T*T*T;
        const v4 b1(z + (VT - h0 - bc(2)*h1)/bc(3));
        const v4 b2(z + (bc(2)*VT - bc(2)*h1 - h2)/bc(3));
        return vmin(vmin(b1, b2), gEnd);
    }
};


//- freeRate (NonSphericalRebound.C) in the lanes: dL = L x J^-1 L,
//  dq = 1/2 q (0, Omega)
laneInline void freeRate
(
    const v3& L,
    const q4& q,
    const v3& invJm,
    v3& dL,
    q4& dq
)
{
    const v3 o(cmul(invJm, L));
    dL = cross(L, o);
    const v4 h(bc(0.5));
    dq.w = -h*dot(q.v, o);
    dq.v.x = h*(q.w*o.x + q.v.y*o.z - q.v.z*o.y);
    dq.v.y = h*(q.w*o.y + q.v.z*o.x - q.v.x*o.z);
    dq.v.z = h*(q.w*o.z + q.v.x*o.y - q.v.y*o.x);
}

laneInline q4 axpy(const q4& x, const v4 a, const q4& y)
{
    return {x.w + a*y.w, x.v + a*y.v};
}

//- inverseNorm (NonSphericalRebound.C) in the lanes
laneInline v4 inverseNorm(const q4& q)
{
    const v4 eps(q.w*q.w + dot(q.v, q.v) - bc(1));
    const v4 series(bc(1) + eps*(bc(-0.5) + eps*(bc(0.375) - bc(0.3125)*eps)));
    const m4 small(vabs(eps) <= bc(1e-4));
    if (!any(~small))
    {
        return series;
    }
    return sel(small, series, bc(1)/vsqrt(bc(1) + eps));
}

//- setOrientation (NonSphericalRebound.C) in the lanes: q normalised, Lb
//  from Lw, the energy projection, nb
laneInline void setOrientation
(
    laneFlight& s,
    const q4& q,
    const v3& invJm,
    const v3& n
)
{
    const v4 norm(inverseNorm(q));
    q4 qn{norm*q.w, norm*q.v};
    v3 Lb(invRotate(qn, s.Lw));
    const v3 Omega(cmul(invJm, Lb));
    const v4 e(dot(Lb, Omega) - s.twoE);
    const v3 g(cross(Lb, Omega));
    const v4 g2(magSqr(g));
    const m4 correct
    (
        (vabs(e) > bc(flightTolerance)*s.twoE)
      & (g2 > bc(Foam::VSMALL)*s.twoE*s.twoE)
    );
    if (any(correct))
    {
        const v3 halfDelta((bc(0.25)*e/g2)*g);
        const v4 x(magSqr(halfDelta));
        const m4 small(correct & (x <= bc(1e-6)));
        const v4 cNorm(bc(1) + x*(bc(-0.5) + bc(0.375)*x));
        const q4 c{cNorm, cNorm*halfDelta};
        qn = sel(small, qn*c, qn);
        Lb = sel(small, invRotate(c, Lb), Lb);
    }
    s.q = qn;
    s.Lb = Lb;
    s.nb = invRotate(qn, n);
}

//- advance (NonSphericalRebound.C): RK4 over dt from s0 into s
laneInline void advance
(
    const laneFlight& s0,
    laneFlight& s,
    const v4 dt,
    const v3& invJm,
    const v3& n,
    const v4 Vn
)
{
    const v4 h2(bc(0.5)*dt);
    v3 kL, sL, L;
    q4 kq, sq, q;
    freeRate(s0.Lb, s0.q, invJm, kL, kq);
    sL = kL; sq = kq;
    L = s0.Lb + h2*kL; q = axpy(s0.q, h2, kq);
    freeRate(L, q, invJm, kL, kq);
    sL = sL + bc(2)*kL; sq = axpy(sq, bc(2), kq);
    L = s0.Lb + h2*kL; q = axpy(s0.q, h2, kq);
    freeRate(L, q, invJm, kL, kq);
    sq = axpy(sq, bc(2), kq);
    L = s0.Lb + dt*kL; q = axpy(s0.q, dt, kq);
    freeRate(L, q, invJm, kL, kq);
    const v4 h6(dt/bc(6));
    q4 sum{sq.w + kq.w, sq.v + kq.v};
    q = axpy(s0.q, h6, sum);
    s.Lw = s0.Lw;
    s.twoE = s0.twoE;
    setOrientation(s, q, invJm, n);
    s.z = s0.z + Vn*dt;
}

//- stepInterpolant (NonSphericalRebound.C) in the lanes
struct laneInterpolant
{
    q4 c[6];

    static laneInline void rates
    (
        const laneFlight& s,
        const v3& invJm,
        const v4 dt,
        q4& v,
        q4& a
    )
    {
        v3 dL, unused;
        q4 dq, ddq1, ddq2;
        freeRate(s.Lb, s.q, invJm, dL, dq);
        freeRate(s.Lb, dq, invJm, unused, ddq1);
        freeRate(dL, s.q, invJm, unused, ddq2);
        v = {dt*dq.w, dt*dq.v};
        const v4 dt2(dt*dt);
        a = {dt2*(ddq1.w + ddq2.w), dt2*(ddq1.v + ddq2.v)};
    }

    laneInline laneInterpolant
    (
        const laneFlight& s0,
        const laneFlight& s1,
        const v3& invJm,
        const v4 dt
    )
    {
        q4 v0, a0, v1, a1;
        rates(s0, invJm, dt, v0, a0);
        rates(s1, invJm, dt, v1, a1);
        auto coeffs = [&](const v4 p0, const v4 p1, const v4 V0, const v4 V1,
                          const v4 A0, const v4 A1, v4* k)
        {
            const v4 d(p1 - p0);
            k[0] = p0;
            k[1] = V0;
            k[2] = bc(0.5)*A0;
            k[3] = bc(10)*d - bc(6)*V0 - bc(4)*V1 - bc(1.5)*A0 + bc(0.5)*A1;
            k[4] = bc(-15)*d + bc(8)*V0 + bc(7)*V1 + bc(1.5)*A0 - A1;
            k[5] = bc(6)*d - bc(3)*V0 - bc(3)*V1 - bc(0.5)*A0 + bc(0.5)*A1;
        };
        v4 k[6];
        coeffs(s0.q.w, s1.q.w, v0.w, v1.w, a0.w, a1.w, k);
        for (int i = 0; i < 6; ++i) c[i].w = k[i];
        coeffs(s0.q.v.x, s1.q.v.x, v0.v.x, v1.v.x, a0.v.x, a1.v.x, k);
        for (int i = 0; i < 6; ++i) c[i].v.x = k[i];
        coeffs(s0.q.v.y, s1.q.v.y, v0.v.y, v1.v.y, a0.v.y, a1.v.y, k);
        for (int i = 0; i < 6; ++i) c[i].v.y = k[i];
        coeffs(s0.q.v.z, s1.q.v.z, v0.v.z, v1.v.z, a0.v.z, a1.v.z, k);
        for (int i = 0; i < 6; ++i) c[i].v.z = k[i];
    }

    laneInline q4 operator()(const v4 u) const
    {
        q4 q(c[5]);
        for (int i = 4; i >= 0; --i)
        {
            q = axpy(c[i], u, q);
        }
        return q;
    }
};

//- contactMobility (NonSphericalRebound.C): K x per unit mass
laneInline v3 mobility(const v3& r, const v3& invJm, const v3& x)
{
    return x + cross(cmul(invJm, cross(r, x)), r);
}

} // End anonymous namespace


template<Foam::particleShape::shapeType Type>
__attribute__((flatten))
void Foam::NonSphericalRebound::reboundLanes
(
    const reboundBodies& bodies,
    const vector& U0,
    const vector& omega0,
    const vector& wallNormal,
    const scalar rho
) const
{
    const label nBodies = bodies.n;
    const particleShape* shapes = bodies.shapes;
    const quaternion* orientations = bodies.orientations;
    vector* U = bodies.U;
    vector* omega = bodies.omega;
    reboundResult* results = bodies.results;

    const vector nw(wallNormal/Foam::mag(wallNormal));
    const v3 n{bc(nw.x()), bc(nw.y()), bc(nw.z())};

    laneShape<Type> shape{};
    laneBody body{};
    laneFlight cur{}, nxt{};
    laneBounds fb{};
    m4 leaving{0, 0, 0, 0};
    m4 active{0, 0, 0, 0};
    v4 magV{};
    label who[4] = {-1, -1, -1, -1};
    label nContacts[4] = {0, 0, 0, 0};
    label nSteps[4] = {0, 0, 0, 0};
    scalar massOf[4] = {0, 0, 0, 0};
    const m4 laneBit[4] = {{-1, 0, 0, 0}, {0, -1, 0, 0}, {0, 0, -1, 0}, {0, 0, 0, -1}};

    label next = 0;

    // Lanes given a new body after this iteration's contacts: no step yet
    m4 fresh{0, 0, 0, 0};

    // The flight bounds of the lanes m from their Lb (all four computed)
    auto setBounds = [&](const m4 m)
    {
        const laneBounds b(bounds(cur.Lb, body, maxStepAngle_));
        fb.omegaMax = sel(m, b.omegaMax, fb.omegaMax);
        fb.sinkRate = sel(m, b.sinkRate, fb.sinkRate);
        fb.invSinkRate = sel(m, b.invSinkRate, fb.invSinkRate);
        fb.dtMax = sel(m, b.dtMax, fb.dtMax);
        fb.E = sel(m, b.E, fb.E);
    };

    // Give lane i the next body (false if none is left)
    auto fill = [&](const int i) -> bool
    {
        who[i] = -1;
        active &= ~laneBit[i];
        if (next >= nBodies)
        {
            return false;
        }
        const label k = next++;
        const particleShape& sh = shapes[k];
        const vector& Jm = sh.inertiaPerMass();
        const vector invJm(1/Jm.x(), 1/Jm.y(), 1/Jm.z());
        const scalar Rb = sh.boundingRadius();
        const quaternion q(orientations[k].normalized());
        const vector nb(q.invTransform(nw));
        const vector Lb(cmptMultiply(Jm, q.invTransform(omega0)));
        const vector Lw(q.transform(Lb));
        scalar sepK = 1, invSepK = 1;
        separationFactor(sh, sepK, invSepK);
        const scalar z = sh.supportDistanceOf<Type>(-nb);

        shape.h = setLane(shape.h, i, sh.halfAxes());
        shape.cut[i] = sh.cut();
        body.invJm = setLane(body.invJm, i, invJm);
        body.Rb[i] = Rb;
        body.invRb[i] = 1/Rb;
        body.eps[i] = contactTolerance_*Rb;
        body.sepK[i] = sepK;
        body.invSepK[i] = invSepK;
        body.sinkJerk[i] = sinkJerkFactor(Jm, invJm);
        body.aMax[i] = cmptMax(invJm);
        cur.V = setLane(cur.V, i, U0);
        cur.Lb = setLane(cur.Lb, i, Lb);
        cur.Lw = setLane(cur.Lw, i, Lw);
        cur.twoE[i] = Lb & vector(cmptMultiply(invJm, Lb));
        cur.q.w[i] = q.w();
        cur.q.v = setLane(cur.q.v, i, q.v());
        cur.nb = setLane(cur.nb, i, nb);
        cur.z[i] = z;
        cur.gap[i] = z - sh.supportDistanceOf<Type>(-nb);
        magV[i] = Foam::mag(U0);
        leaving &= ~laneBit[i];
        active |= laneBit[i];
        who[i] = k;
        nContacts[i] = 0;
        nSteps[i] = 0;
        massOf[i] = sh.mass(rho);
        fresh |= laneBit[i];
        setBounds(laneBit[i]);
        reboundResult& r = results[k];
        r = reboundResult();
        r.kineticEnergyBefore =
            massOf[i]*0.5*(magSqr(U0) + (Lb & vector(cmptMultiply(invJm, Lb))));
        return true;
    };

    // Lane i's body done: separated (its result from the lane), or handed
    // to rebound() from its impact
    auto finish = [&](const int i, const bool separated)
    {
        const label k = who[i];
        reboundResult& r = results[k];
        if (separated)
        {
            const vector invJm(lane(body.invJm, i));
            const vector Lb(lane(cur.Lb, i));
            const quaternion q(cur.q.w[i], lane(cur.q.v, i));
            U[k] = lane(cur.V, i);
            omega[k] = q.transform(cmptMultiply(invJm, Lb));
            r.nContacts = nContacts[i];
            r.converged = true;
            r.separated = true;
            r.nFlightSteps = nSteps[i];
            r.kineticEnergyAfter =
                massOf[i]*0.5*(magSqr(U[k]) + (Lb & vector(cmptMultiply(invJm, Lb))));
        }
        else
        {
            U[k] = U0;
            omega[k] = omega0;
            quaternion q(orientations[k]);
            r = rebound(shapes[k], rho, U[k], omega[k], q, wallNormal);
        }
        fill(i);
    };

    // The lanes ignore floating-point exceptions (a lane without a body, or
    // masked out of a phase, may divide by zero); the environment is
    // restored on return
    std::fenv_t fpEnv;
    std::feholdexcept(&fpEnv);

    for (int i = 0; i < 4; ++i)
    {
        fill(i);
    }

    const v4 zero(bc(0));

    while (any(active))
    {
        // Contacts, while a lane touches with its lowest point approaching
        for (;;)
        {
            const m4 touching(active & (cur.gap <= body.eps) & ~leaving);
            if (!any(touching))
            {
                break;
            }
            const v3& invJm = body.invJm;
            const v3 Vb(invRotate(cur.q, cur.V));
            const v3 r(shape.point(-cur.nb));
            const v3 Vc(Vb + cross(cmul(invJm, cur.Lb), r));
            const v4 vn(dot(cur.nb, Vc));
            const v4 magVc(vsqrt(magSqr(Vc)));
            const m4 approach(touching & (vn < bc(-approachTolerance)*magVc));
            // a touching lane not approaching: no contact, on to the step
            leaving |= touching & ~approach;
            if (!any(approach))
            {
                break;
            }

            // a_n and C_f (normalRestitution, frictionCoefficient) by
            // glibc's vector exp and log (|V_c|^n = exp(n log |V_c|))
            v4 an(bc(an_)), Cf(bc(Cf_));
            if (normalRestitution_ == normalRestitutionType::lashkov)
            {
                const m4 moving(magVc >= bc(VSMALL));
                const v4 speed(sel(moving, magVc, bc(1)));
                const v4 decay(vexp(bc(-A_)*vexp(bc(n_)*vlog(speed))));
                an = sel(moving, bc(1) - (bc(1) - decay)*(-vn/speed), bc(1));
            }
            if (friction_ == frictionType::exponential)
            {
                const v4 rrVV(vsqrt(magSqr(r)*magSqr(Vb)));
                const m4 defined(rrVV > bc(VSMALL));
                Cf = sel(defined, vexp(dot(r, Vb)/sel(defined, rrVV, bc(1))), bc(1));
            }

            const v3& nb = cur.nb;
            const v3 Kn(mobility(r, invJm, nb));
            const v4 Knn(dot(nb, Kn));
            const v4 dvc(-(bc(1) + an)*vn);

            // contactEquations: the tangent basis along the contact point's
            // tangential velocity
            const v3 Vct(Vc - vn*nb);
            v3 t1(Vct);
            {
                // Without tangential velocity (a normal impact without
                // spin): any direction normal to nb, from the axis along
                // which nb is smallest
                const m4 none(magSqr(Vct) <= bc(1e-24)*magVc*magVc);
                if (any(none))
                {
                    const v4 ax(vabs(nb.x)), ay(vabs(nb.y)), az(vabs(nb.z));
                    const v4 one(bc(1));
                    const m4 xMin((ax < ay) & (ax < az));
                    const m4 yMin(~(ax < ay) & (ay < az));
                    const v3 e
                    {
                        sel(xMin, one, zero),
                        sel(yMin, one, zero),
                        sel(xMin | yMin, zero, one)
                    };
                    t1 = sel(none, e - dot(e, nb)*nb, t1);
                }
                t1 = (bc(1)/vsqrt(magSqr(t1)))*t1;
            }
            const v3 t2(cross(nb, t1));
            const v3 Kt1(mobility(r, invJm, t1));
            const v3 Kt2(mobility(r, invJm, t2));
            const v4 Knt1(dot(nb, Kt1)), Knt2(dot(nb, Kt2));
            const v4 K11(dot(t1, Kt1)), K12(dot(t1, Kt2)), K22(dot(t2, Kt2));
            const v4 Ktn1(dot(t1, Kn)), Ktn2(dot(t2, Kn));
            const v4 g1(dot(t1, Vct)), g2(dot(t2, Vct));

            // Newton on the cubic F(s) = det M(s) f(s)
            const v4 k(Cf/magVc);
            const v4 h(bc(0.5)*k);
            const v4 D1(h*(K11 + K22));
            const v4 D2(h*h*(K11*K22 - K12*K12));
            const v4 a1(-k*g1);
            const v4 b1(-k*(bc(0.5)*Ktn1 + h*K22*g1) + k*h*K12*g2);
            const v4 c1(bc(0.5)*k*h*(K12*Ktn2 - K22*Ktn1));
            const v4 a2(-k*g2);
            const v4 b2(-k*(bc(0.5)*Ktn2 + h*K11*g2) + k*h*K12*g1);
            const v4 c2(bc(0.5)*k*h*(K12*Ktn1 - K11*Ktn2));
            const v4 F0(-dvc);
            const v4 F1(Knn - D1*dvc + Knt1*a1 + Knt2*a2);
            const v4 F2(D1*Knn - D2*dvc + Knt1*b1 + Knt2*b2);
            const v4 F3(D2*Knn + Knt1*c1 + Knt2*c2);

            v4 s(dvc/Knn);
            m4 fail{0, 0, 0, 0};
            m4 going(approach);
            m4 done{0, 0, 0, 0};
            for (label iter = 1; iter <= maxIterations_ && any(going); ++iter)
            {
                const v4 F(F0 + s*(F1 + s*(F2 + s*F3)));
                const v4 dF(F1 + s*(bc(2)*F2 + bc(3)*s*F3));
                const v4 ddF(bc(2)*F2 + bc(6)*F3*s);
                const m4 bad(going & ~(dF > zero));
                fail |= bad;
                going &= ~bad;
                // Halley's step (cubic convergence; Newton's where the
                // correction would not be smaller)
                const v4 denom(bc(2)*dF*dF - F*ddF);
                const v4 ds
                (
                    sel(denom > dF*dF, bc(2)*F*dF/denom, F/dF)
                );
                s = sel(going, s - ds, s);
                const m4 conv(going & (vabs(ds) <= bc(tolerance_)*vabs(s)));
                done |= conv;
                going &= ~conv;
            }
            // Tangential change for s (contactEquations::tangential): true
            // where M(s) is regular
            auto tangential = [&](const v4 x, v4& T1, v4& T2) -> m4
            {
                const v4 lambda(Cf*x/magVc);
                const v4 M11(bc(1) + bc(0.5)*lambda*K11);
                const v4 M12(bc(0.5)*lambda*K12);
                const v4 M22(bc(1) + bc(0.5)*lambda*K22);
                const v4 r1(-lambda*(g1 + bc(0.5)*Ktn1*x));
                const v4 r2(-lambda*(g2 + bc(0.5)*Ktn2*x));
                const v4 det(M11*M22 - M12*M12);
                const v4 invDet(bc(1)/det);
                T1 = (M22*r1 - M12*r2)*invDet;
                T2 = (M11*r2 - M12*r1)*invDet;
                return vabs(det) >= bc(1e-14);
            };
            v4 T1, T2;
            const m4 newtonOk(done & (s > zero) & tangential(s, T1, T2));

            // Where Newton failed: the secant-accelerated substitution
            // (contactEquations::substitution)
            const m4 retry(approach & ~newtonOk);
            m4 ok(newtonOk);
            if (any(retry))
            {
                v4 x(dvc/Knn), xPrev(x), gPrev(zero);
                m4 havePrev{0, 0, 0, 0};
                m4 iterating(retry);
                m4 converged{0, 0, 0, 0};
                v4 U1(zero), U2(zero);
                for (label iter = 1; iter <= maxIterations_ && any(iterating); ++iter)
                {
                    v4 S1, S2;
                    const m4 regular(tangential(x, S1, S2));
                    iterating &= regular;
                    const v4 g((dvc - Knt1*S1 - Knt2*S2)/Knn - x);
                    const m4 conv(iterating & (vabs(g) <= bc(tolerance_)*vabs(x)));
                    converged |= conv;
                    U1 = sel(conv, S1, U1);
                    U2 = sel(conv, S2, U2);
                    iterating &= ~conv;
                    v4 xNext(x + g);
                    const v4 secant(x - g*(x - xPrev)/(g - gPrev));
                    xNext = sel(havePrev & (g != gPrev) & (secant > zero), secant, xNext);
                    xPrev = sel(iterating, x, xPrev);
                    gPrev = sel(iterating, g, gPrev);
                    havePrev |= iterating;
                    x = sel(iterating, xNext, x);
                }
                // a pulling wall (x <= 0) is left to rebound()'s regula falsi
                const m4 subOk(converged & (x > zero));
                s = sel(subOk, x, s);
                T1 = sel(subOk, U1, T1);
                T2 = sel(subOk, U2, T2);
                ok |= subOk;
            }
            fail = approach & ~ok;

            // The lanes that failed start again in rebound()
            for (int i = 0; i < 4; ++i)
            {
                if (fail[i])
                {
                    finish(i, false);
                }
            }
            const m4 apply(approach & ~fail);

            const v3 dV(s*nb + T1*t1 + T2*t2);
            const v3 Vb1(Vb + dV);
            const v3 Lb1(cur.Lb + cross(r, dV));
            const v3 Vc1(Vb1 + cross(cmul(invJm, Lb1), r));
            const v4 vn1(dot(nb, Vc1));
            const m4 stillApproaching
            (
                vn1 < bc(-approachTolerance)*vsqrt(magSqr(Vc1))
            );
            leaving = sel(apply, ~stillApproaching, leaving);
            cur.V = sel(apply, cur.V + rotate(cur.q, dV), cur.V);
            cur.Lb = sel(apply, Lb1, cur.Lb);
            cur.Lw = sel(apply, rotate(cur.q, Lb1), cur.Lw);
            cur.twoE = sel(apply, dot(Lb1, cmul(invJm, Lb1)), cur.twoE);
            magV = sel(apply, vsqrt(magSqr(cur.V)), magV);
            setBounds(apply);
            for (int i = 0; i < 4; ++i)
            {
                if (apply[i] && ++nContacts[i] >= maxContacts_)
                {
                    finish(i, false);
                }
            }
        }
        if (!any(active))
        {
            break;
        }
        leaving = m4{0, 0, 0, 0};
        fresh = m4{0, 0, 0, 0};

        const v4 Vn(dot(n, cur.V));
        const m4 rising(active & (Vn > zero));

        // Separated now, or after the longest step's proven gap
        m4 separated
        (
            rising & leftForGood(rising, cur.z, cur.gap, Vn, magV, fb, body)
        );
        const laneGapBound<Type> g(shape, cur, body.invJm, Vn, fb.E);
        v4 gMax;
        const v4 mMax(g.margin(fb.dtMax, gMax));
        const m4 ahead(rising & ~separated & (cur.gap >= zero) & (mMax > zero));
        if (any(ahead))
        {
            separated |=
                ahead
              & leftForGood
                (
                    ahead, cur.z + Vn*fb.dtMax, gMax, Vn, magV, fb, body
                );
        }

        // Lanes off the common path: sliding without rotating, the step cap
        m4 off(active & ~separated & (Vn <= zero) & (fb.sinkRate <= bc(VSMALL)));
        for (int i = 0; i < 4; ++i)
        {
            if (active[i] && !separated[i] && nSteps[i] >= maxFlightSteps_)
            {
                off[i] = -1;
            }
        }
        for (int i = 0; i < 4; ++i)
        {
            if (separated[i])
            {
                finish(i, true);
            }
            else if (off[i])
            {
                finish(i, false);
            }
        }
        const m4 stepping(active & ~fresh);
        if (!any(stepping))
        {
            continue;
        }

        // The step of the lanes that go on (g, mMax, Vn are theirs)
        const v4 floor(vmin(cur.gap, zero));
        const v4 thr(floor - body.eps);
        const v3& invJm = body.invJm;
        const v4 omegaBound
        (
            vmin(fb.omegaMax, bc(1.2)*vsqrt(magSqr(cmul(invJm, cur.Lb))))
        );
        const v4 invApproach
        (
            bc(1)/(vmax(-Vn, zero) + omegaBound*body.Rb)
        );
        v4 dtMin(bc(minStepFraction_)*body.Rb*invApproach);
        v4 dt(vmax(vmax(cur.gap, zero)*invApproach, dtMin));
        const m4 rotating(omegaBound > zero);
        const v4 dtCap(sel(rotating, bc(maxStepAngle_)/omegaBound, bc(GREAT)));
        dt = sel(rotating, vmin(dt, dtCap), dt);
        dtMin = sel(rotating, vmin(dtMin, dtCap), dtMin);

        // taylorSafeStep
        {
            const m4 spinning(fb.omegaMax > zero);
            const m4 room(cur.gap - thr > zero);
            const m4 whole(mMax - thr > zero);
            v4 safe(sel(room & whole, fb.dtMax, zero));
            const m4 bisect(stepping & spinning & room & ~whole);
            if (any(bisect))
            {
                v4 lo(zero), hi(fb.dtMax);
                for (int iter = 0; iter < 2; ++iter)
                {
                    const v4 t(bc(0.5)*(lo + hi));
                    v4 gEnd;
                    const m4 up(g.margin(t, gEnd) > thr);
                    lo = sel(up, t, lo);
                    hi = sel(up, hi, t);
                }
                safe = sel(bisect, lo, safe);
            }
            dt = sel(spinning, vmax(dt, vmin(safe + dtMin, dtCap)), dt);
        }
        dt = sel(stepping, dt, zero);

        advance(cur, nxt, dt, invJm, n, Vn);
        nxt.gap = nxt.z - shape.distance(-nxt.nb);
        for (int i = 0; i < 4; ++i)
        {
            nSteps[i] += stepping[i] ? 1 : 0;
        }

        // Touches below the wall: located on the step's interpolant
        const m4 below(stepping & (nxt.gap < thr));
        if (any(below))
        {
            const v4 target(floor - bc(0.75)*body.eps);
            const v4 eps(body.eps);
            v4 f(nxt.gap - target);
            v4 lo(zero), hi(dt), tau(dt);
            {
                const v3 x(shape.point(-nxt.nb));
                const v4 r1(dt*(Vn + dot(x, cross(nxt.nb, cmul(invJm, nxt.Lb)))));
                const v4 f0(cur.z + dot(x, cur.nb) - target);
                const v4 r0(dt*(Vn + dot(x, cross(cur.nb, cmul(invJm, cur.Lb)))));
                const m4 pos(f0 > zero);
                const v4 c2(bc(3)*(f - f0) - bc(2)*r0 - r1);
                const v4 c3(bc(2)*(f0 - f) + r0 + r1);
                v4 u(f0/(f0 - f));
                m4 go(pos);
                for (int iter = 0; iter < 3 && any(go); ++iter)
                {
                    const v4 p(f0 + u*(r0 + u*(c2 + u*c3)));
                    const v4 dp(r0 + u*(bc(2)*c2 + bc(3)*u*c3));
                    const v4 nx(sel(dp < zero, u - p/dp, bc(-1)));
                    const m4 ok(go & (nx > zero) & (nx < bc(1)));
                    u = sel(ok, nx, u);
                    go &= ok;
                }
                tau = sel(pos, u*dt, bc(0.5)*dt);
            }

            const laneInterpolant qi(cur, nxt, invJm, dt);
            const v4 invDt(bc(1)/dt);
            m4 going(below);
            q4 qEnd(nxt.q);
            v4 tauEnd(tau);
            for (label iter = 0; iter < 100 && any(going); ++iter)
            {
                const q4 q(qi(tau*invDt));
                const v4 norm(inverseNorm(q));
                const q4 qn{norm*q.w, norm*q.v};
                const v3 nb(invRotate(qn, n));
                f = cur.z + Vn*tau - shape.distance(-nb) - target;
                const m4 found
                (
                    going
                  & ((vabs(f) <= bc(0.25)*eps) | (hi - lo <= bc(SMALL)*dt))
                );
                qEnd = sel(found, q, qEnd);
                tauEnd = sel(found, tau, tauEnd);
                going &= ~found;
                const m4 up(f > zero);
                lo = sel(going & up, tau, lo);
                hi = sel(going & ~up, tau, hi);
                const v3 Omega(cmul(invJm, invRotate(qn, cur.Lw)));
                const v3 x(shape.point(-nb));
                const v4 rate(Vn + dot(x, cross(nb, Omega)));
                v4 nx(sel(rate < zero, tau - f/rate, bc(-1)));
                nx = sel((nx > lo) & (nx < hi), nx, bc(0.5)*(lo + hi));
                tau = sel(going, nx, tau);
            }
            // not located within the iterations: rebound() again
            for (int i = 0; i < 4; ++i)
            {
                if (going[i])
                {
                    finish(i, false);
                }
            }
            const m4 located(below & ~going);
            laneFlight at(nxt);
            setOrientation(at, qEnd, invJm, n);
            at.z = cur.z + Vn*tauEnd;
            at.gap = at.z - shape.distance(-at.nb);
            nxt.q = sel(located, at.q, nxt.q);
            nxt.Lb = sel(located, at.Lb, nxt.Lb);
            nxt.nb = sel(located, at.nb, nxt.nb);
            nxt.z = sel(located, at.z, nxt.z);
            nxt.gap = sel(located, at.gap, nxt.gap);
        }
        // The stepped lanes take the step's end (a lane given a new body
        // above keeps it)
        const m4 moved(stepping & ~fresh);
        cur.Lb = sel(moved, nxt.Lb, cur.Lb);
        cur.q = sel(moved, nxt.q, cur.q);
        cur.nb = sel(moved, nxt.nb, cur.nb);
        cur.z = sel(moved, nxt.z, cur.z);
        cur.gap = sel(moved, nxt.gap, cur.gap);
    }

    std::fesetenv(&fpEnv);
}

#undef laneInline
#pragma GCC pop_options

#endif


// * * * * * * * * * * * * * * * * Dispatch * * * * * * * * * * * * * * * * //

bool Foam::NonSphericalRebound::lanesAvailable()
{
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)
    static const bool avx2 =
        __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
    return avx2;
#else
    return false;
#endif
}


void Foam::NonSphericalRebound::reboundBatch
(
    const reboundBodies& bodies,
    const vector& U0,
    const vector& omega0,
    const vector& wallNormal,
    const scalar rho
) const
{
    bool lanes =
        bodies.n > 0
     && lanesAvailable()
     && friction_ != frictionType::none
     && !(friction_ == frictionType::constant && Cf_ <= 0);
    for (label i = 1; lanes && i < bodies.n; ++i)
    {
        lanes = bodies.shapes[i].type() == bodies.shapes[0].type();
    }
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)
    if (lanes)
    {
        typedef particleShape::shapeType shapeType;
        switch (bodies.shapes[0].type())
        {
            case shapeType::ellipsoid:
                reboundLanes<shapeType::ellipsoid>
                (
                    bodies, U0, omega0, wallNormal, rho
                );
                return;
            case shapeType::prism:
                reboundLanes<shapeType::prism>
                (
                    bodies, U0, omega0, wallNormal, rho
                );
                return;
            case shapeType::cutPrism:
                reboundLanes<shapeType::cutPrism>
                (
                    bodies, U0, omega0, wallNormal, rho
                );
                return;
            case shapeType::sphere:
                break;
        }
    }
#endif
    for (label i = 0; i < bodies.n; ++i)
    {
        bodies.U[i] = U0;
        bodies.omega[i] = omega0;
        quaternion q(bodies.orientations[i]);
        bodies.results[i] =
            rebound
            (
                bodies.shapes[i], rho, bodies.U[i], bodies.omega[i], q,
                wallNormal
            );
    }
}


// ************************************************************************* //
