// Program::let folds constants across temporaries: a sum that cancels once a temporary is written out.
#include <doctest/doctest.h>

#include "recursive/program.hpp"

using GiNaC::ex;

TEST_CASE("c + (1 - c) is bound as 1, not as a temporary of a temporary") {
    derive::Program p;
    GiNaC::symbol q("q");
    ex c = p.let(GiNaC::cos(q));
    ex vc = p.let(1 - c);  // Rodrigues' 1 − cos q, a temporary
    const std::size_t before = p.statements().size();
    CHECK(p.let(c + vc) == 1);
    CHECK(p.statements().size() == before);  // nothing bound
    p.let(2 * c + 2 * vc + q);
    REQUIRE(p.statements().size() == before + 1);
    CHECK(p.statements().back().value == q + 2);
}

TEST_CASE("a sum that cancels nothing keeps its temporaries") {
    derive::Program p;
    GiNaC::symbol q("q"), r("r");
    ex c = p.let(GiNaC::cos(q));
    ex vc = p.let(1 - c);
    ex s = p.let(GiNaC::sin(r));
    const std::size_t before = p.statements().size();
    p.let(s + vc);  // written out, 1 − c + s has more terms: vc stays
    REQUIRE(p.statements().size() == before + 1);
    CHECK(p.statements().back().value.nops() == 2);
    CHECK(!p.statements().back().value.has(c));
}
