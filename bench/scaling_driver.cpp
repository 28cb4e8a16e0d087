// Times one generated chain model against MuJoCo's pipeline on the same bodies (compiled by
// bench_scaling.py once per model, with -DMODEL=<namespace> and the header on the include
// path). Prints one JSON line: ns per call of forward_dynamics and rhs_jacobian, of MuJoCo's
// pipeline and of its finite-difference Jacobian, measured side by side in this process.
#include <mujoco/mujoco.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#define DERIVE_STR2(x) #x
#define DERIVE_STR(x) DERIVE_STR2(x)
#include DERIVE_STR(MODEL.hpp)

namespace model = MODEL;

namespace {

constexpr int n = model::nq, nx = model::nx, nu = model::nu;
constexpr int states = 64;  // distinct states per timing pass, so no branch or cache learns one

template <class F>
double median_ns(F&& f, int calls) {
    std::vector<double> t;
    for (int rep = 0; rep < 7; ++rep) {
        auto a = std::chrono::steady_clock::now();
        f();
        t.push_back(std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - a).count() / calls);
    }
    std::sort(t.begin(), t.end());
    return t[t.size() / 2];
}

double parameter(const model::Params<double>& p, const std::string& name) {
    model::Params<double> q = p;
    for (int k = 0; model::parameter_names[k]; ++k)
        if (name == model::parameter_names[k]) return *model::parameter(q, k);
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    const std::string xml = argc > 1 ? argv[1] : "";
    model::Params<double> p;
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> uniform(-2, 2);
    std::vector<double> X(states * nx), U(states * nu), out(states * nx * nx + states * nx * nu);
    for (double& v : X) v = uniform(rng);
    for (double& v : U) v = uniform(rng);
    volatile double sink = 0;
    const int reps_fd = std::max(1, 20000 / n), reps_jac = std::max(1, 400 / n);
    double fd_ns = median_ns([&] {
        for (int r = 0; r < reps_fd; ++r)
            for (int s = 0; s < states; ++s) model::forward_dynamics(p, &X[s * nx], &X[s * nx + n], &U[s * nu], &out[s * nx]);
        sink = sink + out[0];
    }, reps_fd * states);
    double jac_ns = median_ns([&] {
        for (int r = 0; r < reps_jac; ++r)
            for (int s = 0; s < states; ++s) model::rhs_jacobian(p, &X[s * nx], &U[s * nu], &out[0], &out[nx * nx]);
        sink = sink + out[0];
    }, reps_jac * states);

    char error[1000] = "";
    mjModel* m = mj_loadXML(xml.c_str(), nullptr, error, sizeof error);
    if (!m) {
        std::fprintf(stderr, "MuJoCo: %s\n", error);
        return 1;
    }
    mjData* d = mj_makeData(m);
    auto pipeline = [&](const double* x, const double* u) {
        for (int i = 0; i < n; ++i) {
            d->qpos[i] = x[i];
            d->qvel[i] = x[n + i];
            d->qfrc_applied[i] = i < nu ? u[i] : 0;
        }
        mj_kinematics(m, d);
        mj_comPos(m, d);
        mj_crb(m, d);
        mj_factorM(m, d);
        mj_comVel(m, d);
        mj_rne(m, d, 0, d->qfrc_bias);
        for (int i = 0; i < n; ++i) d->qacc[i] = d->qfrc_applied[i] - d->qfrc_bias[i];
        mj_solveM(m, d, d->qacc, d->qacc, 1);
    };
    double mj_ns = median_ns([&] {
        for (int r = 0; r < reps_fd; ++r)
            for (int s = 0; s < states; ++s) pipeline(&X[s * nx], &U[s * nu]);
        sink = sink + d->qacc[0];
    }, reps_fd * states);
    // Forward differences, as MuJoCo's own mjd_transitionFD does: nx + nu perturbed pipelines.
    std::vector<double> x0(nx), u0(nu + 1), a0(n), J(n * (nx + nu));
    double mj_jac_ns = median_ns([&] {
        for (int r = 0; r < reps_jac; ++r)
            for (int s = 0; s < states; ++s) {
                std::copy(&X[s * nx], &X[s * nx] + nx, x0.begin());
                std::copy(&U[s * nu], &U[s * nu] + nu, u0.begin());
                pipeline(x0.data(), u0.data());
                std::copy(d->qacc, d->qacc + n, a0.begin());
                for (int k = 0; k < nx + nu; ++k) {
                    double& v = k < nx ? x0[k] : u0[k - nx];
                    const double save = v, h = 1e-6;
                    v += h;
                    pipeline(x0.data(), u0.data());
                    v = save;
                    for (int i = 0; i < n; ++i) J[i + n * k] = (d->qacc[i] - a0[i]) / h;
                }
            }
        sink = sink + J[0];
    }, reps_jac * states);
    // Agreement, so that the timings compare the same computation.
    double worst = 0;
    for (int s = 0; s < states; ++s) {
        double ddq[n];
        model::forward_dynamics(p, &X[s * nx], &X[s * nx + n], &U[s * nu], ddq);
        pipeline(&X[s * nx], &U[s * nu]);
        for (int i = 0; i < n; ++i) worst = std::max(worst, std::fabs(ddq[i] - d->qacc[i]) / (1 + std::fabs(d->qacc[i])));
    }
    std::printf("{\"fd_ns\": %.1f, \"jacobian_ns\": %.1f, \"mujoco_ns\": %.1f, \"mujoco_fd_jacobian_ns\": %.1f, \"max_rel_diff_ddq\": %.3g}\n",
                fd_ns, jac_ns, mj_ns, mj_jac_ns, worst);
    static_cast<void>(parameter);
    mj_deleteData(d);
    mj_deleteModel(m);
    return 0;
}
