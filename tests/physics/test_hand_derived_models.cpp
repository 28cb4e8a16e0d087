// The models (spring pendulum, slider-crank, polar point mass, spherical pendulum)
// against hand derivations written here, through the derivation and through the generated
// headers; and the reproducers of its bugs 1 and 2 run in separate processes.
#include <doctest/doctest.h>

#include <cmath>
#include <functional>
#include <random>
#include <vector>

#include "mechanics/mechanics.hpp"
#include "io/load_model.hpp"
#include "io/model_file.hpp"
#include "polar_point_mass.hpp"
#include "slider_crank.hpp"
#include "spherical_pendulum.hpp"
#include "spring_pendulum.hpp"
#include "test_support.hpp"

using namespace test_support;

namespace {

using Matrix = std::vector<std::vector<double>>;

/// M, C, G of a model at one state, as the hand derivation gives them.
struct Hand {
    Matrix M, C;
    std::vector<double> G;
};

/// What derive_mechanics gives at (q, dq), the parameters at their file values.
Hand derived(const derive::Model& model, const derive::Mechanics& mech, const std::vector<double>& q, const std::vector<double>& dq) {
    GiNaC::exmap at = model.parameter_values();
    for (std::size_t i = 0; i < model.nq(); ++i) {
        at[model.coordinates[i].q] = q[i];
        at[model.coordinates[i].dq] = dq[i];
    }
    auto value = [&](const GiNaC::ex& e) { return GiNaC::ex_to<GiNaC::numeric>(GiNaC::evalf(e.subs(at))).to_double(); };
    const unsigned n = static_cast<unsigned>(model.nq());
    Hand h{Matrix(n, std::vector<double>(n)), Matrix(n, std::vector<double>(n)), std::vector<double>(n)};
    for (unsigned i = 0; i < n; ++i) {
        h.G[i] = value(mech.G(i, 0));
        for (unsigned j = 0; j < n; ++j) {
            h.M[i][j] = value(mech.M(i, j));
            h.C[i][j] = value(mech.C(i, j));
        }
    }
    return h;
}

/// What the generated header's mass_matrix, coriolis_matrix and gravity give.
template <class P, class Mf, class Cf, class Gf>
Hand generated(const P& p, Mf mass_matrix, Cf coriolis_matrix, Gf gravity, const std::vector<double>& q, const std::vector<double>& dq) {
    const std::size_t n = q.size();
    std::vector<double> M(n * n), C(n * n), G(n);
    mass_matrix(p, q.data(), M.data());
    coriolis_matrix(p, q.data(), dq.data(), C.data());
    gravity(p, q.data(), G.data());
    Hand h{Matrix(n, std::vector<double>(n)), Matrix(n, std::vector<double>(n)), G};
    for (std::size_t i = 0; i < n; ++i)
        for (std::size_t j = 0; j < n; ++j) {
            h.M[i][j] = M[i + j * n];  // column-major
            h.C[i][j] = C[i + j * n];
        }
    return h;
}

// Both sides are a few dozen double operations on the same values in a different order:
// agreement to 1e-11 relative to the entry's scale (plus 1e-12 absolute for zeros) leaves
// room for that rounding and none for a wrong term.
void check_close(double a, double b, const char* what, std::size_t i, std::size_t j) {
    INFO(what, "[", i, ",", j, "]: derived/generated ", a, ", hand ", b);
    CHECK(std::fabs(a - b) <= 1e-11 * std::max(std::fabs(a), std::fabs(b)) + 1e-12);
}

void compare(const Hand& got, const Hand& hand) {
    for (std::size_t i = 0; i < hand.G.size(); ++i) {
        check_close(got.G[i], hand.G[i], "G", i, 0);
        for (std::size_t j = 0; j < hand.G.size(); ++j) {
            check_close(got.M[i][j], hand.M[i][j], "M", i, j);
            check_close(got.C[i][j], hand.C[i][j], "C", i, j);
        }
    }
}

/// Seeded states: q in [-pi, pi] (the spherical pendulum's th kept off its poles), dq in [-2, 2].
std::vector<std::pair<std::vector<double>, std::vector<double>>> states(std::size_t n, bool off_poles = false) {
    std::mt19937 rng(20261215);
    std::uniform_real_distribution<double> angle(-M_PI, M_PI), rate(-2, 2), polar(0.2, M_PI - 0.2);
    std::vector<std::pair<std::vector<double>, std::vector<double>>> out;
    for (int s = 0; s < 8; ++s) {
        std::vector<double> q(n), dq(n);
        for (std::size_t i = 0; i < n; ++i) {
            q[i] = off_poles && i == 0 ? polar(rng) : angle(rng);
            dq[i] = rate(rng);
        }
        out.emplace_back(q, dq);
    }
    return out;
}

void check_model(const std::string& file, const std::function<Hand(const std::vector<double>&, const std::vector<double>&)>& hand,
                 const std::function<Hand(const std::vector<double>&, const std::vector<double>&)>& header, bool off_poles = false) {
    derive::Model model = derive::load_model_file(source_path("tests/data/" + file));
    derive::Mechanics mech = derive::derive_mechanics(model);
    for (const auto& [q, dq] : states(model.nq(), off_poles)) {
        INFO(file, " at q[0] = ", q[0], ", dq[0] = ", dq[0]);
        Hand h = hand(q, dq);
        compare(derived(model, mech, q, dq), h);
        compare(header(q, dq), h);
    }
}

}  // namespace

