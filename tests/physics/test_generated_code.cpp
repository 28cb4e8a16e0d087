// Generated code against GiNaC's own evaluation, and the physics it must obey.
#include <doctest/doctest.h>

#include <Eigen/Dense>

#include <cmath>
#include <random>
#include <vector>

#include "cart_double_pendulum.hpp"
#include "cart_double_pendulum_ldlt.hpp"
#include "dual.hpp"
#include "furuta_paper.hpp"
#include "furuta_paper_ldlt.hpp"
#include "furuta_paper_nocse.hpp"
#include "derive_runtime/generated_api.hpp"
#include "slider.hpp"
#include "mechanics/mechanics.hpp"
#include "io/load_model.hpp"
#include "io/model_file.hpp"
#include "test_support.hpp"

DERIVE_API(furuta_paper);
DERIVE_API(furuta_paper_nocse);
DERIVE_API(furuta_paper_ldlt);
DERIVE_API(cart_double_pendulum);
DERIVE_API(cart_double_pendulum_ldlt);
DERIVE_API(slider);

using derive::Mechanics;
using derive::Model;
using Vec = Eigen::VectorXd;
using Mat = Eigen::MatrixXd;

namespace {

constexpr int samples = 100;

/// One random evaluation point: parameters scaled from the defaults, a state and an input.
template <class Api>
struct Sample {
    typename Api::template Params<double> p;
    std::vector<double> x, u;
    const double* q() const { return x.data(); }
    const double* dq() const { return x.data() + Api::nq; }
};

template <class Api>
Sample<Api> draw(std::mt19937_64& rng) {
    // Hand-rolled mapping instead of std::uniform_real_distribution: portable sequence.
    auto uniform = [&](double lo, double hi) { return lo + (hi - lo) * static_cast<double>(rng() >> 11) * 0x1.0p-53; };
    Sample<Api> s;
    for (int i = 0; i < Api::np; ++i) *Api::parameter(s.p, i) *= uniform(0.5, 1.5);
    for (int i = 0; i < Api::nq; ++i) s.x.push_back(uniform(-M_PI, M_PI));
    for (int i = 0; i < Api::nq; ++i) s.x.push_back(uniform(-5, 5));
    for (int i = 0; i < Api::nu; ++i) s.u.push_back(uniform(-1, 1));
    if (s.u.empty()) s.u.push_back(0);
    return s;
}

/// GiNaC's evaluation of the model's symbolic quantities at a sample (17 digits).
template <class Api>
struct Reference {
    const Model& model;
    const Mechanics& mech;
    GiNaC::exmap at;

