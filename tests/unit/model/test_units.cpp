// Units and dimensions: UDUNITS-2 parsing, the propagation rules, and the checks of model files.
#include <doctest/doctest.h>


#include <algorithm>
#include <vector>

#include "model/dimensions.hpp"
#include "mechanics/mechanics.hpp"
#include "io/load_model.hpp"
#include "io/model_file.hpp"
#include "test_support.hpp"

using namespace derive;
using GiNaC::ex;
using GiNaC::symbol;
using test_support::files_in;
using test_support::source_path;

namespace {

const Dimension kg = Dimension::mass(), m = Dimension::length(), s = Dimension::time(), one;

Dimension unit(const std::string& u) { return parse_unit(u, {"u.toml", 1, 1}, "unit"); }

std::string unit_error(const std::string& u) {
    try {
        parse_unit(u, {"u.toml", 3, 7}, "parameter 'p' unit");
    } catch (const InputError& e) {
        return e.what();
    }
    return "no error";
}

std::string model_error(const std::string& text) {
    try {
        load_model_text(text, "bad.toml");
    } catch (const InputError& e) {
        return e.what();
    }
    return "no error";
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
    std::size_t at = text.find(from);
    REQUIRE(at != std::string::npos);
    return text.replace(at, from.size(), to);
}

std::vector<std::string> toml_files_in(const std::string& dir) {
    std::vector<std::string> out;
    for (const std::string& name : files_in(source_path(dir), ".toml")) out.push_back(dir + "/" + name);
    return out;
}

}  // namespace

TEST_CASE("UDUNITS-2 reads units as powers of the SI base units, angles dimensionless") {
    // Expected exponents written out by hand from the SI definitions.
    CHECK(unit("kg") == kg);
    CHECK(unit("kg*m^2") == kg * m * m);
    CHECK(unit("kg m2") == kg * m * m);
    CHECK(unit("kg·m²") == kg * m * m);  // UTF-8
    CHECK(unit("N") == kg * m / (s * s));
    CHECK(unit("N*m") == Dimension::energy());
    CHECK(unit("J") == Dimension::energy());
    CHECK(unit("W") == Dimension::energy() / s);
    CHECK(unit("m/s^2") == m / (s * s));
    CHECK(unit("rad") == one);
    CHECK(unit("sr") == one);
    CHECK(unit("rad/s") == one / s);
    CHECK(unit("1") == one);
    CHECK(unit(" kg ") == kg);
    CHECK(unit("V") == kg * m * m / (s * s * s * Dimension::base(3)));
    CHECK(unit("km/ks") == m / s);  // scales that cancel are coherent
}

TEST_CASE("unknown, unreadable and non-coherent units are refused with their position") {
    CHECK(unit_error("kgg") ==
          "u.toml:3:7: error: parameter 'p' unit 'kgg' is unknown (write e.g. kg, m, s, rad, N, N*m, J, kg*m^2, m/s^2, rad/s, or 1 for none)");
    CHECK(unit_error("m/(s") ==
          "u.toml:3:7: error: parameter 'p' unit 'm/(s' is not a unit UDUNITS-2 can read (write e.g. kg, m, s, rad, N, N*m, J, kg*m^2, m/s^2, rad/s, or 1 for none)");
    CHECK(unit_error("mm") ==
          "u.toml:3:7: error: parameter 'p' unit 'mm' is 0.001 m: derive computes in coherent SI units without conversion factors, so give the value in m");
    CHECK(unit_error("g") ==
          "u.toml:3:7: error: parameter 'p' unit 'g' is 0.001 kg: derive computes in coherent SI units without conversion factors, so give the value in kg");
    CHECK(unit_error("arc_degree").find("is 0.0174533: derive computes in coherent SI units") != std::string::npos);
    CHECK(unit_error("degC") ==
          "u.toml:3:7: error: parameter 'p' unit 'degC' has an offset (like degC): derive needs a unit that is a multiple of SI base units");
    CHECK(unit_error("s since 1970-01-01") ==
          "u.toml:3:7: error: parameter 'p' unit 's since 1970-01-01' is a time stamp, not a unit of a physical quantity");
    CHECK(unit_error("") == "u.toml:3:7: error: parameter 'p' unit is empty: write \"1\" for a dimensionless quantity");
    CHECK(unit_error("kg\n#error x").find("holds a control character") != std::string::npos);
    CHECK(unit_error(std::string("kg\0m", 4)).find("holds a control character") != std::string::npos);
    CHECK(unit_error(std::string(65, 'm')).find("is longer than 64 characters") != std::string::npos);
}

