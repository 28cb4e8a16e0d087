// Benchmark: forward_dynamics of two URDF robots in their recursive headers (DART's WAM, 7
// joints, and KR5 sixx R650, 6 joints), called with Params<T> (every parameter-only value, such
// as sin and cos of the URDF origin angles, computed in each call) and with prepare()'s
// Prepared<T> (computed once). Built with -DDERIVE_BEFORE_WAM="<path>" and
// -DDERIVE_BEFORE_KR5="<path>", it also times headers of the same robots made by another
// derive (included in namespace `before`), in the same process. Rounds interleave the
// variants; prints the median ns per call of each and its ratio to the first. Not a test.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "bench_kr5.hpp"
#include "bench_wam.hpp"
#ifdef DERIVE_BEFORE_WAM
namespace before {
#include DERIVE_BEFORE_WAM
#include DERIVE_BEFORE_KR5
}  // namespace before
#endif

namespace {

constexpr int states = 64;  // cycled, so that no call folds into a constant
constexpr int calls_per_round = 20000;
constexpr int rounds = 31;

struct Variant {
    std::string name;
    std::function<void(const double*, const double*, double*)> call;  // q, dq → ddq
    std::vector<double> ns;
};

void run(const char* robot, int nq, std::vector<Variant>& variants) {
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> angle(-1.5, 1.5), rate(-1, 1);
    std::vector<double> q(states * nq), dq(states * nq), ddq(nq);
    for (double& x : q) x = angle(rng);
    for (double& x : dq) x = rate(rng);
    double sink = 0;
    for (int r = 0; r < rounds; ++r)
        for (Variant& v : variants) {
            auto t0 = std::chrono::steady_clock::now();
            for (int c = 0; c < calls_per_round; ++c) {
                const int s = c % states;
                v.call(&q[static_cast<std::size_t>(s * nq)], &dq[static_cast<std::size_t>(s * nq)], ddq.data());
                sink += ddq[0];
            }
            auto t1 = std::chrono::steady_clock::now();
            v.ns.push_back(std::chrono::duration<double, std::nano>(t1 - t0).count() / calls_per_round);
        }
    std::printf("%s forward_dynamics, median of %d rounds of %d calls (checksum %g):\n", robot, rounds, calls_per_round, sink);
    double first = 0;
    for (Variant& v : variants) {
        std::sort(v.ns.begin(), v.ns.end());
        double median = v.ns[v.ns.size() / 2];
        if (first == 0) first = median;
        std::printf("  %-44s %8.1f ns  %.3f\n", v.name.c_str(), median, median / first);
    }
}

}  // namespace

int main() {
    const double u_wam[bench_wam::nu + 1] = {0}, u_kr5[bench_kr5::nu + 1] = {0};
    {
        const bench_wam::Params<double> p;
        const auto pp = bench_wam::prepare(p);
        std::vector<Variant> v;
#ifdef DERIVE_BEFORE_WAM
        const before::wam::Params<double> pb;
        v.push_back({"before: forward_dynamics(Params)", [&](const double* q, const double* dq, double* a) {
                         before::wam::forward_dynamics(pb, q, dq, u_wam, a);
                     }, {}});
#endif
        v.push_back({"forward_dynamics(Params)", [&](const double* q, const double* dq, double* a) {
                         bench_wam::forward_dynamics(p, q, dq, u_wam, a);
                     }, {}});
        v.push_back({"forward_dynamics(prepare(Params))", [&](const double* q, const double* dq, double* a) {
                         bench_wam::forward_dynamics(pp, q, dq, u_wam, a);
                     }, {}});
        run("WAM", bench_wam::nq, v);
    }
    {
        const bench_kr5::Params<double> p;
        const auto pp = bench_kr5::prepare(p);
        std::vector<Variant> v;
#ifdef DERIVE_BEFORE_KR5
        const before::KR5_sixx_R650::Params<double> pb;
        v.push_back({"before: forward_dynamics(Params)", [&](const double* q, const double* dq, double* a) {
                         before::KR5_sixx_R650::forward_dynamics(pb, q, dq, u_kr5, a);
                     }, {}});
#endif
        v.push_back({"forward_dynamics(Params)", [&](const double* q, const double* dq, double* a) {
                         bench_kr5::forward_dynamics(p, q, dq, u_kr5, a);
                     }, {}});
        v.push_back({"forward_dynamics(prepare(Params))", [&](const double* q, const double* dq, double* a) {
                         bench_kr5::forward_dynamics(pp, q, dq, u_kr5, a);
                     }, {}});
        run("KR5 sixx R650", bench_kr5::nq, v);
    }
    return 0;
}