    Reference(const Model& m, const Mechanics& me, const Sample<Api>& s) : model(m), mech(me) {
        auto p = s.p;
        for (std::size_t i = 0; i < model.parameters.size(); ++i)
            at[model.parameters[i].symbol] = GiNaC::numeric(*Api::parameter(p, static_cast<int>(i)));
        for (int i = 0; i < Api::nq; ++i) {
            at[model.coordinates[i].q] = GiNaC::numeric(s.x[i]);
            at[model.coordinates[i].dq] = GiNaC::numeric(s.x[Api::nq + i]);
        }
        for (int k = 0; k < Api::nu; ++k) at[model.inputs[k].symbol] = GiNaC::numeric(s.u[k]);
    }
    double value(const GiNaC::ex& e) const {
        return GiNaC::ex_to<GiNaC::numeric>(GiNaC::evalf(e.subs(at))).to_double();
    }
    Mat matrix(const GiNaC::matrix& m) const {
        Mat r(m.rows(), m.cols());
        for (unsigned i = 0; i < m.rows(); ++i)
            for (unsigned j = 0; j < m.cols(); ++j) r(i, j) = value(m(i, j));
        return r;
    }
};

Mat column_major(const double* data, int rows, int cols) { return Eigen::Map<const Mat>(data, rows, cols); }

/// Largest entry-wise difference relative to the reference's largest entry. Relative to the
/// whole output, not entry by entry: an entry that is zero or cancels has no relative error.
double relative_error(const Mat& a, const Mat& b) {
    double scale = std::max(b.cwiseAbs().maxCoeff(), 1e-300);
    return (a - b).cwiseAbs().maxCoeff() / scale;
}

// Double precision carries ~1e-16; these functions run a few dozen operations and the paper's
// M has a condition number of a few hundred, so 1e-12 leaves a margin of ~100 over the error.
constexpr double tight = 1e-12;

template <class Api>
void check_against_ginac(const char* model_file) {
    Model model = derive::load_model_file(test_support::source_path(model_file));
    Mechanics mech = derive::derive_mechanics(model);
    std::mt19937_64 rng(42);
    const int n = Api::nq;
    for (int k = 0; k < samples; ++k) {
        Sample<Api> s = draw<Api>(rng);
        Reference<Api> ref(model, mech, s);
        INFO(std::string(Api::name), " sample ", k);
        std::vector<double> out(n * n), ddq(n), Q(n);
        Api::mass_matrix(s.p, s.q(), out.data());
        Mat M = ref.matrix(mech.M);
        CHECK(relative_error(column_major(out.data(), n, n), M) < tight);
        Api::coriolis_matrix(s.p, s.q(), s.dq(), out.data());
        CHECK(relative_error(column_major(out.data(), n, n), ref.matrix(mech.C)) < tight);
        Api::gravity(s.p, s.q(), out.data());
        CHECK(relative_error(column_major(out.data(), n, 1), ref.matrix(mech.G)) < tight);
        CHECK(std::fabs(Api::kinetic_energy(s.p, s.q(), s.dq()) - ref.value(mech.K)) <= tight * std::fabs(ref.value(mech.K)));
        double U = ref.value(mech.U);
        CHECK(std::fabs(Api::potential_energy(s.p, s.q()) - U) <= tight * std::max(std::fabs(U), 1.0));

        // Forward dynamics against a solve of GiNaC's numeric M and b.
        Vec b = ref.matrix(mech.Q) - ref.matrix(mech.h);
        Vec expected = M.ldlt().solve(b);
        Api::forward_dynamics(s.p, s.q(), s.dq(), s.u.data(), ddq.data());
        CHECK(relative_error(column_major(ddq.data(), n, 1), expected) < tight * 10);  // + one solve
        // Inverse dynamics of that acceleration gives back the generalized forces.
        Api::inverse_dynamics(s.p, s.q(), s.dq(), ddq.data(), Q.data());
        CHECK(relative_error(column_major(Q.data(), n, 1), ref.matrix(mech.Q)) < tight * 10);
    }
}

template <class Api>
void check_physics() {
    std::mt19937_64 rng(7);
    const int n = Api::nq, nx = Api::nx, nu = Api::nu;
    for (int k = 0; k < samples; ++k) {
        Sample<Api> s = draw<Api>(rng);
        INFO(std::string(Api::name), " sample ", k);
        std::vector<double> Mv(n * n), Cv(n * n), A(nx * nx), B(nx * std::max(nu, 1)), f(nx), fp(nx), fm(nx);

        // M symmetric positive definite.
        Api::mass_matrix(s.p, s.q(), Mv.data());
        Mat M = column_major(Mv.data(), n, n);
        CHECK((M - M.transpose()).cwiseAbs().maxCoeff() == 0.0);
        CHECK(M.llt().info() == Eigen::Success);

        // dM/dt = C + Cᵀ along the motion, by central differences in time.
        const double h = 1e-6;
        std::vector<double> qp(s.x.begin(), s.x.begin() + n), qm = qp;
        for (int i = 0; i < n; ++i) {
            qp[i] += h * s.x[n + i];
            qm[i] -= h * s.x[n + i];
        }
        std::vector<double> Mp(n * n), Mm(n * n);
        Api::mass_matrix(s.p, qp.data(), Mp.data());
        Api::mass_matrix(s.p, qm.data(), Mm.data());
        Mat Mdot = (column_major(Mp.data(), n, n) - column_major(Mm.data(), n, n)) / (2 * h);
        Api::coriolis_matrix(s.p, s.q(), s.dq(), Cv.data());
        Mat C = column_major(Cv.data(), n, n);
        // Central differences: truncation ~h²|M'''| ≈ 1e-12, rounding ~eps|M|/h ≈ 1e-10.
        CHECK(relative_error(C + C.transpose(), Mdot) < 1e-6);

        // rhs_jacobian against central finite differences of rhs.
        Api::rhs_jacobian(s.p, s.x.data(), s.u.data(), A.data(), B.data());
        Mat Aj = column_major(A.data(), nx, nx);
        Mat Afd(nx, nx);
        for (int j = 0; j < nx; ++j) {
            std::vector<double> xp = s.x, xm = s.x;
            double step = 1e-6 * std::max(1.0, std::fabs(s.x[j]));
            xp[j] += step;
            xm[j] -= step;
            Api::rhs(s.p, xp.data(), s.u.data(), fp.data());
            Api::rhs(s.p, xm.data(), s.u.data(), fm.data());
            for (int i = 0; i < nx; ++i) Afd(i, j) = (fp[i] - fm[i]) / (2 * step);
        }
        // Same error budget as above, amplified by M⁻¹: 1e-6 of the largest entry.
        CHECK(relative_error(Aj, Afd) < 1e-6);
        if (nu > 0) {
            Mat Bfd(nx, nu);
            for (int j = 0; j < nu; ++j) {
                std::vector<double> up = s.u, um = s.u;
                up[j] += 1e-2;
                um[j] -= 1e-2;
                Api::rhs(s.p, s.x.data(), up.data(), fp.data());
                Api::rhs(s.p, s.x.data(), um.data(), fm.data());
                for (int i = 0; i < nx; ++i) Bfd(i, j) = (fp[i] - fm[i]) / 2e-2;
            }
            // rhs is linear in u, so a large step has no truncation error; rounding is
            // eps |f| / step ≈ 1e-14 of |B| for accelerations of ~100.
            CHECK(relative_error(column_major(B.data(), nx, nu), Bfd) < 1e-10);
        }

        // ∂K/∂dq = M dq, with the dual-number scalar seeded on each velocity.
        typename Api::template Params<ad::Dual> pd;
        for (int i = 0; i < Api::np; ++i) *Api::parameter(pd, i) = ad::Dual(*Api::parameter(s.p, i));
        Vec momentum = M * Eigen::Map<const Vec>(s.dq(), n);
        for (int i = 0; i < n; ++i) {
            std::vector<ad::Dual> qd, dqd;
            for (int j = 0; j < n; ++j) {
                qd.emplace_back(s.x[j]);
                dqd.emplace_back(s.x[n + j], i == j ? 1.0 : 0.0);
            }
            double dK = Api::kinetic_energy(pd, qd.data(), dqd.data()).d;
            CHECK(std::fabs(dK - momentum[i]) <= tight * momentum.cwiseAbs().maxCoeff());
        }

        // float: the same code, single precision (eps 6e-8, times cond(M) ~ 1e3).
        typename Api::template Params<float> pf;
        for (int i = 0; i < Api::np; ++i) *Api::parameter(pf, i) = static_cast<float>(*Api::parameter(s.p, i));
        std::vector<float> xf(s.x.begin(), s.x.end()), uf(s.u.begin(), s.u.end()), ddqf(n);
        std::vector<double> ddq(n);
        Api::forward_dynamics(pf, xf.data(), xf.data() + n, uf.data(), ddqf.data());
        Api::forward_dynamics(s.p, s.q(), s.dq(), s.u.data(), ddq.data());
        Mat ddq_float = Eigen::Map<Eigen::VectorXf>(ddqf.data(), n).cast<double>();
        CHECK(relative_error(ddq_float, Eigen::Map<const Vec>(ddq.data(), n)) < 1e-3);
    }
}

template <class A, class B>
void check_same_numbers() {
    std::mt19937_64 rng(99);
    const int n = A::nq;
    for (int k = 0; k < samples; ++k) {
        Sample<A> s = draw<A>(rng);
        typename B::template Params<double> pb;
        for (int i = 0; i < A::np; ++i) *B::parameter(pb, i) = *A::parameter(s.p, i);
        std::vector<double> a(n * n), b(n * n), ja(A::nx * A::nx), jb(A::nx * A::nx), ba(A::nx * A::nu), bb(A::nx * A::nu);
        A::forward_dynamics(s.p, s.q(), s.dq(), s.u.data(), a.data());
        B::forward_dynamics(pb, s.q(), s.dq(), s.u.data(), b.data());
        // Different operation orders round differently: agreement to a few ulps of the result.
        CHECK(relative_error(column_major(a.data(), n, 1), column_major(b.data(), n, 1)) < tight);
        A::mass_matrix(s.p, s.q(), a.data());
        B::mass_matrix(pb, s.q(), b.data());
        CHECK(relative_error(column_major(a.data(), n, n), column_major(b.data(), n, n)) < tight);
        A::rhs_jacobian(s.p, s.x.data(), s.u.data(), ja.data(), ba.data());
        B::rhs_jacobian(pb, s.x.data(), s.u.data(), jb.data(), bb.data());
        CHECK(relative_error(column_major(ja.data(), A::nx, A::nx), column_major(jb.data(), A::nx, A::nx)) < tight * 10);
        // B = d(dx)/du: its lower half is M⁻¹ dQ/du, solved by each path in its own order, so
        // rounding differs as in A's solves: A's bound.
        REQUIRE(A::nu > 0);
        CHECK(relative_error(column_major(ba.data(), A::nx, A::nu), column_major(bb.data(), A::nx, A::nu)) < tight * 10);
    }
}

}  // namespace