TEST_CASE("a dimension prints in base units with a familiar name") {
    CHECK(Dimension::energy().describe() == "kg*m^2/s^2 (J, N*m)");
    CHECK((kg * m / (s * s)).describe() == "kg*m/s^2 (N)");
    CHECK(one.describe() == "1 (dimensionless)");
    CHECK((one / s).str() == "1/s");
    CHECK((kg / (m * s * s)).str() == "kg/(m*s^2)");
    CHECK(m.pow(GiNaC::numeric(1, 2)).str() == "m^(1/2)");
}

TEST_CASE("dimensions propagate through sums, products, powers and functions") {
    symbol l("l"), q("q"), t("t"), x("x"), mass("mass");
    DimensionAnalysis a;
    a.set(l, m);
    a.set(q, one);
    a.set(t, s);
    a.set(mass, kg);  // x: no unit, unknown
    auto dim = [&](const ex& e) {
        DimensionOf d = a.of(e);
        REQUIRE(d.kind == DimensionOf::Kind::known);
        return d.dimension;
    };
    CHECK(dim(l * cos(q) + 2 * l) == m);
    CHECK(dim(mass * GiNaC::pow(l / t, 2) / 2) == Dimension::energy());
    CHECK(dim(sqrt(l)) == m.pow(GiNaC::numeric(1, 2)));  // sqrt halves
    CHECK(dim(GiNaC::pow(l, GiNaC::numeric(0.5))) == m.pow(GiNaC::numeric(1, 2)));  // x^0.5 as written
    CHECK(dim(abs(l)) == m);
    CHECK(dim(atan2(l, 2 * l)) == one);
    CHECK(dim(exp(q) + sin(l / l)) == one);
    CHECK(dim(GiNaC::pow(q, q)) == one);
    // Pure numbers adapt; a symbol without a unit makes its terms unchecked.
    CHECK(a.of(GiNaC::numeric(3) * GiNaC::Pi + sqrt(ex(2))).kind == DimensionOf::Kind::free);
    CHECK(a.of(x * l).kind == DimensionOf::Kind::unknown);
    CHECK(dim(x + l) == m);
    CHECK(dim(sin(x)) == one);
    CHECK_THROWS_WITH_AS(a.of(l + q), "the terms of l + q do not agree: l has dimension m but q has 1 (dimensionless)", DimensionError);
    CHECK_THROWS_WITH_AS(a.of(sin(l)), "the argument of sin(l) has dimension m but must be dimensionless (an angle in rad, or a ratio)",
                         DimensionError);
    CHECK_THROWS_WITH_AS(a.of(GiNaC::pow(q, l)), "the exponent of q^l has dimension m but must be dimensionless", DimensionError);
    CHECK_THROWS_AS(a.of(GiNaC::pow(l, q)), DimensionError);
    CHECK_THROWS_AS(a.of(GiNaC::pow(l, GiNaC::numeric(0.318309886))), DimensionError);  // no small rational
    CHECK_THROWS_AS(a.of(atan2(l, t)), DimensionError);
    CHECK_THROWS_WITH_AS(a.expect(l * cos(q) + cos(q), m, {"f.toml", 4, 2}, "body 'b' position[0]"),
                         "f.toml:4:2: error: body 'b' position[0]: term cos(q) has dimension 1 (dimensionless) but m was expected",
                         InputError);
    CHECK_NOTHROW(a.expect(l * cos(q) + x + 1, m, {"f.toml", 4, 2}, "position"));
}