TEST_CASE("spring pendulum: M, C, G against a hand derivation, derived and generated") {
    spring_pendulum::Params<double> p;
    check_model(
        "spring_pendulum.toml",
        [&](const std::vector<double>& q, const std::vector<double>&) {
            // Bob at (l sin th, -l cos th); spring from (a, 0): d^2 = l^2 + a^2 - 2 a l sin th.
            // U = -m g l cos th + k (d - L)^2 / 2, so G = m g l sin th + k (d - L) d'(th),
            // d' = -a l cos th / d; K = m l^2 dth^2 / 2: M = m l^2, C = 0.
            double s = std::sin(q[0]), c = std::cos(q[0]);
            double d = std::sqrt(p.l * p.l + p.a * p.a - 2 * p.a * p.l * s);
            double G = p.m * p.g * p.l * s + p.k * (d - p.L) * (-p.a * p.l * c / d);
            return Hand{{{p.m * p.l * p.l}}, {{0.0}}, {G}};
        },
        [&](const std::vector<double>& q, const std::vector<double>& dq) {
            return generated(p, spring_pendulum::mass_matrix<double>, spring_pendulum::coriolis_matrix<double>,
                             spring_pendulum::gravity<double>, q, dq);
        });
}

TEST_CASE("slider-crank: M, C, G against a hand derivation, derived and generated") {
    slider_crank::Params<double> p;
    check_model(
        "slider_crank.toml",
        [&](const std::vector<double>& q, const std::vector<double>& dq) {
            // x = r c + w, w = sqrt(l^2 - r^2 s^2); x' = -r s - r^2 s c / w;
            // x'' = -r c - r^2 (c^2 - s^2) / w - r^4 s^2 c^2 / w^3.
            // K = (J + m x'^2) dth^2 / 2: M = J + m x'^2, C = M'/2 dth = m x' x'' dth, G = 0.
            double s = std::sin(q[0]), c = std::cos(q[0]);
            double w = std::sqrt(p.l * p.l - p.r * p.r * s * s);
            double x1 = -p.r * s - p.r * p.r * s * c / w;
            double x2 = -p.r * c - p.r * p.r * (c * c - s * s) / w - std::pow(p.r, 4) * s * s * c * c / (w * w * w);
            return Hand{{{p.J + p.m * x1 * x1}}, {{p.m * x1 * x2 * dq[0]}}, {0.0}};
        },
        [&](const std::vector<double>& q, const std::vector<double>& dq) {
            return generated(p, slider_crank::mass_matrix<double>, slider_crank::coriolis_matrix<double>, slider_crank::gravity<double>, q,
                             dq);
        });
}

TEST_CASE("polar point mass: M, C, G against a hand derivation, derived and generated") {
    polar_point_mass::Params<double> p;
    check_model(
        "polar_point_mass.toml",
        [&](const std::vector<double>& q, const std::vector<double>& dq) {
            // K = m (dr^2 + r^2 dth^2) / 2: M = diag(m, m r^2); Christoffel C = [[0, -m r dth],
            // [m r dth, m r dr]]; no potential.
            double r = q[0];
            return Hand{{{p.m, 0.0}, {0.0, p.m * r * r}}, {{0.0, -p.m * r * dq[1]}, {p.m * r * dq[1], p.m * r * dq[0]}}, {0.0, 0.0}};
        },
        [&](const std::vector<double>& q, const std::vector<double>& dq) {
            return generated(p, polar_point_mass::mass_matrix<double>, polar_point_mass::coriolis_matrix<double>,
                             polar_point_mass::gravity<double>, q, dq);
        });
}

