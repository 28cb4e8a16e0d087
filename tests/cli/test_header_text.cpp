// Text and names copied from a model into the generated header cannot break it: descriptions stay comments, names that C or C++ reserve are refused at their place.
#include <doctest/doctest.h>

#include "base/identifiers.hpp"
#include "test_support.hpp"
#include "io/urdf_import.hpp"

using namespace test_support;

namespace {

const char* const slider_body = R"(coordinates = [{ name = "x", unit = "m" }]
[parameters]
m = { value = 1.0, unit = "kg" }
[[bodies]]
name = "block"
mass = "m"
position = ["x", "0", "0"]
)";

}  // namespace

TEST_CASE("a description with a newline, a #error and trailing backslashes stays comment lines that compile") {
    std::string dir = temp_folder("header-text");
    // TOML escapes: \n is a newline and \\ one backslash in the decoded description.
    write_file(dir + "/slider_text.toml", std::string("name = \"slider_text\"\n") +
                                              "description = \"a slider\\n#error escaped\\\\\\nstatic_assert(false);\\\\\"\n" + slider_body);
    RunResult gen = run(derive_binary() + " generate " + dir + "/slider_text.toml -o " + dir);
    REQUIRE(gen.status == 0);
    std::string header = read_file(dir + "/slider_text.hpp");
    CHECK(header.find("// a slider\n// #error escaped\n// static_assert(false);\n") != std::string::npos);
    write_file(dir + "/use.cpp", "#include \"slider_text.hpp\"\nint main() { return slider_text::nq - 1; }\n");
    RunResult cc = run("g++ -std=c++17 -fsyntax-only -Wall -Wextra -Werror " + dir + "/use.cpp");
    INFO(cc.out);
    CHECK(cc.status == 0);
}

TEST_CASE("--namespace refuses keywords, macros and reserved names with the reason") {
    std::string dir = temp_folder("header-namespace");
    write_file(dir + "/m.toml", std::string("name = \"fine\"\n") + slider_body);
    for (const char* ns : {"int", "errno", "NAN", "a__b", "std"}) {
        RunResult r = run(derive_binary() + " generate " + dir + "/m.toml -o " + dir + "/out --namespace " + ns);
        INFO(ns, ": ", r.out);
        CHECK(r.status == 2);
        CHECK(r.out.rfind(std::string("--namespace: error: '") + ns + "' is reserved: ", 0) == 0);
    }
}

TEST_CASE("each class of reserved name has its reason, and ordinary names have none") {
    CHECK(derive::reserved_because("int").find("keyword") != std::string::npos);
    CHECK(derive::reserved_because("restrict").find("keyword") != std::string::npos);  // C only
    for (const char* macro : {"M_PI", "M_SQRT1_2", "errno", "assert", "NAN", "INFINITY", "EOF", "HUGE_VAL", "isnan",
                              "FP_NAN", "EDOM", "NULL", "linux", "unix", "stdin"})
        CHECK_MESSAGE(derive::reserved_because(macro).find("macro") != std::string::npos, macro);
    CHECK(derive::reserved_because("x__y").find("__") != std::string::npos);
    for (const char* own : {"T", "Params", "std", "sin", "Pi"}) CHECK_MESSAGE(!derive::reserved_because(own).empty(), own);
    // A moment of inertia I, Young's modulus E, and the header's own array names stay legal
    // (tests/data/header_words.toml compiles under the strict warnings).
    for (const char* fine : {"I", "E", "EI", "M", "p", "q", "x", "nq", "theta0", "m_0_0"})
        CHECK_MESSAGE(derive::reserved_because(fine).empty(), fine);
}

TEST_CASE("URDF names that C or C++ reserve are renamed, not refused") {
    CHECK(derive::urdf_identifier("errno", "j") == "errno_");
    CHECK(derive::urdf_identifier("int", "j") == "int_");
    CHECK(derive::urdf_identifier("arm__joint", "j") == "arm_joint");
    CHECK(derive::urdf_identifier("M_PI", "j") == "M_PI_");
}
