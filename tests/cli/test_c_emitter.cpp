// The C99 output against the C++ header of the same model: names, sizes, default parameters and
// every function at seeded random states and parameters; and C generation is byte-reproducible.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "test_support.hpp"

// C++ headers and C headers of the models (tests/cli/tests.cmake generates both).
#include "cart_double_pendulum.h"
#include "cart_double_pendulum.hpp"
#include "cart_double_pendulum_tree.h"
#include "cart_double_pendulum_tree.hpp"
#include "chain_planar_9_driven.h"
#include "chain_planar_9_driven.hpp"
#include "chain_spatial_12.h"
#include "chain_spatial_12.hpp"
#include "damped_pendulum.h"
#include "damped_pendulum.hpp"
#include "furuta_full.h"
#include "furuta_full.hpp"
#include "furuta_paper.h"
#include "furuta_paper.hpp"
#include "furuta_rig.h"
#include "furuta_rig.hpp"
#include "furuta_tree.h"
#include "furuta_tree.hpp"
#include "rotary_double_pendulum.h"
#include "rotary_double_pendulum.hpp"
#include "slider.h"
#include "slider.hpp"
#include "tree_branched_9.h"
#include "tree_branched_9.hpp"
#include "urdf_features.h"
#include "urdf_features.hpp"

using namespace test_support;

