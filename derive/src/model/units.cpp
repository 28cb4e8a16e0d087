// Unit strings → dimensions: UDUNITS-2 parses, a visitor reads the result as base-unit powers.
#include "model/units.hpp"

#include <udunits2.h>

#include <cmath>
#include <cstdio>
#include <mutex>
#include <sstream>
#include <vector>

namespace derive {

const std::array<const char*, Dimension::base_count>& Dimension::base_symbols() {
    static const std::array<const char*, base_count> symbols = {"kg", "m", "s", "A", "K", "mol", "cd"};
    return symbols;
}

Dimension Dimension::base(std::size_t i, const GiNaC::numeric& power) {
    Dimension d;
    d.exponent_.at(i) = power;
    return d;
}

Dimension Dimension::operator*(const Dimension& o) const {
    Dimension d;
    for (std::size_t i = 0; i < base_count; ++i) d.exponent_[i] = exponent_[i] + o.exponent_[i];
    return d;
}

Dimension Dimension::operator/(const Dimension& o) const {
    Dimension d;
    for (std::size_t i = 0; i < base_count; ++i) d.exponent_[i] = exponent_[i] - o.exponent_[i];
    return d;
}

Dimension Dimension::pow(const GiNaC::numeric& p) const {
    Dimension d;
    for (std::size_t i = 0; i < base_count; ++i) d.exponent_[i] = exponent_[i] * p;
    return d;
}

bool Dimension::operator==(const Dimension& o) const {
    for (std::size_t i = 0; i < base_count; ++i)
        if (exponent_[i] != o.exponent_[i]) return false;
    return true;
}

std::string Dimension::str() const {
    auto factor = [](const char* symbol, const GiNaC::numeric& p) {
        std::ostringstream s;
        s << symbol;
        if (p != 1) {
            if (p.is_integer()) s << "^" << p;
            else s << "^(" << p << ")";
        }
        return s.str();
    };
    std::string num, den;
    int den_count = 0;
    for (std::size_t i = 0; i < base_count; ++i) {
        const GiNaC::numeric& p = exponent_[i];
        if (p.is_positive()) num += (num.empty() ? "" : "*") + factor(base_symbols()[i], p);
        if (p.is_negative()) {
            den += (den.empty() ? "" : "*") + factor(base_symbols()[i], -p);
            ++den_count;
        }
    }
    if (num.empty()) num = "1";
    if (den.empty()) return num;
    return num + "/" + (den_count > 1 ? "(" + den + ")" : den);
}

std::string Dimension::describe() const {
    if (dimensionless()) return "1 (dimensionless)";
    const Dimension force = mass() * length() / time().pow(2);
    if (*this == energy()) return str() + " (J, N*m)";
    if (*this == force) return str() + " (N)";
    if (*this == energy() / time()) return str() + " (W)";
    return str();
}

namespace {

/// The unit database, read once on first use and freed at exit: LeakSanitizer finds nothing
/// (valgrind calls 2 kB of UDUNITS' prefix tables "possibly lost" after ut_free_system).
/// UDUNITS-2's parser keeps global state, so every use holds `mutex`.
class UnitSystem {
public:
    static UnitSystem& get() {
        static UnitSystem system;
        return system;
    }
    ~UnitSystem() {
        for (ut_unit* u : base_) ut_free(u);
        ut_free(radian_);
        ut_free_system(system_);
    }
    UnitSystem(const UnitSystem&) = delete;
    UnitSystem& operator=(const UnitSystem&) = delete;

    std::mutex mutex;
    ut_system* system() const { return system_; }
    const std::string& error() const { return error_; }

    /// Index of a basic unit in Dimension's order; -1 for the radian (an angle, dimensionless);
    /// -2 for a base unit derive does not know.
    int index_of(const ut_unit* u) const {
        for (std::size_t i = 0; i < base_.size(); ++i)
            if (ut_compare(u, base_[i]) == 0) return static_cast<int>(i);
        return radian_ && ut_compare(u, radian_) == 0 ? -1 : -2;
    }

private:
    UnitSystem() {
        ut_set_error_message_handler(ut_ignore);  // errors become our own messages
        ut_status source = UT_SUCCESS;
        const char* path = ut_get_path_xml(nullptr, &source);
        system_ = ut_read_xml(nullptr);
        if (!system_) {
            error_ = std::string("cannot read the UDUNITS-2 unit database ") + (path ? path : "(no path)") +
                     (source == UT_OPEN_ENV ? " (from UDUNITS2_XML_PATH)" : "") +
                     ", which derive needs to check units: install Debian's libudunits2-data, or set UDUNITS2_XML_PATH";
            return;
        }
        static const char* names[] = {"kilogram", "meter", "second", "ampere", "kelvin", "mole", "candela"};
        for (std::size_t i = 0; i < base_.size(); ++i) {
            base_[i] = ut_get_unit_by_name(system_, names[i]);
            if (!base_[i]) error_ = std::string("the UDUNITS-2 unit database has no unit '") + names[i] + "'";
        }
        radian_ = ut_get_unit_by_name(system_, "radian");
    }