TEST_CASE("generated furuta_paper agrees with GiNaC at 100 random states and parameter sets") {
    check_against_ginac<furuta_paper_api>("derive/models/furuta_paper.toml");
}
TEST_CASE("generated furuta_paper without CSE and with LDLT agrees with GiNaC") {
    check_against_ginac<furuta_paper_nocse_api>("derive/models/furuta_paper.toml");
    check_against_ginac<furuta_paper_ldlt_api>("derive/models/furuta_paper.toml");
}
TEST_CASE("generated three-coordinate model agrees with GiNaC (closed form and LDLT)") {
    check_against_ginac<cart_double_pendulum_api>("tests/data/cart_double_pendulum.toml");
    check_against_ginac<cart_double_pendulum_ldlt_api>("tests/data/cart_double_pendulum.toml");
}
TEST_CASE("generated one-coordinate model agrees with GiNaC") {
    check_against_ginac<slider_api>("tests/data/slider.toml");
}
TEST_CASE("physics of the generated code: SPD M, dM/dt = C + C', Jacobians, AD, float") {
    check_physics<furuta_paper_api>();
    check_physics<furuta_paper_ldlt_api>();
    check_physics<cart_double_pendulum_api>();
    check_physics<slider_api>();
}
TEST_CASE("code emitted with and without CSE gives the same numbers") {
    check_same_numbers<furuta_paper_api, furuta_paper_nocse_api>();
    check_same_numbers<furuta_paper_api, furuta_paper_ldlt_api>();
}
TEST_CASE("the parameter defaults are the model file's values (Table 2)") {
    furuta_paper::Params<double> p;
    CHECK(p.m1 == 0.2866);
    CHECK(p.L0 == 0.201);
    CHECK(p.l1 == 0.154985);
    CHECK(p.I0 == 0.0052);
    CHECK(p.I1 == 0.0023);
    CHECK(p.g == 9.81);
    CHECK(std::string(furuta_paper::parameter_names[0]) == "I0");
    CHECK(furuta_paper::parameter_names[furuta_paper::np] == nullptr);
}
