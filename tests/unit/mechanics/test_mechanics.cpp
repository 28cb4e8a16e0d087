// The derivation against expressions derived independently by hand, and its structure.
#include <doctest/doctest.h>

#include "checks/expression_diff.hpp"
#include "mechanics/mechanics.hpp"
#include "io/load_model.hpp"
#include "io/model_file.hpp"
#include "checks/structural_checks.hpp"
#include "test_support.hpp"

using namespace derive;
using GiNaC::ex;
using GiNaC::matrix;
using test_support::source_path;

namespace {

struct PaperSymbols {
    ex th1, dth0, dth1, m1, L0, l1, I0, I1, g, tau;
    explicit PaperSymbols(const Model& m) {
        SymbolTable s = m.symbols();
        th1 = s.at("theta1"), dth0 = s.at("dtheta0"), dth1 = s.at("dtheta1");
        m1 = s.at("m1"), L0 = s.at("L0"), l1 = s.at("l1"), I0 = s.at("I0"), I1 = s.at("I1"), g = s.at("g"), tau = s.at("tau");
    }
};

void check_zero(const TrigCanonical& trig, const matrix& derived, const matrix& expected, const char* what) {
    REQUIRE(derived.rows() == expected.rows());
    REQUIRE(derived.cols() == expected.cols());
    for (unsigned i = 0; i < derived.rows(); ++i)
        for (unsigned j = 0; j < derived.cols(); ++j) {
            INFO(what, "[", i, ",", j, "] derived ", derived(i, j), " expected ", expected(i, j), " difference ",
                 trig.simplest(derived(i, j) - expected(i, j)));
            CHECK(trig.is_zero(derived(i, j) - expected(i, j)));
        }
}

}  // namespace

TEST_CASE("M, C, G of the paper's model equal a hand derivation") {
    Model model = load_model_file(source_path("derive/models/furuta_paper.toml"));
    Mechanics mech = derive_mechanics(model);
    TrigCanonical trig = trig_canonical_for(model);
    PaperSymbols p(model);
    ex s = GiNaC::sin(p.th1), c = GiNaC::cos(p.th1);
    // By hand from L = ½(I0 + m1 L0² + m1 l1² s²) θ̇0² + m1 L0 l1 c θ̇0 θ̇1 + ½(I1 + m1 l1²) θ̇1² − m1 g l1 (c − 1).
    matrix M{{p.I0 + p.m1 * p.L0 * p.L0 + p.m1 * p.l1 * p.l1 * s * s, p.m1 * p.L0 * p.l1 * c},
             {p.m1 * p.L0 * p.l1 * c, p.I1 + p.m1 * p.l1 * p.l1}};
    // Christoffel symbols of that M: only ∂/∂θ1 is nonzero.
    matrix C{{p.m1 * p.l1 * p.l1 * s * c * p.dth1, p.m1 * p.l1 * p.l1 * s * c * p.dth0 - p.m1 * p.L0 * p.l1 * s * p.dth1},
             {-p.m1 * p.l1 * p.l1 * s * c * p.dth0, 0}};
    matrix G{{0}, {-p.m1 * p.g * p.l1 * s}};
    matrix Q{{p.tau}, {0}};
    check_zero(trig, mech.M, M, "M");
    check_zero(trig, mech.C, C, "C");
    check_zero(trig, mech.G, G, "G");
    check_zero(trig, mech.Q, Q, "Q");
}

TEST_CASE("structural checks pass on the paper's model and on a three-coordinate model") {
    for (const char* file : {"derive/models/furuta_paper.toml", "tests/data/cart_double_pendulum.toml"}) {
        Model model = load_model_file(source_path(file));
        Mechanics mech = derive_mechanics(model);
        for (const CheckResult& r : structural_checks(model, mech)) {
            INFO(file, ": ", r.name, ": ", r.detail);
            CHECK(r.passed);
        }
    }
}

