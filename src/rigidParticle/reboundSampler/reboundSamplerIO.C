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

#include "reboundSampler.H"
#include "jsonObject.H"
#include "OSspecific.H"
#include "mathematicalConstants.H"

#include <fstream>
#include <iomanip>
#include <limits>
#include <sstream>

using Foam::constant::mathematical::pi;

// * * * * * * * * * * * * * * * Local Functions  * * * * * * * * * * * * * //

namespace
{

//- A number with 8 significant digits
std::string fmt(const Foam::scalar x)
{
    std::ostringstream os;
    os << std::setprecision(8) << x;
    return os.str();
}

} // End anonymous namespace


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

std::vector<Foam::scalar> Foam::reboundSampler::rowWeights
(
    const label row
) const
{
    std::vector<scalar> weight(nShapes(), 0);
    if (row < nShapes())
    {
        weight[row] = 1;
    }
    else
    {
        for (label s = 0; s < nShapes(); ++s)
        {
            weight[s] = population_.fraction(shapes_[s]);
        }
    }
    return weight;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::reboundSampler::rowStatistics Foam::reboundSampler::statistics
(
    const label angleI,
    const label row
) const
{
    const std::vector<scalar> weight(rowWeights(row));
    const label nA2 = nAngleBins*nAngleBins;

    rowStatistics m;
    m.name =
        row < nShapes()
      ? particleShape::shapeTypeNames[shapes_[row]]
      : word("mixture");
    m.V.assign(nVelocityBins_, 0);
    m.v.assign(nVelocityBins_, 0);
    m.u.assign(nVelocityBins_, 0);
    m.contacts.assign(nContactBins_, 0);
    m.angles.assign(nA2, 0);

    for (label s = 0; s < nShapes(); ++s)
    {
        if (weight[s] == 0) continue;
        const sums& b = runSums(angleI, s);
        const histograms& h = runHistograms(angleI, s);
        const scalar w = weight[s]/b.n;
        m.meanV += w*b.V; m.meanv += w*b.v; m.meanu += w*b.u;
        m.meanw += w*b.w; m.meanEnergyRatio += w*b.energyRatio;
        m.meanSpin += w*b.spin; m.meanContacts += w*b.contacts;

        // Variance of the (stratified) mean
        const scalar mV = b.V/b.n, mv = b.v/b.n, mu = b.u/b.n;
        m.varV += sqr(weight[s])*(b.V2/b.n - mV*mV)/b.n;
        m.varv += sqr(weight[s])*(b.v2/b.n - mv*mv)/b.n;
        m.varu += sqr(weight[s])*(b.u2/b.n - mu*mu)/b.n;
        m.nUnseparated += b.nUnseparated;
        m.nUnconverged += b.nUnconverged;

        for (label i = 0; i < nVelocityBins_; ++i)
        {
            m.V[i] += w*h.V[i]; m.v[i] += w*h.v[i]; m.u[i] += w*h.u[i];
        }
        for (label i = 0; i < nContactBins_; ++i)
        {
            m.contacts[i] += w*h.contacts[i];
        }
        for (label i = 0; i < nA2; ++i)
        {
            m.angles[i] += w*h.angles[i];
        }
    }
    return m;
}


Foam::scalar Foam::reboundSampler::mode
(
    const std::vector<scalar>& weights
) const
{
    const size_t n = weights.size();
    size_t best = 0;
    for (size_t i = 1; i < n; ++i)
    {
        if (weights[i] > weights[best]) best = i;
    }
    if (best == 0 || best + 1 >= n)
    {
        return std::numeric_limits<scalar>::quiet_NaN();
    }
    const scalar wm = weights[best - 1];
    const scalar w0 = weights[best];
    const scalar wp = weights[best + 1];
    const scalar curvature = wm - 2*w0 + wp;
    const scalar shift =
        curvature < 0 ? max(min(0.5*(wm - wp)/curvature, 0.5), -0.5) : 0;
    return -ratioRange + (best + 0.5 + shift)*binWidth_;
}


void Foam::reboundSampler::writeEntries(Ostream& os) const
{
    os  << "population" << nl;
    population_.writeEntries(os);
    os  << "rebound" << nl;
    model_.writeEntries(os);
}


std::string Foam::reboundSampler::json
(
    const particleShape& shape,
    const vector& U,
    const vector& omega,
    const quaternion& q,
    const reboundResult& r
)
{
    std::ostringstream os;
    os << std::setprecision(17);
    auto vec = [&os](const vector& x)
    {
        os << '[' << x.x() << ", " << x.y() << ", " << x.z() << ']';
    };
    os << "{\"shape\": \"" << shape.typeName() << "\", \"U\": ";
    vec(U);
    os << ", \"omega\": ";
    vec(omega);
    os << ", \"orientation\": [" << q.w() << ", " << q.v().x() << ", "
       << q.v().y() << ", " << q.v().z() << "]"
       << ", \"contacts\": " << r.nContacts
       << ", \"converged\": " << (r.converged ? "true" : "false")
       << ", \"separated\": " << (r.separated ? "true" : "false")
       << ", \"kineticEnergyBefore\": " << r.kineticEnergyBefore
       << ", \"kineticEnergyAfter\": " << r.kineticEnergyAfter
       << ", \"duration\": " << r.duration << "}";
    return os.str();
}


void Foam::reboundSampler::write
(
    const fileName& outDir,
    const bool indicatrix3D
) const
{
    mkDir(outDir);

    if (targetError_ > 0)
    {
        jsonObject json;
        json.add("target_relative_error", targetError_);
        json.add("relative_error", reachedError_);
        json.add("trials_per_angle_and_shape", nTrials_);
        json.add("reached", reachedError_ <= targetError_);
        json.write(outDir/"targetError.json");
    }

    std::ofstream summary((outDir/"summary.csv").c_str());
    summary
        << "alpha1_deg,shape,speed_m_s,N,mean_V,mean_v,mean_u,mode_V,mode_v,"
        << "mode_u,mean_contacts,se_V,se_v,se_u,mean_w,mean_energy_ratio,"
        << "mean_spin,n_unseparated,n_unconverged\n";
    std::ofstream contactsFile((outDir/"contacts.csv").c_str());
    contactsFile << "alpha1_deg,shape,contacts,fraction\n";

    const label nA = nAngleBins;
    const scalar dAngle = pi/nA;

    for (label angleI = 0; angleI < nAngles(); ++angleI)
    {
        const std::string alpha(fmt(alpha1_[angleI]));
        const std::string aName(Foam::name(alpha1_[angleI]).c_str());
        std::ofstream f2((outDir/("indicatrix2D_" + aName + ".csv")).c_str());
        f2 << "shape,alpha2_deg,F\n";
        std::ofstream f3;
        if (indicatrix3D)
        {
            f3.open((outDir/("indicatrix3D_" + aName + ".csv")).c_str());
            f3 << "shape,alpha2_deg,beta2_deg,I\n";
        }

        for (label row = 0; row < nRows(); ++row)
        {
            const rowStatistics m(statistics(angleI, row));
            const std::string& name = m.name;

            summary
                << alpha << ',' << name << ',' << fmt(speed_) << ','
                << nTrials_ << ',' << fmt(m.meanV) << ',' << fmt(m.meanv)
                << ',' << fmt(m.meanu) << ',' << fmt(mode(m.V)) << ','
                << fmt(mode(m.v)) << ',' << fmt(mode(m.u)) << ','
                << fmt(m.meanContacts) << ','
                << fmt(Foam::sqrt(max(m.varV, 0))) << ','
                << fmt(Foam::sqrt(max(m.varv, 0))) << ','
                << fmt(Foam::sqrt(max(m.varu, 0))) << ','
                << fmt(m.meanw) << ',' << fmt(m.meanEnergyRatio) << ','
                << fmt(m.meanSpin) << ',' << m.nUnseparated << ','
                << m.nUnconverged << '\n';

            for (label c = 0; c < nContactBins_; ++c)
            {
                if (m.contacts[c] > 0)
                {
                    contactsFile
                        << alpha << ',' << name << ',' << c << ','
                        << fmt(m.contacts[c]) << '\n';
                }
            }

            for (label i = 0; i < nA; ++i)
            {
                scalar F = 0;
                for (label j = 0; j < nA; ++j)
                {
                    F += m.angles[i*nA + j];
                }
                f2  << name << ',' << fmt(i + 0.5) << ',' << fmt(F/dAngle)
                    << '\n';
            }
            for (label i = 0; indicatrix3D && i < nA; ++i)
            {
                for (label j = 0; j < nA; ++j)
                {
                    const scalar beta = -0.5*pi + (j + 0.5)*dAngle;
                    f3  << name << ',' << fmt(i + 0.5) << ','
                        << fmt(-90 + j + 0.5) << ','
                        << fmt
                           (
                               m.angles[i*nA + j]
                              /(dAngle*dAngle*Foam::cos(beta))
                           )
                        << '\n';
                }
            }
        }
    }
}


// ************************************************************************* //
