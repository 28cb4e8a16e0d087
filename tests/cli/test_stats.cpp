// `derive generate --stats` pinned whole: every operation count of a Lagrangian model and of a URDF robot.
#include <doctest/doctest.h>

#include <cstdlib>
#include <string>

#include "test_support.hpp"

using namespace test_support;

namespace {

// The structural checks' residuals ("largest relative error 1.37302e-16") are rounding errors
// of programs whose operand order follows GiNaC's hash order, which changes from process to
// process (ASLR): they differ in their digits from run to run, in the old code too. Exactly
// those numbers are masked; every other character of the output, the check names and their
// verdicts included, is compared.
std::string without_residuals(const std::string& out) {
    const std::string marker = "largest relative error ";
    std::string s = out;
    for (std::size_t at = s.find(marker); at != std::string::npos; at = s.find(marker, at)) {
        at += marker.size();
        std::size_t end = s.find_first_of(" \n", at);
        s.replace(at, end - at, "(residual)");
    }
    return s;
}

// The golden file's text and the fresh output; on a difference, the failure shows `diff -u`
// and how to accept the change.
void check_stats(const std::string& model, const std::string& golden) {
    const std::string out = temp_folder("stats");
    // stdout only: the table; warnings go to stderr and name the model's absolute path.
    auto r = run(derive_binary() + " generate '" + source_path(model) + "' -o '" + out + "' --stats", " 2>/dev/null");
    REQUIRE(r.status == 0);
    const std::string fresh = without_residuals(r.out), golden_path = source_path(golden);
    if (std::getenv("DERIVE_UPDATE_GOLDEN")) write_file(golden_path, fresh);
    const std::string expected = read_file(golden_path);
    if (fresh != expected) {
        write_file(out + "/fresh.stats", fresh);
        std::string diff = run("diff -u '" + golden_path + "' '" + out + "/fresh.stats'").out;
        FAIL_CHECK("derive generate " << model << " --stats differs from " << golden << ":\n"
                                      << diff << "If the change is intended (and each new count is the emitted code's), "
                                      << "regenerate with DERIVE_UPDATE_GOLDEN=1 ctest -R 'stats' and commit " << golden);
    }
    run("rm -rf '" + out + "'");
}

}  // namespace

TEST_CASE("--stats of the paper's model: every operation count before and after optimization") {
    check_stats("derive/models/furuta_paper.toml", "tests/data/stats/furuta_paper.stats");
}

TEST_CASE("--stats of a URDF robot: the recursive formulation's counts and its checks") {
    check_stats("tests/data/urdf/features.urdf", "tests/data/stats/features.stats");
}
