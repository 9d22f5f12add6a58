// SPDX-License-Identifier: BSD-3-Clause
#include <marco/behaviour/Fuzzy.h>

#include <algorithm>
#include <cmath>

namespace marco::behaviour
{
FuzzySet FuzzySet::triangle(const Domain& d, double peak, double half_width)
{
    FuzzySet f(d);
    for (int i = 0; i < d.points; ++i)
    {
        f[i] = half_width > 0 ? std::max(0.0, 1.0 - std::abs(d.value(i) - peak) / half_width)
                              : (std::abs(d.value(i) - peak) < 1e-9 ? 1.0 : 0.0);
    }
    return f;
}

void FuzzySet::addRule(double truth, const FuzzySet& consequent)
{
    const double t = std::clamp(truth, 0.0, 1.0);
    for (std::size_t i = 0; i < m_mu.size(); ++i)
    {
        m_mu[i] = std::max(m_mu[i], std::min(t, consequent.m_mu[i]));
    }
}

double FuzzySet::height() const
{
    return m_mu.empty() ? 0 : *std::max_element(m_mu.begin(), m_mu.end());
}

double FuzzySet::centroid() const
{
    double sum = 0, weighted = 0;
    for (int i = 0; i < m_domain.points; ++i)
    {
        sum += m_mu[static_cast<std::size_t>(i)];
        weighted += m_mu[static_cast<std::size_t>(i)] * m_domain.value(i);
    }
    return sum > 1e-12 ? weighted / sum : 0.5 * (m_domain.lo + m_domain.hi);
}

double near(double distance, double full, double none)
{
    if (distance <= full)
    {
        return 1;
    }
    if (distance >= none)
    {
        return 0;
    }
    return (none - distance) / (none - full);
}

}  // namespace marco::behaviour
