// Generated code of the recursive formulation (unrolled for small trees, loop forms for large
// ones), against exact derivatives (dual numbers through the generated code itself) and
// against the identities every mechanical system obeys; and a 12-joint spatial chain against
// MuJoCo, built from the same bodies, hinges and inertias.
#include <doctest/doctest.h>

#include <mujoco/mujoco.h>
#include <unistd.h>

#include <Eigen/Dense>
#include <Eigen/Geometry>

#include <cmath>
#include <cstdio>
#include <random>
#include <sstream>

#include "cart_double_pendulum_tree.hpp"
#include "chain_planar_6.hpp"
#include "chain_spatial_12.hpp"
#include "dual.hpp"

namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

template <class T>
T to(double v) {
    return T(v);
}

/// Checks one generated namespace (passed as a struct of its functions) at seeded states.
#define DERIVE_CHECK_MODEL(ns)                                                                                          \
    [] {                                                                                                                \
        constexpr int n = ns::nq, nx = ns::nx, nu = ns::nu;                                                             \
        std::mt19937_64 rng(77);                                                                                        \
        std::uniform_real_distribution<double> uniform(-2, 2);                                                          \
        ns::Params<double> p;                                                                                           \
        ns::Params<ad::Dual> pd;                                                                                        \
        double worst_jacobian = 0, worst_identity = 0;                                                                  \
        for (int sample = 0; sample < 20; ++sample) {                                                                   \
            double x[nx], u[nu + 1], A[nx * nx], B[nx * (nu + 1)];                                                      \
            for (double& v : x) v = uniform(rng);                                                                       \
            for (double& v : u) v = uniform(rng);                                                                       \
            ns::rhs_jacobian(p, x, u, A, B);                                                                            \
            /* Column k of A, exactly: rhs on dual numbers seeded with e_k. */                                          \
            for (int k = 0; k < nx; ++k) {                                                                              \
                ad::Dual xd[nx], ud[nu + 1], dx[nx];                                                                    \
                for (int i = 0; i < nx; ++i) xd[i] = ad::Dual(x[i], i == k ? 1 : 0);                                    \
                for (int i = 0; i < nu; ++i) ud[i] = ad::Dual(u[i]);                                                    \
                ns::rhs(pd, xd, ud, dx);                                                                                \
                for (int i = 0; i < nx; ++i)                                                                            \
                    worst_jacobian = std::max(worst_jacobian, std::fabs(A[i + k * nx] - dx[i].d) / (1 + std::fabs(dx[i].d))); \
            }                                                                                                           \
            for (int j = 0; j < nu; ++j) {                                                                              \
                ad::Dual xd[nx], ud[nu + 1], dx[nx];                                                                    \
                for (int i = 0; i < nx; ++i) xd[i] = ad::Dual(x[i]);                                                    \
                for (int i = 0; i < nu; ++i) ud[i] = ad::Dual(u[i], i == j ? 1 : 0);                                    \
                ns::rhs(pd, xd, ud, dx);                                                                                \
                for (int i = 0; i < nx; ++i)                                                                            \
                    worst_jacobian = std::max(worst_jacobian, std::fabs(B[i + j * nx] - dx[i].d) / (1 + std::fabs(dx[i].d))); \
            }                                                                                                           \
            const double* q = x;                                                                                        \
            const double* dq = x + n;                                                                                   \
            double M[n * n], C[n * n], G[n], ddq[n], Q[n], h[n], zero[n] = {};                                          \
            ns::mass_matrix(p, q, M);                                                                                   \
            ns::coriolis_matrix(p, q, dq, C);                                                                           \
            ns::gravity(p, q, G);                                                                                       \
            ns::forward_dynamics(p, q, dq, u, ddq);                                                                     \
            ns::inverse_dynamics(p, q, dq, ddq, Q);                                                                     \
            ns::inverse_dynamics(p, q, dq, zero, h);                                                                    \
            /* dM/dt along dq and dU/dq, exactly by dual numbers. */                                                    \
            ad::Dual qd[n], Md[n * n];                                                                                  \
            for (int i = 0; i < n; ++i) qd[i] = ad::Dual(q[i], dq[i]);                                                  \
            ns::mass_matrix(pd, qd, Md);                                                                                \
            Eigen::Map<MatrixXd> Mm(M, n, n), Cm(C, n, n);                                                              \
            MatrixXd Mdot(n, n);                                                                                        \
            for (int i = 0; i < n * n; ++i) Mdot.data()[i] = Md[i].d;                                                   \
            MatrixXd N = Mdot - 2 * Cm;                                                                                 \
            double scale = 1 + Mm.cwiseAbs().maxCoeff() + Cm.cwiseAbs().maxCoeff();                                     \
            worst_identity = std::max(worst_identity, (N + N.transpose()).cwiseAbs().maxCoeff() / scale);               \
            worst_identity = std::max(worst_identity, (Mm - Mm.transpose()).cwiseAbs().maxCoeff() / scale);             \
            VectorXd hv = Eigen::Map<VectorXd>(h, n), Gv = Eigen::Map<VectorXd>(G, n), dqv = Eigen::Map<const VectorXd>(dq, n); \
            worst_identity = std::max(worst_identity, (hv - Cm * dqv - Gv).cwiseAbs().maxCoeff() / (1 + hv.cwiseAbs().maxCoeff())); \
            double Qu[n] = {};                                                                                          \
            for (int j = 0; j < nu; ++j) Qu[ns::detail_input_coordinate(j)] += u[j];                                    \
            for (int i = 0; i < n; ++i) worst_identity = std::max(worst_identity, std::fabs(Q[i] - Qu[i]) / (1 + std::fabs(Qu[i]))); \
            double K = ns::kinetic_energy(p, q, dq), K2 = 0.5 * dqv.dot(Mm * dqv);                                       \
            worst_identity = std::max(worst_identity, std::fabs(K - K2) / (1 + K2));                                    \
            for (int k = 0; k < n; ++k) {                                                                               \
                ad::Dual qk[n];                                                                                         \
                for (int i = 0; i < n; ++i) qk[i] = ad::Dual(q[i], i == k ? 1 : 0);                                     \
                worst_identity = std::max(worst_identity, std::fabs(ns::potential_energy(pd, qk).d - G[k]) / (1 + std::fabs(G[k]))); \
            }                                                                                                           \
        }                                                                                                               \
        MESSAGE(#ns ": largest relative error of the Jacobian against AD ", worst_jacobian, ", of the identities ", worst_identity); \
        /* Exact formulas in double on both sides: round-off only (~1e-14 at 12 joints). */                             \
        CHECK(worst_jacobian < 1e-10);                                                                                  \
        CHECK(worst_identity < 1e-10);                                                                                  \
    }()

}  // namespace

