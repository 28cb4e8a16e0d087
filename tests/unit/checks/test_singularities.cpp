// Coordinate singularities of the mass matrix are reported, at the values
// where they are, for both formulations; models without one get no warning.
#include <doctest/doctest.h>

#include <string>
#include <vector>

#include "mechanics/mechanics.hpp"
#include "io/load_model.hpp"
#include "io/model_file.hpp"
#include "checks/singularities.hpp"
#include "test_support.hpp"

using namespace test_support;

namespace {

std::vector<std::string> found(const derive::Model& model, const derive::MassMatrixAt& M) {
    std::vector<std::string> out;
    for (const auto& s : derive::coordinate_singularities(model, M)) out.push_back(model.coordinates[s.coordinate].name + " = " + s.value);
    return out;
}

std::vector<std::string> lagrangian(const std::string& file) {
    derive::Model model = derive::load_model_file(source_path(file));
    derive::Mechanics mech = derive::derive_mechanics(model);
    return found(model, derive::symbolic_mass_matrix(model, mech.M));
}

std::vector<std::string> recursive(const std::string& file) {
    derive::Model model = derive::load_model_file(source_path(file));
    return found(model, derive::recursive_mass_matrix(model));
}

}  // namespace

TEST_CASE("the spherical pendulum's poles and the polar origin are found, and nothing else") {
    // Hand derivation: spherical M = diag(m l², m l² sin² th); polar M = diag(m, m r²).
    CHECK(lagrangian("tests/data/spherical_pendulum.toml") == std::vector<std::string>{"th = 0", "th = pi"});
    CHECK(recursive("tests/data/spherical_pendulum_tree.toml") == std::vector<std::string>{"th = 0", "th = pi"});
    CHECK(lagrangian("tests/data/polar_point_mass.toml") == std::vector<std::string>{"r = 0"});
    // x = a sqrt(2 - cos² th): M = m a² sin² th cos² th / (2 - cos² th), zero where x is extremal.
    CHECK(lagrangian("tests/data/bead_on_curve.toml") == std::vector<std::string>{"th = 0", "th = pi/2", "th = pi", "th = -pi/2"});
}

TEST_CASE("models with a regular mass matrix get no singularity warning") {
    for (const char* file : {"derive/models/furuta_paper.toml", "derive/models/furuta_full.toml", "derive/models/rotary_double_pendulum.toml",
                             "tests/data/slider_crank.toml", "tests/data/spring_pendulum.toml", "tests/data/cart_double_pendulum_tree.toml"}) {
        CAPTURE(file);
        CHECK(lagrangian(file).empty());
    }
    for (const char* file : {"derive/models/furuta_tree.toml", "tests/data/chain_spatial_6.toml", "tests/data/cart_double_pendulum_tree.toml"}) {
        CAPTURE(file);
        CHECK(recursive(file).empty());
    }
}

TEST_CASE("generate and check print the warning at the coordinate's line and still succeed") {
    std::string out = temp_folder("singularities");
    RunResult g = run(derive_binary() + " generate " + source_path("tests/data/spherical_pendulum.toml") + " -o " + out);
    CHECK(g.status == 0);
    CHECK(g.out.find("spherical_pendulum.toml:5:") != std::string::npos);
    CHECK(g.out.find("warning: the mass matrix is singular at th = 0") != std::string::npos);
    CHECK(g.out.find("at th = pi ") != std::string::npos);
    CHECK(g.out.find("ph = ") == std::string::npos);
    RunResult t = run(derive_binary() + " generate " + source_path("tests/data/spherical_pendulum_tree.toml") + " -o " + out);
    CHECK(t.status == 0);
    CHECK(t.out.find("warning: the mass matrix is singular at th = 0") != std::string::npos);
    RunResult quiet = run(derive_binary() + " generate " + source_path("derive/models/furuta_paper.toml") + " -o " + out);
    CHECK(quiet.status == 0);
    CHECK(quiet.out.find("warning") == std::string::npos);
}
