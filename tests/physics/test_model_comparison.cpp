// model_comparison as a user runs it: three models of one machine, overlaid.
#include <doctest/doctest.h>

#include "test_support.hpp"

using namespace test_support;

TEST_CASE("model_comparison writes the CSV and Figs. 16-19, and the full model follows MuJoCo") {
    std::string dir = temp_folder("comparison");
    auto r = run(std::string(MODEL_COMPARISON) + " --t-end 1 --out '" + dir + "'");
    REQUIRE(r.status == 0);
    CHECK(read_file(dir + "/model_comparison.csv").rfind("t,paper_theta0,", 0) == 0);
    for (const char* f : {"fig16_theta1.png", "fig17_theta0.png", "fig18_dtheta1.png", "fig19_dtheta0.png"}) {
        INFO(f);
        CHECK(read_file(dir + "/" + f).rfind("\x89PNG", 0) == 0);
    }
    // "paper model X, full model Y": Y is at integrator-error level (test_mujoco bounds it).
    auto full = r.out.find("full model ");
    REQUIRE(full != std::string::npos);
    CHECK(std::stod(r.out.substr(full + 11)) < 1e-6);
}
