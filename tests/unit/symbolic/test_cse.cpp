// Common-subexpression elimination: the numbering of temporaries, sin/cos hoisted once, and no value changed.
#include <doctest/doctest.h>

#include <cmath>
#include <random>

#include "symbolic/cse.hpp"
#include "symbolic/printer.hpp"

using namespace derive;
using GiNaC::ex;

namespace {

GiNaC::symbol q0("q0"), q1("q1"), dq0("dq0"), dq1("dq1"), a("a"), b("b"), c("c"), m("m"), l("l");

std::string listing(const CseResult& r) {
    std::string out;
    for (const auto& t : r.temporaries) out += t.name.get_name() + " = " + stable_print(t.value) + "\n";
    for (const auto& o : r.outputs) out += "out = " + stable_print(o) + "\n";
    return out;
}

// Entries shaped like a two-link mass and Coriolis matrix: sin and cos of both coordinates,
// shared parameter products, squares.
std::vector<ex> matrix_like() {
    ex s0 = GiNaC::sin(q0), c0 = GiNaC::cos(q0), s1 = GiNaC::sin(q1), c1 = GiNaC::cos(q1);
    return {a + m * l * l * GiNaC::pow(s1, 2), m * l * c1 * s1 * dq0, b * s0 * s1 - m * l * c0 * dq1,
            c * GiNaC::pow(c1, 2) / (a + b * GiNaC::pow(s1, 2)), m * l * s0 + GiNaC::sqrt(a * a + GiNaC::pow(c0, 2))};
}

// The value of `e` with the symbols at `values`, in GiNaC's floating point.
double value_of(const ex& e, const GiNaC::exmap& values) {
    ex v = GiNaC::evalf(e.subs(values));
    REQUIRE(GiNaC::is_a<GiNaC::numeric>(v));
    return GiNaC::ex_to<GiNaC::numeric>(v).to_double();
}

}  // namespace

TEST_CASE("temporaries are numbered in the stable order, sin and cos each once") {
    CseResult r = eliminate_common_subexpressions({a * GiNaC::sin(q0) + b * GiNaC::sin(q0) * GiNaC::cos(q1), c * GiNaC::cos(q1)}, "t");
    CHECK(listing(r) ==
          "t0 = sin(q0)\n"
          "t1 = cos(q1)\n"
          "out = a*t0 + b*t0*t1\n"
          "out = c*t1\n");
    // A pair of factors shared by two products becomes a temporary of its own (tp0), placed
    // before its first use.
    r = eliminate_common_subexpressions({m * l * GiNaC::sin(q0), m * l * GiNaC::cos(q0)}, "t");
    CHECK(listing(r) ==
          "tp0 = l*m\n"
          "t0 = sin(q0)\n"
          "t1 = cos(q0)\n"
          "out = t0*tp0\n"
          "out = t1*tp0\n");
    // A shared sum is a temporary, and a call on it reads the temporary.
    r = eliminate_common_subexpressions({GiNaC::pow(a + b, 2) + GiNaC::sin(a + b)}, "t");
    CHECK(listing(r) ==
          "t0 = a + b\n"
          "t1 = sin(t0)\n"
          "out = t0^2 + t1\n");
}

TEST_CASE("the numbering does not depend on the order of the operands GiNaC holds") {
    // The same outputs built in the opposite order of their symbols' creation: GiNaC's own
    // operand order differs, the temporaries do not.
    GiNaC::symbol z("z"), y("y"), x("x");
    CseResult r = eliminate_common_subexpressions({GiNaC::sin(x) * y + GiNaC::sin(x) * z + GiNaC::cos(y), GiNaC::cos(y) * x}, "t");
    CHECK(listing(r) ==
          "t0 = cos(y)\n"
          "t1 = sin(x)\n"
          "out = t0 + t1*y + t1*z\n"
          "out = t0*x\n");
}

TEST_CASE("every sin and cos of a coordinate is computed once, over all outputs together") {
    CseResult r = eliminate_common_subexpressions(matrix_like(), "t");
    std::map<std::string, int> calls;
    for (const auto& t : r.temporaries)
        if (GiNaC::is_a<GiNaC::function>(t.value)) ++calls[stable_print(t.value)];
    CHECK(calls == std::map<std::string, int>{{"cos(q0)", 1}, {"cos(q1)", 1}, {"sin(q0)", 1}, {"sin(q1)", 1}});
    // No output and no temporary calls sin or cos of a coordinate again.
    for (const auto& o : r.outputs) CHECK_FALSE(o.has(GiNaC::sin(GiNaC::wild())));
    for (const auto& t : r.temporaries)
        if (!GiNaC::is_a<GiNaC::function>(t.value)) CHECK_FALSE(t.value.has(GiNaC::cos(GiNaC::wild())));
}

TEST_CASE("CSE changes no number: outputs with and without it agree at seeded states") {
    const std::vector<ex> outputs = matrix_like();
    CseResult r = eliminate_common_subexpressions(outputs, "t");
    REQUIRE(r.outputs.size() == outputs.size());
    std::mt19937 random(20240531);
    std::uniform_real_distribution<double> value(-2.0, 2.0);
    for (int state = 0; state < 16; ++state) {
        GiNaC::exmap values;
        for (const GiNaC::symbol& s : {q0, q1, dq0, dq1, a, b, c, m, l}) values[s] = value(random);
        values[a] = 1.0 + std::fabs(value(random));  // a > 0 keeps a + b sin² q1 and sqrt's argument away from 0
        values[b] = std::fabs(value(random));
        GiNaC::exmap with_temporaries = values;
        for (const auto& t : r.temporaries) with_temporaries[t.name] = GiNaC::evalf(t.value.subs(with_temporaries));
        for (std::size_t i = 0; i < outputs.size(); ++i) {
            double direct = value_of(outputs[i], values), shared = value_of(r.outputs[i], with_temporaries);
            // Both in GiNaC's floating point (17 digits), in different operation orders: a few
            // roundings of 1e-17 apart, with no cancellation worse than 100x in these entries;
            // a wrong temporary changes a value by order 1.
            INFO("output ", i, " at state ", state);
            CHECK(std::fabs(direct - shared) <= 1e-14 * std::max(1.0, std::fabs(direct)));
        }
    }
    // And exactly: the temporaries substituted back give the outputs themselves.
    for (std::size_t i = 0; i < outputs.size(); ++i) {
        ex back = r.outputs[i];
        for (auto t = r.temporaries.rbegin(); t != r.temporaries.rend(); ++t) back = back.subs(GiNaC::exmap{{t->name, t->value}});
        CHECK((back - outputs[i]).expand().is_zero());
    }
}