TEST_CASE("spherical pendulum: M, C, G against a hand derivation, derived and generated") {
    spherical_pendulum::Params<double> p;
    check_model(
        "spherical_pendulum.toml",
        [&](const std::vector<double>& q, const std::vector<double>& dq) {
            // K = m l^2 (dth^2 + sin^2 th dph^2) / 2, U = -m g l cos th: M = diag(m l^2, m l^2 s^2);
            // with b = m l^2 s c: C = [[0, -b dph], [b dph, b dth]]; G = [m g l s, 0].
            double s = std::sin(q[0]), c = std::cos(q[0]), ml2 = p.m * p.l * p.l, b = ml2 * s * c;
            return Hand{{{ml2, 0.0}, {0.0, ml2 * s * s}}, {{0.0, -b * dq[1]}, {b * dq[1], b * dq[0]}}, {p.m * p.g * p.l * s, 0.0}};
        },
        [&](const std::vector<double>& q, const std::vector<double>& dq) {
            return generated(p, spherical_pendulum::mass_matrix<double>, spherical_pendulum::coriolis_matrix<double>,
                             spherical_pendulum::gravity<double>, q, dq);
        },
        true);
}

TEST_CASE("models with a square root work in every subcommand") {
    const std::string out = temp_folder("sqrt-subcommands");
    for (const char* f : {"bead_on_curve.toml", "spring_pendulum.toml", "slider_crank.toml"}) {
        const std::string model = source_path(std::string("tests/data/") + f);
        for (const char* format : {"text", "latex", "markdown", "html"}) {
            RunResult r = run(derive_binary() + " equations '" + model + "' --format " + format + " -o '" + out + "/eq'");
            INFO(f, " --format ", format, ": ", r.out);
            CHECK(r.status == 0);
        }
        RunResult g = run(derive_binary() + " generate '" + model + "' -o '" + out + "' --stats");
        INFO(f, ": ", g.out);
        CHECK(g.status == 0);
        CHECK(run(derive_binary() + " diff '" + model + "' '" + model + "'").status == 0);  // a model against itself: no difference
    }
}

TEST_CASE("generate and equations print the same text in separate processes on models with a square root") {
    // GiNaC's term order follows hash values seeded from addresses that ASLR changes in every
    // process: 8 runs gave 8 headers for the sin bead before the fix. 4 runs are enough to see
    // it (each run had a new text) and keep the test at a few seconds.
    const std::string dir = temp_folder("sqrt-determinism");
    std::string bead = read_file(source_path("tests/data/bead_on_curve.toml"));
    bead.replace(bead.find("sqrt(2 - cos(th)^2)"), 19, "sqrt(2 - sin(th)^2)");
    write_file(dir + "/bead_sin.toml", bead);
    for (const std::string& model : {dir + "/bead_sin.toml", source_path("tests/data/bead_on_curve.toml"),
                                     source_path("tests/data/slider_crank.toml"), source_path("tests/data/spring_pendulum.toml")}) {
        std::string first_header, first_equations;
        for (int k = 0; k < 4; ++k) {
            const std::string out = dir + "/run" + std::to_string(k);
            REQUIRE(run(derive_binary() + " generate '" + model + "' -o '" + out + "'").status == 0);
            RunResult eq = run(derive_binary() + " equations '" + model + "'");
            REQUIRE(eq.status == 0);
            std::string header = read_file(out + "/bead_on_curve.hpp") + read_file(out + "/slider_crank.hpp") +
                                 read_file(out + "/spring_pendulum.hpp");
            REQUIRE(!header.empty());
            if (k == 0) {
                first_header = header;
                first_equations = eq.out;
            }
            INFO(model, ", run ", k);
            CHECK(header == first_header);
            CHECK(eq.out == first_equations);
            run("rm -rf '" + out + "'");
        }
    }
}

TEST_CASE("symbols are real: abs has no conjugate in equations or header") {
    const std::string dir = temp_folder("real-symbols");
    write_file(dir + "/abs.toml",
               "name = \"abs_spring\"\ncoordinates = [{ name = \"x\", unit = \"m\" }]\n[parameters]\nm = { value = 1.0, unit = \"kg\" }\n"
               "c = { value = 2.0, unit = \"N\" }\n[[bodies]]\nname = \"block\"\nmass = \"m\"\nposition = [\"x\", \"0\", \"0\"]\n"
               "potential = \"c*abs(x)\"\n");
    RunResult eq = run(derive_binary() + " equations '" + dir + "/abs.toml'");
    REQUIRE(eq.status == 0);
    INFO(eq.out);
    CHECK(eq.out.find("conjugate") == std::string::npos);
    CHECK(eq.out.find("G = c*x/abs(x)") != std::string::npos);  // d|x|/dx = x/|x| for real x
    REQUIRE(run(derive_binary() + " generate '" + dir + "/abs.toml' -o '" + dir + "'").status == 0);
    CHECK(read_file(dir + "/abs_spring.hpp").find("conjugate") == std::string::npos);
}
