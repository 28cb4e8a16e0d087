// Units of the model file: UDUNITS-2 reads each unit string into a dimension over the SI base units.
#pragma once

#include <ginac/ginac.h>

#include <array>
#include <string>

#include "base/diagnostics.hpp"

namespace derive {

/// A physical dimension: rational exponents of the SI base units kg, m, s, A, K, mol, cd
/// (rational because sqrt halves them). Plane and solid angles (rad, sr) are dimensionless.
class Dimension {
public:
    static constexpr std::size_t base_count = 7;
    /// The symbols of the base units, in exponent order.
    static const std::array<const char*, base_count>& base_symbols();

    Dimension() = default;  // dimensionless
    static Dimension base(std::size_t i, const GiNaC::numeric& power = 1);
    static Dimension mass() { return base(0); }
    static Dimension length() { return base(1); }
    static Dimension time() { return base(2); }
    /// kg m² s⁻², the unit of every term of K and U.
    static Dimension energy() { return mass() * length().pow(2) / time().pow(2); }

    Dimension operator*(const Dimension& o) const;
    Dimension operator/(const Dimension& o) const;
    Dimension pow(const GiNaC::numeric& p) const;
    bool operator==(const Dimension& o) const;
    bool operator!=(const Dimension& o) const { return !(*this == o); }
    bool dimensionless() const { return *this == Dimension(); }
    const GiNaC::numeric& exponent(std::size_t i) const { return exponent_[i]; }

    /// In base units: "kg*m^2/s^2", "1/s", "m^(1/2)", "1" when dimensionless.
    std::string str() const;
    /// For messages: str() with a familiar name when there is one, "kg*m^2/s^2 (J, N*m)",
    /// "1 (dimensionless)".
    std::string describe() const;

private:
    std::array<GiNaC::numeric, base_count> exponent_{};
};

/// Longest unit string accepted; real ones are a few characters.
inline constexpr std::size_t max_unit_length = 64;

/// The dimension of `unit` in UDUNITS-2 syntax ("kg", "kg*m^2", "N m", "m/s^2", "rad/s", "1").
/// `what` names the field in messages ("parameter 'l1' unit"). An InputError at `pos` for an
/// unknown unit or bad syntax, and for units that are not coherent SI (a scale other than 1:
/// mm, g, arc_degree, %): derive computes in SI without conversion factors, so a value must be
/// given in the coherent unit. Offset (degC), time-stamp and logarithmic units are refused too;
/// so is a missing UDUNITS-2 database (with its path).
Dimension parse_unit(const std::string& unit, const SourcePos& pos, const std::string& what);

}  // namespace derive
