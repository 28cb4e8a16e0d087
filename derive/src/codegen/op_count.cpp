// Mirrors the C++ printer's choices so that the counts describe the emitted code.
#include "codegen/op_count.hpp"

#include <sstream>

namespace derive {

using GiNaC::ex;
using GiNaC::numeric;

OpCount& OpCount::operator+=(const OpCount& o) {
    additions += o.additions;
    multiplications += o.multiplications;
    divisions += o.divisions;
    trig_calls += o.trig_calls;
    sqrt_calls += o.sqrt_calls;
    other_calls += o.other_calls;
    return *this;
}

std::string OpCount::str() const {
    std::ostringstream s;
    s << additions << " add, " << multiplications << " mul, " << divisions << " div, " << trig_calls << " sin/cos, " << sqrt_calls
      << " sqrt";
    if (other_calls) s << ", " << other_calls << " other calls";
    s << " (" << total() << " in all)";
    return s.str();
}

OpCount count_operations(const ex& e) {
    OpCount c;
    if (GiNaC::is_a<GiNaC::add>(e)) {
        c.additions += static_cast<long>(e.nops()) - 1;
        for (std::size_t i = 0; i < e.nops(); ++i) c += count_operations(e.op(i));
    } else if (GiNaC::is_a<GiNaC::mul>(e)) {
        long factors = 0, divisors = 0;
        for (std::size_t i = 0; i < e.nops(); ++i) {
            ex f = e.op(i);
            if (GiNaC::is_a<GiNaC::numeric>(f)) {
                numeric n = GiNaC::ex_to<numeric>(f);
                if (n != 1 && n != -1) ++factors;  // ±1 is a sign, folded into an add or a negation
            } else if (GiNaC::is_a<GiNaC::power>(f) && GiNaC::is_a<GiNaC::numeric>(f.op(1)) &&
                       GiNaC::ex_to<numeric>(f.op(1)).is_negative()) {
                ++divisors;
                c += count_operations(GiNaC::pow(f.op(0), -f.op(1)));
            } else {
                ++factors;
                c += count_operations(f);
            }
        }
        c.multiplications += factors > 0 ? factors - 1 : 0;
        c.multiplications += divisors > 1 ? divisors - 1 : 0;  // a/(x*y)
        c.divisions += divisors > 0 ? 1 : 0;
    } else if (GiNaC::is_a<GiNaC::power>(e)) {
        ex base = e.op(0), exponent = e.op(1);
        c += count_operations(base);
        if (exponent.is_equal(numeric(1, 2))) {
            ++c.sqrt_calls;
        } else if (GiNaC::is_a<GiNaC::numeric>(exponent) && GiNaC::ex_to<numeric>(exponent).is_integer()) {
            long n = GiNaC::ex_to<numeric>(exponent).to_long();
            if (n < 0) {
                ++c.divisions;
                n = -n;
            }
            c.multiplications += n - 1;
        } else {
            ++c.other_calls;
        }
    } else if (GiNaC::is_a<GiNaC::function>(e)) {
        std::string name = GiNaC::ex_to<GiNaC::function>(e).get_name();
        if (name == "sin" || name == "cos" || name == "tan") {
            ++c.trig_calls;
        } else {
            ++c.other_calls;
        }
        for (std::size_t i = 0; i < e.nops(); ++i) c += count_operations(e.op(i));
    }
    return c;
}

}  // namespace derive
