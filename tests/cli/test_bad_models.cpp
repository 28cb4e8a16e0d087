// Bad input: every bad model file gets one clear message at its file:line:column, exit
// status 2, and no output at all. The files in tests/data/bad_models state on their first
// line what derive must say; a few inputs (empty, huge, deeply nested) are made here.
#include <doctest/doctest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <vector>

#include "base/output_files.hpp"
#include "test_support.hpp"

using namespace test_support;

namespace {

/// Runs `derive generate` on `model` into a fresh folder; the folder must stay empty.
RunResult generate_into_empty(const std::string& model, const std::string& tag) {
    std::string out = temp_folder("bad-" + tag);
    RunResult r = run(derive_binary() + " generate '" + model + "' -o '" + out + "'");
    INFO("output folder of ", tag, " holds: ", files_in(out).size(), " files");
    CHECK(files_in(out).empty());
    return r;
}

void expect_error(const RunResult& r, const std::string& prefix) {
    INFO("derive said: ", r.out);
    CHECK(r.status == 2);
    CHECK(r.out.rfind(prefix, 0) == 0);
    CHECK(std::count(r.out.begin(), r.out.end(), '\n') == 1);  // one message
    CHECK(r.out.find("internal error") == std::string::npos);
}

}  // namespace

TEST_CASE("each bad model file in tests/data/bad_models gets its expected message and position") {
    const std::string dir = source_path("tests/data/bad_models");
    auto files = files_in(dir);
    CHECK(files.size() >= 40);
    for (const auto& f : files) {
        std::string path = dir + "/" + f, text = read_file(path);
        REQUIRE(text.rfind("# expect: ", 0) == 0);
        std::string expect = text.substr(10, text.find('\n') - 10);
        INFO(f, ": expected ", expect);
        expect_error(generate_into_empty(path, f), path + ":" + expect);
    }
}

TEST_CASE("check and equations reject the same files the same way") {
    const std::string dir = source_path("tests/data/bad_models");
    const std::string paper = source_path("derive/papers/furuta_paper_equations.toml");
    for (const char* f : {"unknown_symbol.toml", "toml_unclosed_string.toml", "negative_mass_parameter.toml", "binary_garbage.toml"}) {
        std::string path = dir + "/" + f, text = read_file(path);
        std::string expect = path + ":" + text.substr(10, text.find('\n') - 10);
        expect_error(run(derive_binary() + " check '" + path + "' '" + paper + "'"), expect);
        expect_error(run(derive_binary() + " equations '" + path + "'"), expect);
    }
}

TEST_CASE("inputs made here: empty, blank, missing, a folder, 50 MB, 100 000 levels deep, huge powers") {
    std::string dir = temp_folder("bad-made");
    write_file(dir + "/empty.toml", "");
    expect_error(generate_into_empty(dir + "/empty.toml", "empty"), dir + "/empty.toml:1:1: error: empty model file");
    write_file(dir + "/blank.toml", "\n   \n\t\n");
    expect_error(generate_into_empty(dir + "/blank.toml", "blank"), dir + "/blank.toml:1:1: error: empty model file");
    expect_error(generate_into_empty(dir + "/missing.toml", "missing"), dir + "/missing.toml: error: cannot open file");
    expect_error(generate_into_empty(dir, "folder"), dir + ": error: ");

    std::string big(50u << 20, ' ');
    big.replace(0, 10, "name = \"x\"");
    write_file(dir + "/big.toml", big);
    expect_error(generate_into_empty(dir + "/big.toml", "big"), dir + "/big.toml: error: file is larger than 4 MiB");

    std::string model = read_file(source_path("derive/models/furuta_paper.toml"));
    std::string deep = model;
    std::string nested = std::string(100000, '(') + "cos(theta1)" + std::string(100000, ')');
    deep.replace(deep.find("\"m1*g*l1*(cos(theta1) - 1)\""), 27, "\"" + nested + "\"");
    write_file(dir + "/deep.toml", deep);
    RunResult r = generate_into_empty(dir + "/deep.toml", "deep");
    expect_error(r, dir + "/deep.toml:");
    CHECK(r.out.find("nested deeper than 256 levels") != std::string::npos);

    std::string power = model;
    power.replace(power.find("\"m1*g*l1*(cos(theta1) - 1)\""), 27, "\"(m1 + g + l1 + cos(theta1))^40\"");
    write_file(dir + "/power.toml", power);
    RunResult p = generate_into_empty(dir + "/power.toml", "power");
    expect_error(p, dir + "/power.toml:");
    CHECK(p.out.find("would expand to more than 20000 terms") != std::string::npos);
}

TEST_CASE("nothing half-written: an injected write failure leaves existing files and no temporary") {
    std::string dir = temp_folder("atomic");
    const std::string a = dir + "/a.hpp", b = dir + "/b.hpp";
    write_file(a, "old a\n");
    write_file(b, "old b\n");
    std::string content(10000, 'x');
    for (long after : {0L, 1L, 4096L, 9999L, 10000L, 15000L}) {
        INFO("failure after ", after, " bytes");
        derive::inject_write_failure_after(after);
        CHECK_THROWS_AS(derive::write_files_atomically({{a, content}, {b, content}}), derive::OutputError);
        derive::inject_write_failure_after(-1);
        CHECK(read_file(a) == "old a\n");
        CHECK(read_file(b) == "old b\n");
        CHECK(files_in(dir) == std::vector<std::string>{"a.hpp", "b.hpp"});
    }
    derive::write_files_atomically({{a, "new a\n"}, {b, "new b\n"}});
    CHECK(read_file(a) == "new a\n");
    CHECK(read_file(b) == "new b\n");
    CHECK(files_in(dir).size() == 2);
}

TEST_CASE("nothing half-written: an output folder that cannot be written") {
    std::string dir = temp_folder("unwritable");
    // A regular file where the output folder should be: fails for root too.
    write_file(dir + "/not_a_folder", "keep\n");
    RunResult r = run(derive_binary() + " generate '" + source_path("derive/models/furuta_paper.toml") + "' -o '" + dir + "/not_a_folder'");
    CHECK(r.status == 2);
    CHECK(r.out.find("not_a_folder") != std::string::npos);
    CHECK(read_file(dir + "/not_a_folder") == "keep\n");
    // A read-only folder: permissions do not bind root, so this part runs for other users only.
    if (::geteuid() != 0) {
        std::string ro = dir + "/ro";
        ::mkdir(ro.c_str(), 0755);
        write_file(ro + "/furuta_paper.hpp", "previous\n");
        ::chmod(ro.c_str(), 0555);
        RunResult w = run(derive_binary() + " generate '" + source_path("derive/models/furuta_paper.toml") + "' -o '" + ro + "'");
        ::chmod(ro.c_str(), 0755);
        CHECK(w.status == 2);
        CHECK(read_file(ro + "/furuta_paper.hpp") == "previous\n");
        CHECK(files_in(ro).size() == 1);
    } else {
        MESSAGE("running as root: the read-only folder case is covered by the injected failures above");
    }
}