TEST_CASE("model files: each field against the dimension of its place, before any derivation") {
    const std::string paper = test_support::read_file(source_path("derive/models/furuta_paper.toml"));
    // A missing l1 in a position (line 44 of the file, the string opens at column 3).
    CHECK(model_error(replaced(paper, "\"l1*cos(theta1)\"", "\"cos(theta1)\"")) ==
          "bad.toml:44:3: error: body 'pendulum' position[2]: term cos(theta1) has dimension 1 (dimensionless) but m was expected");
    CHECK(model_error(replaced(paper, "I0 = { value = 0.0052, unit = \"kg*m^2\"", "I0 = { value = 0.0052, unit = \"kg*m\"")) ==
          "bad.toml:34:24: error: body 'arm' rotation inertia: term I0 has dimension kg*m but kg*m^2 was expected");
    CHECK(model_error(replaced(paper, "\"l1*cos(theta1)\"", "\"l1*cos(l1)\"")) ==
          "bad.toml:44:3: error: body 'pendulum' position[2]: the argument of cos(l1) has dimension m but must be dimensionless (an angle in rad, or a ratio)");
    CHECK(model_error(replaced(paper, "rate = \"dtheta0\"", "rate = \"theta0\"")) ==
          "bad.toml:34:37: error: body 'arm' rotation rate: term theta0 has dimension 1 (dimensionless) but 1/s was expected");
    CHECK(model_error(replaced(paper, "unit = \"m/s^2\"", "unit = \"m/s\"")) ==
          "bad.toml:47:13: error: body 'pendulum' potential: term g*l1*m1*(cos(theta1) - 1) has dimension kg*m^2/s but "
          "kg*m^2/s^2 (J, N*m) was expected");
}

TEST_CASE("inputs are generalized forces, tree joints give their coordinates' units, a unit-less coordinate is unchecked") {
    const std::string paper = test_support::read_file(source_path("derive/models/furuta_paper.toml"));
    CHECK(model_error(replaced(paper, "unit = \"N*m\"", "unit = \"N\"")) ==
          "bad.toml:27:8: error: input 'tau' is a generalized force on coordinate 'theta0' (unit 'rad'), so its unit must be "
          "energy per unit of theta0, kg*m^2/s^2 (J, N*m); 'N' is kg*m/s^2 (N)");
    // Without a unit, an input takes its coordinate's: here N*m, so that it may enter a potential.
    Model no_unit = load_model_text(replaced(paper, "unit = \"N*m\"\n", ""), "m.toml");
    REQUIRE(no_unit.inputs[0].dimension);
    CHECK(*no_unit.inputs[0].dimension == Dimension::energy());

    const std::string tree = test_support::read_file(source_path("derive/models/furuta_tree.toml"));
    CHECK(model_error(replaced(tree, "{ name = \"theta1\", unit = \"rad\"", "{ name = \"theta1\", unit = \"m\"")) ==
          "bad.toml:17:29: error: coordinate 'theta1' unit 'm' is m, but body 'pendulum' moves it with a revolute joint (at "
          "bad.toml:51:9), which needs an angle (rad)");
    Model inferred = load_model_text(replaced(tree, "{ name = \"theta1\", unit = \"rad\",", "{ name = \"theta1\","), "m.toml");
    CHECK(inferred.coordinates[1].unit == "rad");
    CHECK(*inferred.coordinates[1].dimension == one);
    CHECK(model_error(replaced(tree, "origin = { xyz = [\"L0\", \"0\", \"0\"] }", "origin = { xyz = [\"L0\", \"0\", \"0\"], rpy = [\"0\", \"l1\", \"0\"] }"))
              .find("body 'pendulum' origin rpy[1]: term l1 has dimension m but 1 (dimensionless) was expected") != std::string::npos);

    // A world-form coordinate without a unit: its terms are not checked (a position "x" passes),
    // the others still are.
    const std::string slider = "name = \"s\"\ncoordinates = [{ name = \"x\" }]\n[parameters]\nm = { value = 1.0, unit = \"kg\" }\n"
                               "[[bodies]]\nname = \"b\"\nmass = \"m\"\nposition = [\"x\", \"0\", \"0\"]\n";
    Model loose = load_model_text(slider, "s.toml");
    CHECK(!loose.coordinates[0].dimension);
    CHECK(model_error(replaced(slider, "\"0\", \"0\"]", "\"m\", \"0\"]")) ==
          "bad.toml:8:18: error: body 'b' position[1]: term m has dimension kg but m was expected");
}

