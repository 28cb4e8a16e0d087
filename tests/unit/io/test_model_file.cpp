// Model files: what a valid file yields, and that errors point at the right place.
#include <doctest/doctest.h>

#include "io/load_model.hpp"
#include "io/model_file.hpp"
#include "test_support.hpp"

using namespace derive;
using test_support::source_path;

namespace {
const char* minimal = R"(name = "m"
coordinates = [{ name = "q" }]
[parameters]
k = { value = 2.0, unit = "N/m" }
m = { value = 1.0, unit = "kg" }
[[bodies]]
name = "b"
mass = "m"
position = ["q", "0", "0"]
)";

std::string error_of(const std::string& text) {
    try {
        load_model_text(text, "bad.toml");
    } catch (const InputError& e) {
        return e.what();
    }
    return "no error";
}
}  // namespace

TEST_CASE("the paper's model file holds Table 2 and the declared structure") {
    Model m = load_model_file(source_path("derive/models/furuta_paper.toml"));
    CHECK(m.name == "furuta_paper");
    REQUIRE(m.nq() == 2);
    CHECK(m.coordinates[0].name == "theta0");
    CHECK(m.coordinates[1].name == "theta1");
    REQUIRE(m.nu() == 1);
    CHECK(m.inputs[0].name == "tau");
    CHECK(m.inputs[0].coordinate == 0);
    std::map<std::string, double> table2 = {{"m1", 0.2866}, {"L0", 0.201}, {"L1", 0.30997}, {"l1", 0.154985},
                                            {"g", 9.81},    {"I0", 0.0052}, {"I1", 0.0023}};
    REQUIRE(m.parameters.size() == table2.size());
    for (const auto& p : m.parameters) CHECK(p.value == table2.at(p.name));
    // Parameters are sorted by name whatever the file's order.
    for (std::size_t i = 1; i < m.parameters.size(); ++i) CHECK(m.parameters[i - 1].name < m.parameters[i].name);
}

TEST_CASE("a minimal model loads") {
    Model m = load_model_text(minimal, "m.toml");
    CHECK(m.nq() == 1);
    CHECK(m.bodies.size() == 1);
}

TEST_CASE("an unknown symbol is an error at its line and column") {
    std::string text = minimal;
    text.replace(text.find("\"0\", \"0\"]"), 3, "\"kk\"");
    // Line 9 is `position = ["q", "kk", "0"]`; the string "kk" opens at column 19.
    CHECK(error_of(text) == "bad.toml:9:19: error: unknown symbol 'kk' in expression \"kk\"");
}

TEST_CASE("missing fields and wrong types are named") {
    std::string no_mass_value = minimal;
    no_mass_value.replace(no_mass_value.find("value = 1.0, "), 13, "");
    CHECK(error_of(no_mass_value).find("bad.toml:5:5: error: parameter 'm' is missing 'value'") == 0);

    std::string wrong_type = minimal;
    wrong_type.replace(wrong_type.find("value = 2.0"), 11, "value = \"2\"");
    CHECK(error_of(wrong_type).find("bad.toml:4:15: error: parameter 'k' 'value' must be a number, not a string") == 0);

    std::string typo = minimal;
    typo.replace(typo.find("mass = \"m\""), 4, "mas");
    CHECK(error_of(typo).find("unknown key 'mas'") != std::string::npos);
}

TEST_CASE("the reordered paper model gives the same canonical model") {
    Model a = load_model_file(source_path("derive/models/furuta_paper.toml"));
    Model b = load_model_file(source_path("tests/data/furuta_paper_reordered.toml"));
    CHECK(a.canonical_text() == b.canonical_text());
    CHECK(content_hash(a.canonical_text()) == content_hash(b.canonical_text()));
}