TEST_CASE("the cart's mass matrix has the textbook entries") {
    Model model = load_model_file(source_path("tests/data/cart_double_pendulum.toml"));
    Mechanics mech = derive_mechanics(model);
    TrigCanonical trig = trig_canonical_for(model);
    SymbolTable s = model.symbols();
    ex a = s.at("a"), b = s.at("b"), mc = s.at("mc"), m1 = s.at("m1"), m2 = s.at("m2"), l1 = s.at("l1"), l2 = s.at("l2"),
       J2 = s.at("J2");
    // Rod about its centre: J2 (the tensor form's y axis); its centre at l2/2.
    matrix M{{mc + m1 + m2, (m1 + m2) * l1 * GiNaC::cos(a), m2 * l2 / 2 * GiNaC::cos(b)},
             {(m1 + m2) * l1 * GiNaC::cos(a), (m1 + m2) * l1 * l1, m2 * l1 * l2 / 2 * GiNaC::cos(a - b)},
             {m2 * l2 / 2 * GiNaC::cos(b), m2 * l1 * l2 / 2 * GiNaC::cos(a - b), m2 * l2 * l2 / 4 + J2}};
    check_zero(trig, mech.M, M, "M");
}

TEST_CASE("the structural checks can fail") {
    Model model = load_model_file(source_path("derive/models/furuta_paper.toml"));
    Mechanics mech = derive_mechanics(model);
    // The paper's printed C of (35): same C q̇, but Ṁ − 2C is not skew-symmetric.
    PaperSymbols p(model);
    ex s = GiNaC::sin(p.th1), c = GiNaC::cos(p.th1);
    mech.C = matrix{{2 * p.l1 * p.l1 * p.m1 * s * c * p.dth1, -p.L0 * p.l1 * p.m1 * s * p.dth1},
                    {-p.l1 * p.l1 * p.m1 * s * c * p.dth0, 0}};
    bool skew_failed = false, residual_ok = false;
    for (const CheckResult& r : structural_checks(model, mech)) {
        if (r.name == "dM/dt - 2C skew-symmetric") skew_failed = !r.passed;
        if (r.name == "M ddq + C dq + G - Q = Euler-Lagrange residual") residual_ok = r.passed;
    }
    CHECK(skew_failed);
    CHECK(residual_ok);  // it is still a valid factorization of the same equations

    mech.M(1, 1) = -mech.M(1, 1);
    std::string where;
    CHECK_FALSE(mass_matrix_positive_definite(model, mech.M, where));
    CHECK(where.find("not positive definite") != std::string::npos);
}

TEST_CASE("the trigonometric canonical form identifies equal expressions") {
    GiNaC::symbol q("q"), r("r");
    TrigCanonical trig({q, r});
    CHECK(trig.is_zero(GiNaC::pow(GiNaC::sin(q), 2) + GiNaC::pow(GiNaC::cos(q), 2) - 1));
    CHECK(trig.is_zero(GiNaC::sin(2 * q) - 2 * GiNaC::sin(q) * GiNaC::cos(q)));
    CHECK(trig.is_zero(GiNaC::cos(q - r) - GiNaC::cos(q) * GiNaC::cos(r) - GiNaC::sin(q) * GiNaC::sin(r)));
    CHECK(trig.is_zero(GiNaC::pow(GiNaC::cos(q), 4) - GiNaC::pow(1 - GiNaC::pow(GiNaC::sin(q), 2), 2)));
    CHECK_FALSE(trig.is_zero(GiNaC::sin(q) - GiNaC::cos(q)));
    // The shorter normal form is printed: 1 − sin² is shown as cos².
    CHECK(trig.simplest(1 - GiNaC::pow(GiNaC::sin(q), 2)).is_equal(GiNaC::pow(GiNaC::cos(q), 2)));
}

TEST_CASE("the order of declarations does not change the derivation") {
    Model a = load_model_file(source_path("derive/models/furuta_paper.toml"));
    Model b = load_model_file(source_path("tests/data/furuta_paper_reordered.toml"));
    Mechanics ma = derive_mechanics(a), mb = derive_mechanics(b);
    // Different symbol objects: compare through the printed canonical forms.
    auto text = [](const matrix& m) { return format_matrix(m); };
    CHECK(text(ma.M) == text(mb.M));
    CHECK(text(ma.C) == text(mb.C));
    CHECK(text(ma.G) == text(mb.G));
}
