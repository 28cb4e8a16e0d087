// A canonical form for polynomials in sin qᵢ, cos qᵢ: equal expressions compare equal.
#pragma once

#include <ginac/ginac.h>

#include <map>
#include <vector>

namespace derive {

/// Works modulo sin² + cos² = 1 for a fixed list of angles (the coordinates).
/// Arguments that are integer combinations of the angles (sin(2q), cos(q0 - q1)) are
/// first expanded with the addition formulas; other trigonometric terms stay opaque, and so
/// do non-integer powers and other functions (sqrt(2 - cos² q), exp(q)), whose bases and
/// arguments are brought to the same normal form first.
class TrigCanonical {
public:
    explicit TrigCanonical(const std::vector<GiNaC::ex>& angles);

    /// The unique normal form: expanded, every cos qᵢ to at most the first power
    /// (cos² → 1 − sin²). Rational expressions are normalized to numerator/denominator.
    GiNaC::ex canonical(const GiNaC::ex& e) const;

    /// The same normal form with sin qᵢ reduced instead (sin² → 1 − cos²).
    GiNaC::ex canonical_in_cos(const GiNaC::ex& e) const;

    /// Whichever of the two normal forms has fewer terms: what reports print.
    GiNaC::ex simplest(const GiNaC::ex& e) const;

    /// True when `e` is identically zero modulo the identity.
    bool is_zero(const GiNaC::ex& e) const;

    /// Applies `canonical` to every entry.
    GiNaC::matrix canonical(const GiNaC::matrix& m) const;
    GiNaC::matrix simplest(const GiNaC::matrix& m) const;

    /// The angles (coordinates) this form works over.
    std::vector<GiNaC::ex> angle_symbols() const;

private:
    struct Angle {
        GiNaC::ex q;             // the coordinate (a real symbol of the model)
        GiNaC::realsymbol s, c;  // stand-ins for sin q, cos q
    };
    GiNaC::ex to_polynomial(const GiNaC::ex& e, bool reduce_cos) const;
    GiNaC::ex from_polynomial(const GiNaC::ex& e) const;
    GiNaC::ex to_stand_ins(const GiNaC::ex& e) const;
    GiNaC::ex reduce(const GiNaC::ex& poly, bool reduce_cos) const;
    bool mentions_angle(const GiNaC::ex& e) const;
    GiNaC::ex hide_opaque(const GiNaC::ex& e, GiNaC::exmap& hidden, std::map<GiNaC::ex, GiNaC::ex, GiNaC::ex_is_less>& names) const;
    std::pair<GiNaC::ex, GiNaC::ex> sin_cos_of(const GiNaC::ex& arg) const;
    GiNaC::ex normal_form(const GiNaC::ex& e, bool reduce_cos) const;

    std::vector<Angle> angles_;
};

/// Number of terms of an expanded expression (1 for a non-sum, 0 for zero).
std::size_t term_count(const GiNaC::ex& e);

/// The terms of an expanded expression.
std::vector<GiNaC::ex> terms_of(const GiNaC::ex& e);

}  // namespace derive
