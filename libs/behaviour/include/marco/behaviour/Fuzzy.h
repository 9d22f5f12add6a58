// SPDX-License-Identifier: BSD-3-Clause
// Fuzzy sets over one control variable, as in Saffiotti, Ruspini and Konolige, "Blending
// reactivity and goal-directedness in a fuzzy controller" (IEEE FUZZ 1993): a behaviour says
// how desirable each value of a control (speed, turn rate) is; the desirabilities of several
// behaviours are blended and the result defuzzified by its centroid.
#pragma once

#include <vector>

namespace marco::behaviour
{
/** Evenly spaced values lo, lo + step, ..., hi of a control variable. */
struct Domain
{
    double lo{0}, hi{1};
    int points{2};
    double value(int i) const { return lo + (hi - lo) * i / (points - 1); }
};

class FuzzySet
{
public:
    explicit FuzzySet(const Domain& d) : m_domain(d), m_mu(static_cast<std::size_t>(d.points), 0.0)
    {
    }
    /** 1 at peak, falling linearly to 0 at peak ± half_width. */
    static FuzzySet triangle(const Domain& d, double peak, double half_width);

    const Domain& domain() const { return m_domain; }
    double operator[](int i) const { return m_mu[static_cast<std::size_t>(i)]; }
    double& operator[](int i) { return m_mu[static_cast<std::size_t>(i)]; }
    /** The rule "if (truth) then this": this set cut at the truth value, joined (max) in. */
    void addRule(double truth, const FuzzySet& consequent);
    /** The largest desirability. */
    double height() const;
    /** The centroid: the crisp value (the domain's middle when the set is empty). */
    double centroid() const;
    bool empty() const { return height() <= 1e-9; }

private:
    Domain m_domain;
    std::vector<double> m_mu;
};

/** Fuzzy truth that a distance is "near": 1 up to `full`, 0 from `none` on, linear between. */
double near(double distance, double full, double none);

}  // namespace marco::behaviour