    ut_system* system_ = nullptr;
    std::array<ut_unit*, Dimension::base_count> base_{};
    ut_unit* radian_ = nullptr;
    std::string error_;
};

/// What the visitor finds: scale × product of base units, or why the unit is not one.
struct Reading {
    const UnitSystem* system = nullptr;
    double scale = 1;
    Dimension dimension;
    std::string problem;
};

ut_status add_power(Reading& r, const ut_unit* basic, int power) {
    int i = r.system->index_of(basic);
    if (i >= 0) r.dimension = r.dimension * Dimension::base(static_cast<std::size_t>(i), power);
    if (i == -2) r.problem = "is built on a base unit that derive does not know";
    return UT_SUCCESS;
}

ut_status visit_basic(const ut_unit* u, void* arg) { return add_power(*static_cast<Reading*>(arg), u, 1); }

ut_status visit_product(const ut_unit*, int count, const ut_unit* const* basics, const int* powers, void* arg) {
    for (int i = 0; i < count; ++i) add_power(*static_cast<Reading*>(arg), basics[i], powers[i]);
    return UT_SUCCESS;
}

ut_status visit_galilean(const ut_unit*, double scale, const ut_unit* underlying, double origin, void* arg);

ut_status visit_timestamp(const ut_unit*, const ut_unit*, double, void* arg) {
    static_cast<Reading*>(arg)->problem = "is a time stamp, not a unit of a physical quantity";
    return UT_SUCCESS;
}

ut_status visit_logarithmic(const ut_unit*, double, const ut_unit*, void* arg) {
    static_cast<Reading*>(arg)->problem = "is a logarithmic unit";
    return UT_SUCCESS;
}

const ut_visitor visitor = {visit_basic, visit_product, visit_galilean, visit_timestamp, visit_logarithmic};

ut_status visit_galilean(const ut_unit*, double scale, const ut_unit* underlying, double origin, void* arg) {
    Reading& r = *static_cast<Reading*>(arg);
    if (origin != 0) r.problem = "has an offset (like degC): derive needs a unit that is a multiple of SI base units";
    r.scale *= scale;
    return ut_accept_visitor(underlying, &visitor, arg);
}

std::string number(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.6g", v);
    return buf;
}

}  // namespace

Dimension parse_unit(const std::string& unit, const SourcePos& pos, const std::string& what) {
    if (unit.size() > max_unit_length)
        throw InputError(pos, what + " is longer than " + std::to_string(max_unit_length) + " characters");
    for (char c : unit)
        if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f)
            throw InputError(pos, what + " holds a control character; a unit is a short line of text such as kg*m^2");
    std::vector<char> text(unit.begin(), unit.end());
    text.push_back('\0');
    ut_trim(text.data(), UT_UTF8);
    if (text[0] == '\0') throw InputError(pos, what + " is empty: write \"1\" for a dimensionless quantity");

    UnitSystem& units = UnitSystem::get();
    std::lock_guard<std::mutex> lock(units.mutex);
    if (!units.error().empty()) throw InputError(pos, "cannot check " + what + " '" + unit + "': " + units.error());
    ut_unit* parsed = ut_parse(units.system(), text.data(), UT_UTF8);
    if (!parsed) {
        bool unknown = ut_get_status() == UT_UNKNOWN;
        throw InputError(pos, what + " '" + unit + "' is " + (unknown ? "unknown" : "not a unit UDUNITS-2 can read") +
                                  " (write e.g. kg, m, s, rad, N, N*m, J, kg*m^2, m/s^2, rad/s, or 1 for none)");
    }
    Reading r;
    r.system = &units;
    ut_status status = ut_accept_visitor(parsed, &visitor, &r);
    ut_free(parsed);
    if (status != UT_SUCCESS) r.problem = "cannot be read as SI base units";
    if (!r.problem.empty()) throw InputError(pos, what + " '" + unit + "' " + r.problem);
    // Exact 1 for units written in SI base and derived units; km/ks-style rescalings that cancel
    // come out within a few ulps.
    if (std::abs(r.scale - 1) > 1e-12)
        throw InputError(pos, what + " '" + unit + "' is " + number(r.scale) +
                                  (r.dimension.dimensionless() ? "" : " " + r.dimension.str()) +
                                  ": derive computes in coherent SI units without conversion factors, so give the value " +
                                  (r.dimension.dimensionless() ? "as a pure number (an angle in rad)" : "in " + r.dimension.str()));
    return r.dimension;
}

}  // namespace derive
