// Finds non-real and overflowing constants before any of them reaches printed C++.
#include "symbolic/real_constants.hpp"

#include <cfloat>
#include <cmath>
#include <sstream>

namespace derive {
namespace {

std::optional<std::string> check_number(const GiNaC::numeric& n, const GiNaC::ex& source) {
    std::ostringstream s;
    if (!n.is_real()) {
        s << "the constant " << source;
        if (!GiNaC::is_a<GiNaC::numeric>(source)) s << " = " << n;
        s << " is not real: every expression must be real-valued";
        return s.str();
    }
    // Compared exactly: converting 10^400 to a double is what must not happen.
    if (GiNaC::abs(n) > GiNaC::numeric(DBL_MAX)) {
        double exponent = std::floor(GiNaC::ex_to<GiNaC::numeric>(GiNaC::evalf(GiNaC::log(GiNaC::abs(n)) / GiNaC::log(10))).to_double());
        s << "a constant of about " << (n.is_negative() ? "-" : "") << "1e" << static_cast<long>(exponent)
          << " is beyond the range of a double (1.8e308)";
        return s.str();
    }
    return std::nullopt;
}

// Post-order: `constant` tells the caller that `e` holds no symbol, so that the largest
// symbol-free subexpression is evaluated once ((-8)^(1/3) as a whole, not its parts).
std::optional<std::string> scan(const GiNaC::ex& e, bool& constant) {
    if (GiNaC::is_a<GiNaC::numeric>(e)) {
        constant = true;
        return check_number(GiNaC::ex_to<GiNaC::numeric>(e), e);
    }
    if (GiNaC::is_a<GiNaC::symbol>(e)) {
        constant = false;
        return std::nullopt;
    }
    if (GiNaC::is_a<GiNaC::constant>(e)) {  // Pi
        constant = true;
        return std::nullopt;
    }
    constant = true;
    for (std::size_t i = 0; i < e.nops(); ++i) {
        bool c = false;
        if (auto why = scan(e.op(i), c)) return why;
        constant = constant && c;
    }
    if (!constant) return std::nullopt;
    GiNaC::ex v = GiNaC::evalf(e);
    if (GiNaC::is_a<GiNaC::numeric>(v)) return check_number(GiNaC::ex_to<GiNaC::numeric>(v), e);
    return std::nullopt;
}

}  // namespace

std::optional<std::string> unrepresentable_constant(const GiNaC::ex& e) {
    bool constant = false;
    return scan(e, constant);
}

}  // namespace derive
