// Every input within the documented limits ends quickly, or within its budget with a message
// naming the expression and the limit (issue 11, items 6 and 11). The bounds are generous
// (seconds against the measured tens of milliseconds): they catch exponential behaviour, not
// slow machines.
#include <doctest/doctest.h>

#include <chrono>

#include "test_support.hpp"

using namespace test_support;

namespace {

double seconds_of(const std::string& command, RunResult& r) {
    auto t0 = std::chrono::steady_clock::now();
    r = run(command);
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

std::string one_body(const std::string& name, const std::string& mass, const std::string& x) {
    return "name = \"" + name + "\"\ncoordinates = [{ name = \"x\", unit = \"m\" }]\n[parameters]\n"
           "m = { value = 1.0, unit = \"kg\" }\nl = { value = 0.5, unit = \"m\" }\n"
           "[[bodies]]\nname = \"block\"\nmass = \"" + mass + "\"\nposition = [\"" + x + "\", \"0\", \"0\"]\n";
}

}  // namespace

TEST_CASE("printing is linear in nesting depth: a continued fraction 30 deep generates in well under the bound") {
    // m/(1+m/(1+...)): every level printed its operands twice (order key and text) with no
    // memo, 2^depth prints; depth 12 took 65 s. Memoized, depth 30 takes about 0.15 s.
    std::string mass = "m";
    for (int i = 0; i < 30; ++i) mass = "m/(1+" + mass + ")";
    std::string dir = temp_folder("limits-nest");
    write_file(dir + "/nest.toml", one_body("nest", mass, "x"));
    for (const std::string& cmd : {" generate " + dir + "/nest.toml -o " + dir, std::string(" equations ") + dir + "/nest.toml"}) {
        RunResult r;
        double s = seconds_of(derive_binary() + cmd, r);
        INFO(cmd, ": ", r.out.substr(0, 300));
        CHECK(r.status == 0);
        CHECK(s < 10);
    }
}