// Which coordinate input j acts on, from the header's input names (tau<k> acts on q<k>, F on x).
namespace chain_spatial_12 { inline int detail_input_coordinate(int j) { return j; } }
namespace chain_planar_6 { inline int detail_input_coordinate(int j) { return j; } }
namespace cart_double_pendulum_tree { inline int detail_input_coordinate(int) { return 0; } }

TEST_CASE("recursive code, unrolled (6-joint planar chain, cart with a double pendulum): Jacobian exact, identities hold") {
    DERIVE_CHECK_MODEL(chain_planar_6);
    DERIVE_CHECK_MODEL(cart_double_pendulum_tree);
}

TEST_CASE("recursive code, loop forms (12-joint spatial chain): Jacobian exact, identities hold") { DERIVE_CHECK_MODEL(chain_spatial_12); }

namespace {

/// The chain of bench/make_chain.py in MJCF, from the generated header's parameter values
/// (bodies, hinges, centres of mass and full inertia tensors; nothing from our equations).
std::string chain_mjcf(const chain_spatial_12::Params<double>& p) {
    double L[13], l[13], m[13], I[13][6];
    chain_spatial_12::Params<double> q = p;
    for (int i = 1; i <= 12; ++i) {
        auto get = [&](const std::string& name) {
            for (int k = 0; chain_spatial_12::parameter_names[k]; ++k)
                if (name == chain_spatial_12::parameter_names[k]) return *chain_spatial_12::parameter(q, k);
            FAIL("no parameter ", name);
            return 0.0;
        };
        std::string s = std::to_string(i);
        L[i] = get("L" + s);
        l[i] = get("l" + s);
        m[i] = get("m" + s);
        const char* names[] = {"Ixx", "Iyy", "Izz", "Ixy", "Ixz", "Iyz"};
        for (int k = 0; k < 6; ++k) I[i][k] = get(names[k] + s);
    }
    std::ostringstream x;
    x.precision(17);
    x << "<mujoco><compiler angle=\"radian\" inertiafromgeom=\"false\" balanceinertia=\"false\" boundmass=\"0\" boundinertia=\"0\"/>"
      << "<option gravity=\"0 0 " << -p.g << "\" timestep=\"0.001\"><flag contact=\"disable\"/></option><worldbody>";
    for (int i = 1; i <= 12; ++i) {
        x << "<body name=\"link" << i << "\" pos=\"" << (i == 1 ? 0.0 : L[i - 1]) << " 0 0\">"
          << "<joint type=\"hinge\" axis=\"" << (i % 2 == 0 ? "0 1 0" : "0 0 1") << "\" damping=\"0\" armature=\"0\" frictionloss=\"0\"/>"
          << "<inertial pos=\"" << l[i] << " 0 0\" mass=\"" << m[i] << "\" diaginertia=\"";
        // In principal axes, diagonalized here to round-off: MuJoCo's own fullinertia
        // diagonalization (mju_eig3) stops at ~1e-7 relative, which showed as 1e-7 in qacc.
        Eigen::Matrix3d J;
        J << I[i][0], I[i][3], I[i][4], I[i][3], I[i][1], I[i][5], I[i][4], I[i][5], I[i][2];
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(J);
        Eigen::Matrix3d R = eig.eigenvectors();
        if (R.determinant() < 0) R.col(2) = -R.col(2);
        Eigen::Quaterniond quat(R);
        x << eig.eigenvalues()[0] << " " << eig.eigenvalues()[1] << " " << eig.eigenvalues()[2] << "\" quat=\"" << quat.w() << " "
          << quat.x() << " " << quat.y() << " " << quat.z() << "\"/>";
    }
    for (int i = 1; i <= 12; ++i) x << "</body>";
    x << "</worldbody></mujoco>";
    return x.str();
}

}  // namespace

