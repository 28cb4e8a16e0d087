// The command line as a user runs it: exit statuses, formats, errors on stderr.
#include <doctest/doctest.h>

#include "test_support.hpp"

using test_support::derive_binary;
using test_support::run;
using test_support::source_path;

namespace {
const std::string model = source_path("derive/models/furuta_paper.toml");
const std::string paper = source_path("derive/papers/furuta_paper_equations.toml");
}  // namespace

TEST_CASE("check exits 1 on the paper (it has mistakes) and 0 on a model against itself") {
    auto r = run(derive_binary() + " check '" + model + "' '" + paper + "'");
    CHECK(r.status == 1);
    CHECK(r.out.find("(24)  v2_pendulum     differs") != std::string::npos);
    CHECK(r.out.find("25 match, 1 equivalent, 3 differ") != std::string::npos);
}

TEST_CASE("check --json prints one JSON object") {
    auto r = run(derive_binary() + " check --json '" + model + "' '" + paper + "'");
    CHECK(r.status == 1);
    CHECK(r.out.rfind("{\"model\": \"furuta_paper\"", 0) == 0);
    CHECK(r.out.find("\"structural_checks\": [") != std::string::npos);
    CHECK(r.out.back() == '\n');
}

TEST_CASE("equations prints every quantity, in three formats, citing the paper") {
    auto text = run(derive_binary() + " equations '" + model + "' --paper '" + paper + "'");
    CHECK(text.status == 0);
    CHECK(text.out.find("M = [[") != std::string::npos);
    CHECK(text.out.find("[paper eq. 35]") != std::string::npos);
    auto latex = run(derive_binary() + " equations --format latex '" + model + "'");
    CHECK(latex.status == 0);
    CHECK(latex.out.find("\\begin{bmatrix}") != std::string::npos);
    CHECK(latex.out.find("\\sin(\\theta_{1})") != std::string::npos);
    auto md = run(derive_binary() + " equations --format markdown '" + model + "'");
    CHECK(md.status == 0);
    CHECK(md.out.find("## Equations of motion") != std::string::npos);
}

TEST_CASE("errors go to stderr with file:line:column and status 2") {
    std::string dir = test_support::temp_folder("cli");
    test_support::write_file(dir + "/typo.toml", "name = \"m\"\ncoordinates = [{ name = \"q\" }]\n[[bodies]]\nname = \"b\"\n"
                                                 "mass = \"1\"\nposition = [\"q\", \"0\", \"qq\"]\n");
    auto r = run(derive_binary() + " equations '" + dir + "/typo.toml' 2>&1 >/dev/null", "");
    CHECK(r.status == 2);
    CHECK(r.out == dir + "/typo.toml:6:24: error: unknown symbol 'qq' in expression \"qq\"\n");
    auto missing = run(derive_binary() + " check /nonexistent.toml '" + paper + "'");
    CHECK(missing.status == 2);
    CHECK(missing.out.find("/nonexistent.toml: error: cannot open file") != std::string::npos);
    auto usage = run(derive_binary() + " frobnicate");
    CHECK(usage.status == 2);
}

TEST_CASE("--help works for every subcommand") {
    for (const char* sub : {"", " equations", " check"}) {
        auto r = run(derive_binary() + sub + " --help");
        INFO(sub);
        CHECK(r.status == 0);
        CHECK(r.out.find("Usage") != std::string::npos);
    }
}