// One model's API in both languages, as overloads on the parameter type.
#define DERIVE_MODEL_PAIR(NS, UPPER)                                                                                              \
    struct NS##_pair {                                                                                                          \
        using Cpp = NS::Params<double>;                                                                                         \
        using C = NS##_params;                                                                                                  \
        static constexpr int nq = NS::nq, nu = NS::nu, nx = NS::nx, np = NS::np;                                                \
        static constexpr int c_sizes[4] = {UPPER##_NQ, UPPER##_NU, UPPER##_NX, UPPER##_NP};                                     \
        static const char* const* cpp_names(int k) { return k == 0 ? NS::coordinate_names : k == 1 ? NS::input_names : NS::parameter_names; } \
        static const char* const* c_names(int k) {                                                                             \
            return k == 0 ? NS##_coordinate_names : k == 1 ? NS##_input_names : NS##_parameter_names;                           \
        }                                                                                                                       \
        static C c_defaults() { return NS##_default_params(); }                                                                 \
        static double* parameter(Cpp& p, int i) { return NS::parameter(p, i); }                                                 \
        static double* parameter(C& p, int i) { return NS##_parameter(&p, i); }                                                 \
        static void mass_matrix(const Cpp& p, const double* q, double* M) { NS::mass_matrix(p, q, M); }                         \
        static void mass_matrix(const C& p, const double* q, double* M) { NS##_mass_matrix(&p, q, M); }                         \
        static void coriolis_matrix(const Cpp& p, const double* q, const double* dq, double* C_) { NS::coriolis_matrix(p, q, dq, C_); } \
        static void coriolis_matrix(const C& p, const double* q, const double* dq, double* C_) { NS##_coriolis_matrix(&p, q, dq, C_); } \
        static void gravity(const Cpp& p, const double* q, double* G) { NS::gravity(p, q, G); }                                 \
        static void gravity(const C& p, const double* q, double* G) { NS##_gravity(&p, q, G); }                                 \
        static void forward_dynamics(const Cpp& p, const double* q, const double* dq, const double* u, double* a) {             \
            NS::forward_dynamics(p, q, dq, u, a);                                                                               \
        }                                                                                                                       \
        static void forward_dynamics(const C& p, const double* q, const double* dq, const double* u, double* a) {               \
            NS##_forward_dynamics(&p, q, dq, u, a);                                                                             \
        }                                                                                                                       \
        static void inverse_dynamics(const Cpp& p, const double* q, const double* dq, const double* a, double* Q) {             \
            NS::inverse_dynamics(p, q, dq, a, Q);                                                                               \
        }                                                                                                                       \
        static void inverse_dynamics(const C& p, const double* q, const double* dq, const double* a, double* Q) {               \
            NS##_inverse_dynamics(&p, q, dq, a, Q);                                                                             \
        }                                                                                                                       \
        static void dissipative_forces(const Cpp& p, const double* q, const double* dq, double* Qd) {                          \
            NS::dissipative_forces(p, q, dq, Qd);                                                                               \
        }                                                                                                                       \
        static void dissipative_forces(const C& p, const double* q, const double* dq, double* Qd) {                            \
            NS##_dissipative_forces(&p, q, dq, Qd);                                                                             \
        }                                                                                                                       \
        static double kinetic_energy(const Cpp& p, const double* q, const double* dq) { return NS::kinetic_energy(p, q, dq); } \
        static double kinetic_energy(const C& p, const double* q, const double* dq) { return NS##_kinetic_energy(&p, q, dq); } \
        static double potential_energy(const Cpp& p, const double* q) { return NS::potential_energy(p, q); }                    \
        static double potential_energy(const C& p, const double* q) { return NS##_potential_energy(&p, q); }                    \
        static void rhs(const Cpp& p, const double* x, const double* u, double* dx) { NS::rhs(p, x, u, dx); }                   \
        static void rhs(const C& p, const double* x, const double* u, double* dx) { NS##_rhs(&p, x, u, dx); }                   \
        static void rhs_jacobian(const Cpp& p, const double* x, const double* u, double* A, double* B) {                        \
            NS::rhs_jacobian(p, x, u, A, B);                                                                                    \
        }                                                                                                                       \
        static void rhs_jacobian(const C& p, const double* x, const double* u, double* A, double* B) {                          \
            NS##_rhs_jacobian(&p, x, u, A, B);                                                                                  \
        }                                                                                                                       \
    };

DERIVE_MODEL_PAIR(furuta_paper, FURUTA_PAPER)
DERIVE_MODEL_PAIR(furuta_full, FURUTA_FULL)
DERIVE_MODEL_PAIR(furuta_tree, FURUTA_TREE)
DERIVE_MODEL_PAIR(rotary_double_pendulum, ROTARY_DOUBLE_PENDULUM)
DERIVE_MODEL_PAIR(slider, SLIDER)
DERIVE_MODEL_PAIR(cart_double_pendulum, CART_DOUBLE_PENDULUM)
DERIVE_MODEL_PAIR(cart_double_pendulum_tree, CART_DOUBLE_PENDULUM_TREE)
DERIVE_MODEL_PAIR(chain_spatial_12, CHAIN_SPATIAL_12)
DERIVE_MODEL_PAIR(urdf_features, URDF_FEATURES)
DERIVE_MODEL_PAIR(tree_branched_9, TREE_BRANCHED_9)
DERIVE_MODEL_PAIR(furuta_rig, FURUTA_RIG)
DERIVE_MODEL_PAIR(damped_pendulum, DAMPED_PENDULUM)
DERIVE_MODEL_PAIR(chain_planar_9_driven, CHAIN_PLANAR_9_DRIVEN)

namespace {

// Largest difference relative to the largest entry of the C++ result (absolute when all are 0).
double relative_difference(const std::vector<double>& cpp, const std::vector<double>& c) {
    double scale = 0, diff = 0;
    for (std::size_t i = 0; i < cpp.size(); ++i) {
        scale = std::max(scale, std::fabs(cpp[i]));
        diff = std::max(diff, std::fabs(cpp[i] - c[i]));
        if (std::isnan(cpp[i]) != std::isnan(c[i])) return INFINITY;
    }
    return scale > 0 ? diff / scale : diff;
}

// The C and the C++ functions are the same statement list printed twice, so in IEEE double they
// agree to the last bit, unless a compiler contracts a*b + c into a fused multiply-add (GNU C++
// may, ISO C99 does not): that changes one rounding per contraction, by at most 1 ulp of an
// intermediate, which the solves' cancellation (cond(M) below 1e4 for these models) can amplify
// to ~1e-12 of the result at worst. Measured here (x86-64, no FMA in the baseline ISA): 0.
constexpr double tolerance = 1e-12;

template <class Pair>
void compare(const char* name) {
    INFO("model ", std::string(name));
    using Cpp = typename Pair::Cpp;
    using C = typename Pair::C;
    constexpr int nq = Pair::nq, nu = Pair::nu, nx = Pair::nx, np = Pair::np;
    CHECK(Pair::c_sizes[0] == nq);
    CHECK(Pair::c_sizes[1] == nu);
    CHECK(Pair::c_sizes[2] == nx);
    CHECK(Pair::c_sizes[3] == np);
    for (int k = 0; k < 3; ++k) {
        const char* const* a = Pair::cpp_names(k);
        const char* const* b = Pair::c_names(k);
        int i = 0;
        for (; a[i] && b[i]; ++i) CHECK(std::strcmp(a[i], b[i]) == 0);
        CHECK((a[i] == nullptr && b[i] == nullptr));  // the same length, each NULL-terminated
    }
    Cpp pp;
    C pc = Pair::c_defaults();
    for (int i = 0; i < np; ++i) CHECK(*Pair::parameter(pp, i) == *Pair::parameter(pc, i));  // the same literals: exact
    CHECK(Pair::parameter(pc, np) == nullptr);
    CHECK(Pair::parameter(pc, -1) == nullptr);

    std::mt19937 rng(20261215);
    std::uniform_real_distribution<double> angle(-M_PI, M_PI), rate(-3, 3), scale(0.9, 1.1);
    std::map<std::string, double> worst;
    auto record = [&](const char* f, const std::vector<double>& a, const std::vector<double>& b) {
        worst[f] = std::max(worst[f], relative_difference(a, b));
    };
    for (int sample = 0; sample < 20; ++sample) {
        // Parameters within ±10 % of the file's (masses and lengths stay positive), the same in both.
        for (int i = 0; i < np; ++i) *Pair::parameter(pp, i) = *Pair::parameter(pc, i) = *Pair::parameter(pp, i) * scale(rng);
        std::vector<double> x(nx), u(nu > 0 ? nu : 1), ddq(nq);
        for (int i = 0; i < nq; ++i) x[static_cast<std::size_t>(i)] = angle(rng);
        for (int i = nq; i < nx; ++i) x[static_cast<std::size_t>(i)] = rate(rng);
        for (auto& v : u) v = rate(rng);
        for (auto& v : ddq) v = rate(rng);
        const double* q = x.data();
        const double* dq = x.data() + nq;
        std::vector<double> a(nq * nq), b(nq * nq);
        Pair::mass_matrix(pp, q, a.data());
        Pair::mass_matrix(pc, q, b.data());
        record("mass_matrix", a, b);
        Pair::coriolis_matrix(pp, q, dq, a.data());
        Pair::coriolis_matrix(pc, q, dq, b.data());
        record("coriolis_matrix", a, b);
        a.assign(nq, 0), b.assign(nq, 0);
        Pair::gravity(pp, q, a.data());
        Pair::gravity(pc, q, b.data());
        record("gravity", a, b);
        Pair::forward_dynamics(pp, q, dq, u.data(), a.data());
        Pair::forward_dynamics(pc, q, dq, u.data(), b.data());
        record("forward_dynamics", a, b);
        Pair::inverse_dynamics(pp, q, dq, ddq.data(), a.data());
        Pair::inverse_dynamics(pc, q, dq, ddq.data(), b.data());
        record("inverse_dynamics", a, b);
        Pair::dissipative_forces(pp, q, dq, a.data());
        Pair::dissipative_forces(pc, q, dq, b.data());
        record("dissipative_forces", a, b);
        record("kinetic_energy", {Pair::kinetic_energy(pp, q, dq)}, {Pair::kinetic_energy(pc, q, dq)});
        record("potential_energy", {Pair::potential_energy(pp, q)}, {Pair::potential_energy(pc, q)});
        a.assign(nx, 0), b.assign(nx, 0);
        Pair::rhs(pp, x.data(), u.data(), a.data());
        Pair::rhs(pc, x.data(), u.data(), b.data());
        record("rhs", a, b);
        std::vector<double> A1(nx * nx), A2(nx * nx), B1(nx * (nu > 0 ? nu : 1)), B2(B1.size());
        Pair::rhs_jacobian(pp, x.data(), u.data(), A1.data(), B1.data());
        Pair::rhs_jacobian(pc, x.data(), u.data(), A2.data(), B2.data());
        record("rhs_jacobian A", A1, A2);
        if (nu > 0) record("rhs_jacobian B", B1, B2);
    }
    for (const auto& [f, d] : worst) {
        INFO(f, ": largest relative difference ", d);
        CHECK(d <= tolerance);
    }
    MESSAGE(std::string(name), ": largest relative difference of C against C++ over all functions ",
            std::max_element(worst.begin(), worst.end(), [](auto& l, auto& r) { return l.second < r.second; })->second);
}

}  // namespace

TEST_CASE("C99 output equals the C++ header: paper, full and tree Furuta models, rotary double pendulum") {
    compare<furuta_paper_pair>("furuta_paper");
    compare<furuta_full_pair>("furuta_full");
    compare<furuta_tree_pair>("furuta_tree");
    compare<rotary_double_pendulum_pair>("rotary_double_pendulum");
}

TEST_CASE("C99 output equals the C++ header: world form, prismatic tree, loop forms along a chain and a tree, URDF") {
    compare<slider_pair>("slider");
    compare<cart_double_pendulum_pair>("cart_double_pendulum");
    compare<cart_double_pendulum_tree_pair>("cart_double_pendulum_tree");
    compare<chain_spatial_12_pair>("chain_spatial_12");
    compare<urdf_features_pair>("urdf_features");
    compare<tree_branched_9_pair>("tree_branched_9");
}

TEST_CASE("the C loop form along a branched tree: rhs_jacobian equals central differences of rhs") {
    // Independent of the comparison with C++ (which prints the same statements): the Jacobian's
    // LtDL walks tree_parent, and a wrong walk would show here. Central differences with
    // h = 1e-6 err by O(h^2 f''') + O(eps |f| / h), about 1e-10 of the largest entry; 1e-6 bounds it.
    tree_branched_9_params p = tree_branched_9_default_params();
    std::mt19937 rng(9);
    std::uniform_real_distribution<double> angle(-M_PI, M_PI), rate(-2, 2);
    constexpr int nx = TREE_BRANCHED_9_NX, nu = TREE_BRANCHED_9_NU;
    for (int sample = 0; sample < 5; ++sample) {
        double x[nx], u[nu], A[nx * nx], B[nx * nu], up[nx], down[nx];
        for (int i = 0; i < nx; ++i) x[i] = i < nx / 2 ? angle(rng) : rate(rng);
        for (double& v : u) v = rate(rng);
        tree_branched_9_rhs_jacobian(&p, x, u, A, B);
        double worst = 0, scale = 0;
        const double h = 1e-6;
        for (int k = 0; k < nx + nu; ++k) {
            double* v = k < nx ? &x[k] : &u[k - nx];
            const double keep = *v;
            *v = keep + h;
            tree_branched_9_rhs(&p, x, u, up);
            *v = keep - h;
            tree_branched_9_rhs(&p, x, u, down);
            *v = keep;
            for (int i = 0; i < nx; ++i) {
                const double exact = k < nx ? A[i + k * nx] : B[i + (k - nx) * nx];
                scale = std::max(scale, std::fabs(exact));
                worst = std::max(worst, std::fabs(exact - (up[i] - down[i]) / (2 * h)));
            }
        }
        INFO("sample ", sample, ": largest difference ", worst, " of largest entry ", scale);
        CHECK(worst <= 1e-6 * scale);
    }
}

TEST_CASE("C99 output equals the C++ header: dissipation and input maps (furuta_rig, smoothed Coulomb friction, 9-joint loop form)") {
    compare<furuta_rig_pair>("furuta_rig");
    compare<damped_pendulum_pair>("damped_pendulum");
    compare<chain_planar_9_driven_pair>("chain_planar_9_driven");
}

TEST_CASE("derive generate --c writes identical bytes in two processes, folders and locales") {
    for (const char* model : {"derive/models/furuta_paper.toml", "derive/models/rotary_double_pendulum.toml",
                              "tests/data/chain_spatial_12.toml"}) {
        INFO(model);
        std::string a = temp_folder("c-det-a"), b = temp_folder("c-det-b");
        auto ra = run("cd '" + a + "' && TZ=UTC LC_ALL=C " + derive_binary() + " generate '" + source_path(model) + "' --c -o .");
        auto rb = run("cd / && TZ=Asia/Kolkata LC_ALL=C.UTF-8 " + derive_binary() + " generate '" + source_path(model) + "' --c -o '" + b + "'");
        REQUIRE(ra.status == 0);
        REQUIRE(rb.status == 0);
        std::string stem = std::string(model).substr(std::string(model).rfind('/') + 1);
        stem = stem.substr(0, stem.size() - 5);
        for (const char* ext : {".h", ".c"}) {
            std::string x = read_file(a + "/" + stem + ext), y = read_file(b + "/" + stem + ext);
            CHECK(!x.empty());
            CHECK(x == y);
            CHECK(x.rfind("// Generated by derive ", 0) == 0);  // the C++ header's first line
            CHECK(x.find(a) == std::string::npos);              // no absolute path
        }
        CHECK(run("ls '" + a + "'").out == stem + ".c\n" + stem + ".h\n");  // no .hpp, no temporaries
    }
}

TEST_CASE("derive generate --c changes both files or neither") {
    std::string out = temp_folder("c-atomic");
    const std::string model = source_path("derive/models/furuta_paper.toml");
    // An older header in place, and a folder where the source should go: the source cannot be
    // renamed into place, so the header must stay as it was and no temporary may remain.
    write_file(out + "/furuta_paper.h", "older\n");
    REQUIRE(run("mkdir '" + out + "/furuta_paper.c'").status == 0);
    auto r = run(derive_binary() + " generate '" + model + "' --c -o '" + out + "'");
    CHECK(r.status == 2);
    CHECK(r.out.find("furuta_paper.c") != std::string::npos);
    CHECK(read_file(out + "/furuta_paper.h") == "older\n");
    CHECK(run("ls -A '" + out + "'").out == "furuta_paper.c\nfuruta_paper.h\n");
    // Without an older header there is none afterwards either.
    REQUIRE(run("rm '" + out + "/furuta_paper.h'").status == 0);
    r = run(derive_binary() + " generate '" + model + "' --c -o '" + out + "'");
    CHECK(r.status == 2);
    CHECK(run("ls -A '" + out + "'").out == "furuta_paper.c\n");
}
