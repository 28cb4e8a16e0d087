// The strict expression parser: values, precedence, and the position of every error.
#include <doctest/doctest.h>

#include "symbolic/expression_parser.hpp"

using namespace derive;
using GiNaC::ex;

namespace {
GiNaC::symbol a("a"), b("b");
const SymbolTable table = {{"a", a}, {"b", b}};
ex parse(const std::string& s) { return parse_expression(s, table, {"f.toml", 3, 10}); }

std::string error_of(const std::string& s) {
    try {
        parse(s);
    } catch (const InputError& e) {
        return e.what();
    }
    return "no error";
}
}  // namespace

TEST_CASE("precedence and associativity follow GiNaC's syntax") {
    CHECK((parse("a + b*a^2") - (a + b * GiNaC::pow(a, 2))).is_zero());
    CHECK((parse("-a^2") + GiNaC::pow(a, 2)).is_zero());
    CHECK((parse("a^b^2") - GiNaC::pow(a, GiNaC::pow(b, 2))).is_zero());
    CHECK((parse("a/b/2") - a / b / 2).is_zero());
    CHECK((parse("2^-1") - GiNaC::numeric(1, 2)).is_zero());
    CHECK((parse("sin(a)*cos(b) - sqrt(a)") - (GiNaC::sin(a) * GiNaC::cos(b) - GiNaC::sqrt(a))).is_zero());
    CHECK((parse("Pi*a") - GiNaC::Pi * a).is_zero());
}

TEST_CASE("decimal literals are exact rationals") {
    CHECK(parse("0.25").is_equal(GiNaC::numeric(1, 4)));
    CHECK(parse("2.5e3").is_equal(GiNaC::numeric(2500)));
    CHECK(parse("1.5E-2").is_equal(GiNaC::numeric(3, 200)));
}

TEST_CASE("errors name the line and the column of the offending token") {
    // The expression starts at column 10 of line 3; column k of the text is column 10 + k.
    CHECK(error_of("a + bb") == "f.toml:3:14: error: unknown symbol 'bb' in expression \"a + bb\"");
    CHECK(error_of("a +* b").find("f.toml:3:13: error: unexpected '*'") == 0);
    CHECK(error_of("foo(a)").find("f.toml:3:10: error: unknown function 'foo'") == 0);
    CHECK(error_of("(a + b").find("f.toml:3:10: error: unbalanced '('") == 0);
    CHECK(error_of("a + b)").find("f.toml:3:15: error: unexpected ')'") == 0);
    CHECK(error_of("1/0").find("f.toml:3:11: error: division by zero") == 0);
    CHECK(error_of("").find("error: empty expression") != std::string::npos);
    CHECK(error_of("a $ b").find("f.toml:3:12: error: unexpected '$'") == 0);
    CHECK(error_of("sin(a, b)").find("takes one argument") != std::string::npos);
    CHECK(error_of("1.2.3").find("malformed number") != std::string::npos);
}

TEST_CASE("nesting is limited before the stack is at risk") {
    std::string deep(100000, '(');
    deep += "a" + std::string(100000, ')');
    CHECK(error_of(deep).find("nested deeper than") != std::string::npos);
    std::string ok(50, '(');
    ok += "a" + std::string(50, ')');
    CHECK(parse(ok).is_equal(a));
    CHECK(error_of(std::string(100000, '-') + "a").find("nested deeper than") != std::string::npos);
}