TEST_CASE("every model, test model and URDF robot passes, and its derived K, U, L and equations are in SI") {
    std::vector<std::string> files = toml_files_in("derive/models");
    for (const std::string& f : toml_files_in("tests/data")) files.push_back(f);
    for (const char* urdf : {"tests/data/urdf/features.urdf", "tests/data/urdf/tilted arm.urdf"}) files.push_back(urdf);
    CHECK(files.size() >= 17);
    // Past `derive equations`' 10 s budget (the recursive formulation is what serves them): loaded only.
    const std::vector<std::string> too_big = {"tests/data/urdf/features.urdf"};
    for (const std::string& f : files) {
        INFO(f);
        Model model = load_model_file(source_path(f));
        // The derivation grows as 2^joints for trees: the dimensions of the small models are
        // checked on their derived expressions, an independent path through the same units.
        if (model.nq() > (model.tree_form ? 3u : 4u) || std::count(too_big.begin(), too_big.end(), f)) continue;
        Mechanics mech = derive_mechanics(model, 2000, 20.0);
        DimensionAnalysis dims = dimension_analysis(model);
        auto check = [&](const ex& e, const std::optional<Dimension>& want, const std::string& what) {
            INFO(what, " = ", term_text(e));
            CHECK_NOTHROW(dims.expect(GiNaC::expand(e), want, {f, 0, 0}, what));
        };
        check(mech.K, Dimension::energy(), "K");
        check(mech.U, Dimension::energy(), "U");
        check(mech.L, Dimension::energy(), "L");
        for (unsigned i = 0; i < model.nq(); ++i) {
            std::optional<Dimension> Qi = generalized_force_dimension(model, i);
            check(mech.euler_lagrange(i, 0), Qi, "Euler-Lagrange row " + std::to_string(i));
            check(mech.G(i, 0), Qi, "G row " + std::to_string(i));
            check(mech.Q(i, 0), Qi, "Q row " + std::to_string(i));
            for (unsigned j = 0; j < model.nq(); ++j) {
                const auto& qi = model.coordinates[i].dimension;
                const auto& qj = model.coordinates[j].dimension;
                // M_ij q̈_j is a generalized force on q_i.
                std::optional<Dimension> Mij;
                if (qi && qj) Mij = Dimension::energy() * s * s / (*qi * *qj);
                check(mech.M(i, j), Mij, "M(" + std::to_string(i) + "," + std::to_string(j) + ")");
            }
        }
    }
}

TEST_CASE("DART's robots load with their units checked") {
    for (const char* path : {"/usr/share/doc/dart/data/urdf/KR5/KR5 sixx R650.urdf", "/usr/share/doc/dart/data/urdf/wam/wam.urdf"}) {
        if (test_support::read_file(path).empty()) {
            MESSAGE("not installed (dart-doc): ", path);
            continue;
        }
        Model model = load_model_file(path);
        for (const Coordinate& c : model.coordinates) CHECK(c.dimension);
        for (const Input& u : model.inputs) CHECK(*u.dimension == *generalized_force_dimension(model, u.coordinate));
    }
}

TEST_CASE("a missing UDUNITS-2 database is a clear error naming its path") {
    test_support::RunResult r = test_support::run("UDUNITS2_XML_PATH=/nonexistent/udunits2.xml " + test_support::derive_binary() +
                                                  " equations '" + source_path("derive/models/furuta_paper.toml") + "'");
    CHECK(r.status == 2);
    CHECK(r.out.find("error: cannot check coordinate 'theta0' unit 'rad': cannot read the UDUNITS-2 unit database "
                     "/nonexistent/udunits2.xml (from UDUNITS2_XML_PATH)") != std::string::npos);
    CHECK(std::count(r.out.begin(), r.out.end(), '\n') == 1);
}
