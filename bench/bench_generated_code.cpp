// Benchmark: forward_dynamics of the generated code against the unoptimized emission and a
// hand-written formula, and `derive` as a whole process. Prints ns per call and the ratios,
// all measured in this one run. Not a test: the machines are shared and noisy.
#include <benchmark/benchmark.h>

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "furuta_paper.hpp"
#include "furuta_paper_ldlt.hpp"
#include "furuta_paper_nocse.hpp"
#include "hand_written_furuta.hpp"

extern char** environ;

namespace {

// 64 random states, cycled, so no call can be folded into a constant.
struct States {
    double x[64][4], u[64];
    States() {
        std::mt19937_64 rng(1);
        std::uniform_real_distribution<double> angle(-3.14, 3.14), rate(-5, 5);
        for (int i = 0; i < 64; ++i) {
            x[i][0] = angle(rng), x[i][1] = angle(rng), x[i][2] = rate(rng), x[i][3] = rate(rng);
            u[i] = rate(rng) / 10;
        }
    }
};
const States states;

template <class F>
void run_calls(benchmark::State& state, F&& f) {
    double ddq[2];
    unsigned i = 0;
    for (auto _ : state) {
        const double* x = states.x[i & 63];
        f(x, x + 2, &states.u[i & 63], ddq);
        benchmark::DoNotOptimize(ddq);
        ++i;
    }
}

void generated(benchmark::State& s) {
    furuta_paper::Params<double> p;
    run_calls(s, [&](const double* q, const double* dq, const double* u, double* a) { furuta_paper::forward_dynamics(p, q, dq, u, a); });
}
void generated_ldlt(benchmark::State& s) {
    furuta_paper_ldlt::Params<double> p;
    run_calls(s, [&](const double* q, const double* dq, const double* u, double* a) { furuta_paper_ldlt::forward_dynamics(p, q, dq, u, a); });
}
void generated_without_cse(benchmark::State& s) {
    furuta_paper_nocse::Params<double> p;
    run_calls(s, [&](const double* q, const double* dq, const double* u, double* a) { furuta_paper_nocse::forward_dynamics(p, q, dq, u, a); });
}
void hand_written_formula(benchmark::State& s) {
    furuta_paper::Params<double> p;
    hand_written::Constants k(p);
    run_calls(s, [&](const double* q, const double* dq, const double* u, double* a) { hand_written::forward_dynamics(k, q, dq, u, a); });
}
void hand_written_from_params(benchmark::State& s) {
    furuta_paper::Params<double> p;
    run_calls(s, [&](const double* q, const double* dq, const double* u, double* a) {
        hand_written::forward_dynamics_from_params(p, q, dq, u, a);
    });
}

// Keeps each run's mean time per iteration, besides printing as usual.
class Collector : public benchmark::ConsoleReporter {
public:
    std::map<std::string, double> ns;
    void ReportRuns(const std::vector<Run>& runs) override {
        for (const auto& r : runs) {
            if (r.run_type == Run::RT_Iteration && !ns.count(r.run_name.function_name)) ns[r.run_name.function_name] = r.GetAdjustedRealTime();
            if (r.run_type == Run::RT_Aggregate && r.aggregate_name == "median") ns[r.run_name.function_name] = r.GetAdjustedRealTime();
        }
        ConsoleReporter::ReportRuns(runs);
    }
};

// Median wall time of a whole `derive` process over `reps` runs, in ms.
double process_ms(const std::vector<std::string>& args, int reps) {
    std::vector<double> times;
    for (int r = 0; r < reps; ++r) {
        std::vector<char*> argv;
        for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
        argv.push_back(nullptr);
        posix_spawn_file_actions_t actions;
        posix_spawn_file_actions_init(&actions);
        posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
        auto start = std::chrono::steady_clock::now();
        pid_t pid;
        if (posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ) != 0) return -1;
        int status;
        waitpid(pid, &status, 0);
        times.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
        posix_spawn_file_actions_destroy(&actions);
    }
    std::sort(times.begin(), times.end());
    return times[times.size() / 2];
}

}  // namespace

BENCHMARK(generated);
BENCHMARK(generated_ldlt);
BENCHMARK(generated_without_cse);
BENCHMARK(hand_written_formula);
BENCHMARK(hand_written_from_params);

int main(int argc, char** argv) {
    // Unless told otherwise: the median of 5 repetitions, interleaved so that a burst of load
    // from another process on the shared machine hits every variant alike.
    std::vector<char*> args(argv, argv + argc);
    std::string repetitions = "--benchmark_repetitions=5", aggregates = "--benchmark_report_aggregates_only=true",
                interleave = "--benchmark_enable_random_interleaving=true";
    bool user_reps = false;
    for (int i = 1; i < argc; ++i) user_reps = user_reps || std::string(argv[i]).rfind("--benchmark_repetitions", 0) == 0;
    if (!user_reps) {
        args.push_back(repetitions.data());
        args.push_back(aggregates.data());
        args.push_back(interleave.data());
    }
    int count = static_cast<int>(args.size());
    benchmark::Initialize(&count, args.data());
    Collector collector;
    benchmark::RunSpecifiedBenchmarks(&collector);
    auto& ns = collector.ns;
    double hand = ns["hand_written_formula"];
    std::printf("\nforward_dynamics of the paper's model, ns per call (ratio to the hand-written formula):\n");
    for (const char* name : {"generated", "generated_ldlt", "generated_without_cse", "hand_written_formula", "hand_written_from_params"})
        if (ns.count(name)) std::printf("  %-26s %7.2f ns   %.3fx\n", name, ns[name], ns[name] / hand);

    const std::string derive = DERIVE_BINARY, src = DERIVE_SOURCE_DIR;
    const std::string model = src + "/derive/models/furuta_paper.toml", paper = src + "/derive/papers/furuta_paper_equations.toml";
    const int reps = 21;
    std::printf("\nderive as a whole process on the paper's model, median of %d runs:\n", reps);
    std::printf("  %-40s %7.2f ms\n", "derive generate", process_ms({derive, "generate", model, "-o", "/tmp/derive-bench-out"}, reps));
    std::printf("  %-40s %7.2f ms\n", "derive check", process_ms({derive, "check", model, paper}, reps));
    std::printf("  %-40s %7.2f ms\n", "derive equations", process_ms({derive, "equations", model}, reps));
    std::printf("  %-40s %7.2f ms\n", "/bin/true (process start-up alone)", process_ms({"/bin/true"}, reps));
    return 0;
}
