// Dimensions of expressions: propagated through GiNaC trees from the units of their symbols.
#pragma once

#include <ginac/ginac.h>

#include <map>
#include <optional>
#include <stdexcept>
#include <string>

#include "base/diagnostics.hpp"
#include "model/model.hpp"
#include "model/units.hpp"

namespace derive {

/// What is known of an expression's dimension. A pure number (no symbols: 2, 1e-12, sqrt(2), Pi)
/// is `free`: a factor that scales, and a term that takes the dimension expected of it, as
/// literals do in Modelica (mass = "1e-12" is a mass). `unknown` when a symbol without a unit
/// takes part (a world-form coordinate that declares none): such terms are not checked.
struct DimensionOf {
    enum class Kind { known, free, unknown };
    Kind kind = Kind::free;
    Dimension dimension;  // when known
};

/// Raised for an expression whose parts do not agree; the message names the part (the same
/// part in every process).
class DimensionError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// Rules: a sum's terms agree (free terms adapt); a product adds exponents; a power with a
/// rational exponent scales them (sqrt halves); other exponents, and the arguments of sin, cos,
/// tan, exp, log, tanh, ... must be dimensionless, and so are their results; abs keeps its
/// argument's dimension; the arguments of a function of several (atan2) agree.
class DimensionAnalysis {
public:
    /// Symbols not given have unknown dimension.
    void set(const GiNaC::symbol& s, const Dimension& d) { symbols_[s] = d; }

    /// The dimension of `e`; a DimensionError if its parts disagree.
    DimensionOf of(const GiNaC::ex& e) const;

    /// Every term of `e` (each operand of a sum, or e itself) must have dimension `want` (not
    /// checked when nullopt; `e` must still agree with itself). Otherwise an InputError at `pos`:
    /// "<what>: term l1*cos(theta0) has dimension m but kg was expected".
    void expect(const GiNaC::ex& e, const std::optional<Dimension>& want, const SourcePos& pos, const std::string& what) const;

private:
    struct Walk;
    template <class F>
    auto reproducibly(F&& f) const;
    DimensionOf visit(const GiNaC::ex& e, Walk& w) const;
    DimensionOf visit_uncached(const GiNaC::ex& e, Walk& w) const;
    std::map<GiNaC::ex, Dimension, GiNaC::ex_is_less> symbols_;
};

/// The analysis over a model's symbols: each coordinate q with its unit, dq in unit/s, ddq in
/// unit/s², the parameters and the inputs.
DimensionAnalysis dimension_analysis(const Model& model);

/// The dimension of a generalized force on coordinate `i`: energy per unit of q_i (N for m,
/// N*m for rad); nullopt when q_i has no unit.
std::optional<Dimension> generalized_force_dimension(const Model& model, std::size_t i);

/// An expression printed for a message, shortened past 120 characters.
std::string term_text(const GiNaC::ex& e);

}  // namespace derive
