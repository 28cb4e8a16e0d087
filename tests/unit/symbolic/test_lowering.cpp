// The lowered form itself: which C operation each construct becomes, shared nodes, the functions called.
#include <doctest/doctest.h>

#include "symbolic/lowering.hpp"

using namespace derive;
using GiNaC::ex;
using GiNaC::numeric;
using Kind = CNode::Kind;

namespace {

GiNaC::symbol x("x"), y("y");

// The lowered tree as text: kind(operands), numbers by value, calls by name.
std::string shape(const CExpr& e) {
    switch (e->kind) {
        case Kind::symbol: return GiNaC::ex_to<GiNaC::symbol>(e->symbol).get_name();
        case Kind::number: return double_literal(e->value);
        case Kind::verbatim: return "verbatim(" + e->name + ")";
        default: break;
    }
    static const char* names[] = {"symbol", "number", "negate", "sum", "product", "repeated", "quotient", "call", "verbatim"};
    std::string out = e->kind == Kind::call ? e->name : names[static_cast<int>(e->kind)];
    if (e->kind == Kind::repeated) out += std::to_string(e->count);
    out += "(";
    for (std::size_t i = 0; i < e->operands.size(); ++i) out += (i ? ", " : "") + shape(e->operands[i]);
    return out + ")";
}

std::string lowered(const ex& e) { return shape(lower_to_c(e)); }

}  // namespace

TEST_CASE("each power becomes one C operation: sqrt, 1/sqrt, a repeated product, a quotient or pow") {
    CHECK(lowered(GiNaC::sqrt(x)) == "sqrt(x)");
    CHECK(lowered(GiNaC::pow(x, numeric(-1, 2))) == "quotient(1.0, sqrt(x))");
    CHECK(lowered(GiNaC::pow(x, 3)) == "repeated3(x)");
    CHECK(lowered(GiNaC::pow(x, -2)) == "quotient(1.0, repeated2(x))");
    CHECK(lowered(GiNaC::pow(x, -1)) == "quotient(1.0, x)");
    CHECK(lowered(GiNaC::pow(x, numeric(3, 2))) == "pow(x, 1.5)");
    CHECK(lowered(GiNaC::pow(x, numeric(-3, 2))) == "pow(x, negate(1.5))");
    CHECK(lowered(GiNaC::pow(x, y)) == "pow(x, y)");
}

TEST_CASE("products: one number factor, the denominators apart, the sign outside") {
    CHECK(lowered(-3 * x * y) == "negate(product(3.0, x, y))");
    CHECK(lowered(x / y) == "quotient(product(x), y)");
    CHECK(lowered(2 * x * GiNaC::pow(y, numeric(-1, 2))) == "quotient(product(2.0, x), sqrt(y))");
    CHECK(lowered(numeric(1, 4) / (x * y)) == "quotient(product(0.25), x, y)");
    CHECK(lowered(x - 2 * y) == "sum(x, negate(product(2.0, y)))");
}

TEST_CASE("equal subexpressions share one node") {
    CExpr e = lower_to_c(GiNaC::sin(x) * GiNaC::cos(x + y) + GiNaC::sin(x));
    REQUIRE(e->kind == Kind::sum);
    // sin(x) alone, and sin(x) as a factor of the product: one node.
    const CExpr& alone = e->operands[1]->kind == Kind::call ? e->operands[1] : e->operands[0];
    const CExpr& product = e->operands[1]->kind == Kind::call ? e->operands[0] : e->operands[1];
    REQUIRE(product->kind == Kind::product);
    CHECK(product->operands[1] == alone);
}

TEST_CASE("the functions a lowered expression calls, as the using-declarations need them") {
    std::set<std::string> calls;
    add_calls(lower_to_c(GiNaC::pow(x, numeric(-1, 2)) + GiNaC::pow(x, 2) + GiNaC::sin(y)), calls);
    CHECK(calls == std::set<std::string>{"sin", "sqrt"});
    calls.clear();
    add_calls(lower_to_c(GiNaC::pow(x, numeric(3, 2)) * GiNaC::abs(y) + GiNaC::pow(x, -3)), calls);
    CHECK(calls == std::set<std::string>{"abs", "pow"});
}
