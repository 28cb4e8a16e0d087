// paper_experiment as a user runs it: outputs, options, and the documented failures.
#include <doctest/doctest.h>

#include <sys/stat.h>

#include "test_support.hpp"

using namespace test_support;

namespace {
const std::string exe = PAPER_EXPERIMENT;
bool exists(const std::string& path) {
    struct stat st;
    return ::stat(path.c_str(), &st) == 0;
}
}  // namespace

TEST_CASE("the experiment writes the CSV with the documented columns and prints statistics") {
    std::string dir = temp_folder("pe");
    auto r = run(exe + " --out '" + dir + "/run.csv'");
    REQUIRE(r.status == 0);
    CHECK(r.out.find("steps ") != std::string::npos);
    CHECK(r.out.find("rhs evaluations ") != std::string::npos);
    std::string csv = read_file(dir + "/run.csv");
    CHECK(csv.rfind("t,theta0,theta1,dtheta0,dtheta1,tau\n0,0,0,0,0,0\n", 0) == 0);
    std::size_t rows = 0;
    for (char c : csv) rows += c == '\n';
    CHECK(rows == 502);  // header + t = 0, 0.01, ..., 5
}

TEST_CASE("every solver runs the experiment, and --param changes the result without regeneration") {
    std::string dir = temp_folder("pe-solvers");
    for (const char* s : {"cvode-bdf", "cvode-adams", "arkode-trbdf2", "arkode-erk", "rk4"}) {
        auto r = run(exe + " --solver " + s + " --t-end 1 --out '" + dir + "/" + s + ".csv'");
        INFO(s, ": ", r.out);
        CHECK(r.status == 0);
    }
    auto heavy = run(exe + " --t-end 1 --param m1=0.5 --out '" + dir + "/heavy.csv'");
    CHECK(heavy.status == 0);
    CHECK(read_file(dir + "/heavy.csv") != read_file(dir + "/arkode-erk.csv"));
    auto hanging = run(exe + " --t-end 1 --initial hanging --out '" + dir + "/hanging.csv'");
    CHECK(hanging.status == 0);
    CHECK(read_file(dir + "/hanging.csv").find("\n0,0,3.1415926535897931,0,0,0\n") != std::string::npos);
}

TEST_CASE("an unknown parameter or model is an error that lists the valid ones") {
    auto r = run(exe + " --param mass=1");
    CHECK(r.status == 2);
    CHECK(r.out.find("unknown parameter 'mass' of furuta_paper; valid: I0, I1, L0, L1, g, l1, m1") != std::string::npos);
    auto m = run(exe + " --model nope");
    CHECK(m.status == 2);
    CHECK(m.out.find("built with: furuta_paper, furuta_full") != std::string::npos);
    auto bad = run(exe + " --param m1=abc");
    CHECK(bad.status == 2);
}

TEST_CASE("forced failures: step limit, NaN in the right-hand side, negative tolerance") {
    std::string dir = temp_folder("pe-fail");
    write_file(dir + "/keep.csv", "previous contents\n");

    auto steps = run(exe + " --solver cvode-bdf --max-steps 2 --out '" + dir + "/keep.csv'");
    CHECK(steps.status == 3);
    CHECK(steps.out.find("CVode failed with CV_TOO_MUCH_WORK (-1) at t = ") != std::string::npos);
    CHECK(steps.out.find("step size h = ") != std::string::npos);
    // The target is untouched; what was computed is kept, marked partial by its name.
    CHECK(read_file(dir + "/keep.csv") == "previous contents\n");
    REQUIRE(exists(dir + "/keep.partial.csv"));
    CHECK(read_file(dir + "/keep.partial.csv").rfind("t,theta0,theta1,dtheta0,dtheta1,tau\n0,0,0,0,0,0\n", 0) == 0);

    auto nan = run(exe + " --solver cvode-bdf --param g=nan --out '" + dir + "/nan.csv'");
    CHECK(nan.status == 3);
    CHECK(nan.out.find("non-finite right-hand side at t = ") != std::string::npos);
    CHECK(!exists(dir + "/nan.csv"));

    auto rk4nan = run(exe + " --solver rk4 --param g=nan");
    CHECK(rk4nan.status == 3);
    CHECK(rk4nan.out.find("rk4 stopped: non-finite right-hand side") != std::string::npos);

    // Parameters that make M singular at run time: with no pendulum mass and inertia, M[1,1] = 0.
    auto singular = run(exe + " --param m1=0 --param I1=0 --out '" + dir + "/singular.csv'");
    CHECK(singular.status == 3);
    CHECK(singular.out.find("non-finite right-hand side at t = 0") != std::string::npos);
    CHECK(!exists(dir + "/singular.csv"));

    auto tol = run(exe + " --rtol -1");
    CHECK(tol.status == 2);
    CHECK(tol.out.find("tolerances must be positive") != std::string::npos);
}

TEST_CASE("--plots writes the paper's figures as PNG files") {
    std::string dir = temp_folder("pe-plots");
    auto r = run(exe + " --plots '" + dir + "'");
    REQUIRE(r.status == 0);
    for (const char* f : {"fig07_torque.png", "fig12_theta1.png", "fig13_theta0.png", "fig14_dtheta1.png", "fig15_dtheta0.png",
                          "fig20_potential_energy.png", "fig21_phase_portrait.png", "fig21_phase_cylinder_wrapped.png",
                          "fig21_phase_cylinder_3d.png"}) {
        INFO(f);
        std::string png = read_file(dir + "/" + f);
        CHECK(png.size() > 10000);
        CHECK(png.rfind("\x89PNG", 0) == 0);
    }
}