TEST_CASE("a 12-joint spatial chain: generated M, C dq + G and forward dynamics equal MuJoCo's") {
    chain_spatial_12::Params<double> p;
    char path[] = "/tmp/derive-chain-XXXXXX.xml";
    int fd = ::mkstemps(path, 4);
    REQUIRE(fd >= 0);
    std::string xml = chain_mjcf(p);
    REQUIRE(::write(fd, xml.data(), xml.size()) == static_cast<ssize_t>(xml.size()));
    ::close(fd);
    char error[1000] = "";
    mjModel* m = mj_loadXML(path, nullptr, error, sizeof error);
    std::remove(path);
    INFO("MuJoCo: ", error);
    REQUIRE(m != nullptr);
    REQUIRE(m->nv == 12);
    mjData* d = mj_makeData(m);
    std::mt19937_64 rng(1214);
    std::uniform_real_distribution<double> uniform(-2, 2);
    double worst_M = 0, worst_bias = 0, worst_acc = 0;
    for (int sample = 0; sample < 30; ++sample) {
        double q[12], dq[12], u[12], M[144], C[144], G[12], ddq[12], full[144];
        for (int i = 0; i < 12; ++i) {
            q[i] = d->qpos[i] = uniform(rng) * 1.5;
            dq[i] = d->qvel[i] = uniform(rng);
            u[i] = d->qfrc_applied[i] = uniform(rng);
        }
        mj_forward(m, d);
        mj_fullM(m, full, d->qM);  // row-major; M is symmetric
        chain_spatial_12::mass_matrix(p, q, M);
        chain_spatial_12::coriolis_matrix(p, q, dq, C);
        chain_spatial_12::gravity(p, q, G);
        chain_spatial_12::forward_dynamics(p, q, dq, u, ddq);
        double scale = 0;
        for (double v : full) scale = std::max(scale, std::fabs(v));
        for (int i = 0; i < 144; ++i) worst_M = std::max(worst_M, std::fabs(M[i] - full[i]) / scale);
        for (int i = 0; i < 12; ++i) {
            double h = G[i];
            for (int j = 0; j < 12; ++j) h += C[i + 12 * j] * dq[j];
            worst_bias = std::max(worst_bias, std::fabs(h - d->qfrc_bias[i]) / (1 + std::fabs(d->qfrc_bias[i])));
            worst_acc = std::max(worst_acc, std::fabs(ddq[i] - d->qacc[i]) / (1 + std::fabs(d->qacc[i])));
        }
    }
    MESSAGE("12-joint chain against MuJoCo: M ", worst_M, ", C dq + G ", worst_bias, ", ddq ", worst_acc);
    // MuJoCo diagonalizes each full inertia tensor (mju_eig3) and works in double: its
    // round-off, ~1e-14 here, sets the floor; 1e-10 is far below any modelling difference.
    CHECK(worst_M < 1e-10);
    CHECK(worst_bias < 1e-10);
    CHECK(worst_acc < 1e-10);
    mj_deleteData(d);
    mj_deleteModel(m);
}
