// Real robots from URDF against MuJoCo loading the same files: the importer's model file
// read numerically (Newton–Euler, support/urdf_reference.hpp) and, once generated, derive's code.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <random>

#include "mujoco_urdf.hpp"
#include "test_support.hpp"
#include "urdf_reference.hpp"
#include "io/model_file_writer.hpp"
#include "io/urdf_import.hpp"

namespace {

const char* kr5_path = "/usr/share/doc/dart/data/urdf/KR5/KR5 sixx R650.urdf";
const char* wam_path = "/usr/share/doc/dart/data/urdf/wam/wam.urdf";

std::vector<std::string> urdf_joints(const derive::UrdfImport& imported) {
    std::vector<std::string> joints;
    for (const auto& n : imported.names)
        if (n.kind == "joint") joints.push_back(n.from);
    return joints;
}

struct Errors {
    double M = 0, h = 0;
};

/// Largest differences between MuJoCo (loading `path`) and the model file imported from
/// `text`, read numerically, relative to the largest entry of M and of h at each state.
Errors reference_vs_mujoco(const std::string& path, const std::string& text, int states, unsigned seed) {
    derive::UrdfImport imported = derive::import_urdf_text(text, path);
    urdf_reference::Tree tree = urdf_reference::read(derive::write_model_file(imported.robot));
    validation::MujocoUrdf mj(path, urdf_joints(imported));
    const int n = mj.nv();
    REQUIRE(n == static_cast<int>(tree.coordinates.size()));
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> angle(-M_PI, M_PI), rate(-3, 3);
    Errors e;
    for (int s = 0; s < states; ++s) {
        Eigen::VectorXd q(n), dq(n);
        for (int i = 0; i < n; ++i) {
            q(i) = angle(rng);
            dq(i) = rate(rng);
        }
        Eigen::MatrixXd Mm(n, n), Mr = urdf_reference::mass_matrix(tree, q);
        Eigen::VectorXd hm(n), hr = urdf_reference::bias(tree, q, dq);
        mj.mass_matrix(q.data(), Mm.data());
        mj.bias(q.data(), dq.data(), hm.data());
        e.M = std::max(e.M, (Mm - Mr).cwiseAbs().maxCoeff() / Mr.cwiseAbs().maxCoeff());
        e.h = std::max(e.h, (hm - hr).cwiseAbs().maxCoeff() / hr.cwiseAbs().maxCoeff());
    }
    return e;
}

Errors reference_vs_mujoco(const std::string& path, int states, unsigned seed) {
    return reference_vs_mujoco(path, test_support::read_file(path), states, seed);
}

}  // namespace

// Both sides evaluate exact formulas in double over a few dozen operations per entry, so they
// agree to rounding (measured: 1e-15 to 1e-14); 1e-9 is the bar the issue sets, far above
// rounding and far below any modelling error (a misread frame or inertia shows at 1e-3 or more).
TEST_CASE("MuJoCo and the imported model file agree on the KR5's and the WAM's M and bias forces") {
    for (const char* path : {kr5_path, wam_path}) {
        Errors e = reference_vs_mujoco(path, 50, 11);
        std::printf("%s: MuJoCo vs imported model file (Newton-Euler): M %.2e, C dq + G %.2e\n", path, e.M, e.h);
        CHECK(e.M < 1e-9);
        CHECK(e.h < 1e-9);
    }
}

TEST_CASE("MuJoCo agrees on the small robots: oblique prismatic axis, rotated inertial, tilted world") {
    for (const char* name : {"features.urdf", "tilted arm.urdf"}) {
        Errors e = reference_vs_mujoco(test_support::source_path(std::string("tests/data/urdf/") + name), 30, 12);
        INFO(name, ": M ", e.M, ", h ", e.h);
        CHECK(e.M < 1e-9);
        CHECK(e.h < 1e-9);
    }
}

TEST_CASE("the big robots DART ships: DRC-Hubo (51 joints) and Atlas without its head (27 joints)") {
    for (const char* path : {"/usr/share/doc/dart/data/urdf/drchubo/drchubo.urdf", "/usr/share/doc/dart/data/sdf/atlas/atlas_v3_no_head.urdf"}) {
        Errors e = reference_vs_mujoco(path, 10, 14);
        std::printf("%s: MuJoCo vs imported model file (Newton-Euler): M %.2e, C dq + G %.2e\n", path, e.M, e.h);
        CHECK(e.M < 1e-9);
        CHECK(e.h < 1e-9);
    }
}

TEST_CASE("the comparison sees a misread inertial frame: the WAM without its <inertial><origin rpy>") {
    // The importer rotates each tensor from the inertial frame into the link frame; a model
    // that took the tensors as if in link axes is off by percents, which this check must see.
    std::string text = test_support::read_file(wam_path);
    for (const char* rpy : {"rpy=\"-1.570796 0 0\"", "rpy=\"1.570796 0 0\""})
        for (std::size_t at; (at = text.find(rpy)) != std::string::npos;) text.replace(at, std::strlen(rpy), "rpy=\"0 0 0\"");
    Errors e = reference_vs_mujoco(wam_path, text, 20, 13);
    std::printf("WAM with its inertial frames ignored vs MuJoCo: M %.2e\n", e.M);
    CHECK(e.M > 0.05);
}

TEST_CASE("any URDF against MuJoCo: DERIVE_URDF=path test_urdf_mujoco -tc='any*' --no-skip" * doctest::skip()) {
    const char* path = std::getenv("DERIVE_URDF");
    REQUIRE_MESSAGE(path, "set DERIVE_URDF to a URDF file");
    Errors e = reference_vs_mujoco(path, 50, 11);
    std::printf("%s: MuJoCo vs imported model file: M %.2e, C dq + G %.2e\n", path, e.M, e.h);
}
