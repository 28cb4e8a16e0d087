// model_comparison: the paper's Section 7 experiment with three models of the same machine —
// the paper's equations (furuta_paper), the full rigid-body model (furuta_full) and MuJoCo
// built from bodies and hinges — overlaid as our version of the paper's Figs. 16–19.
//
// State [theta0, theta1, dtheta0, dtheta1], at rest upright; torque 0 until 0.2 s, then
// 0.5 N·m; 5 s. Our models: Dormand–Prince at rtol 1e-12; MuJoCo: RK4 at h = 5e-5 s. The
// rod's axial inertia is 1e-10 kg m² in furuta_full and MuJoCo (MuJoCo needs it positive).
// Writes DIR/model_comparison.csv (t and the four states of each model) and
// DIR/fig16_theta1.png, fig17_theta0.png, fig18_dtheta1.png, fig19_dtheta0.png.
// Exit status: 0 done, 2 bad arguments, 3 integration failed, 4 output failed.
#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sys/stat.h>

#include "derive_runtime/csv.hpp"
#include "derive_runtime/generated_api.hpp"
#include "derive_runtime/model.hpp"
#include "derive_runtime/simulate.hpp"
#include "furuta_full.hpp"
#include "furuta_paper.hpp"
#include "mujoco_furuta.hpp"

DERIVE_API(furuta_paper);
DERIVE_API(furuta_full);

int main(int argc, char** argv) {
    std::string dir = "model_comparison";
    double t_end = 5;
    CLI::App app{"The paper's experiment with the paper's model, the full rigid-body model and MuJoCo", "model_comparison"};
    app.add_option("--out", dir, "Folder for the CSV and the figures")->capture_default_str();
    app.add_option("--t-end", t_end, "End time [s]")->capture_default_str();
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return app.exit(e) == 0 ? 0 : 2;
    }
    const double axial = 1e-10;
    using namespace derive_runtime;
    GeneratedModel<furuta_paper_api> paper;
    GeneratedModel<furuta_full_api> full;
    full.set_parameter("Ia", axial);
    auto tau = step_signal(0.2, 0.0, 0.5);
    SimulationOptions o;
    o.solver = Solver::arkode_erk;
    o.rtol = 1e-12;
    o.atol = 1e-14;
    o.t_end = t_end;
    o.max_steps = 10000000;
    SimulationResult rp = simulate(paper, {0, 0, 0, 0}, {tau.get()}, o), rf = simulate(full, {0, 0, 0, 0}, {tau.get()}, o);
    if (!rp.complete || !rf.complete) {
        std::cerr << "model_comparison: integration failed: " << rp.error << rf.error << "\n";
        return 3;
    }
    furuta_full::Params<double> p;
    validation::FurutaMachine machine{p.m1, p.L0, p.l1, p.I0, p.I1, axial, p.g};
    validation::MujocoTrajectory mj;
    try {
        mj = validation::MujocoFuruta(machine, 5e-5).simulate({0, 0, 0, 0}, t_end, 0.01, 0.2, 0.5);
    } catch (const std::exception& e) {
        std::cerr << "model_comparison: " << e.what() << "\n";
        return 3;
    }

    ::mkdir(dir.c_str(), 0755);
    std::string csv = "t,paper_theta0,paper_theta1,paper_dtheta0,paper_dtheta1,full_theta0,full_theta1,full_dtheta0,full_dtheta1,"
                      "mujoco_theta0,mujoco_theta1,mujoco_dtheta0,mujoco_dtheta1\n";
    double paper_gap = 0, full_gap = 0;
    char buf[64];
    for (std::size_t k = 0; k < mj.t.size(); ++k) {
        std::snprintf(buf, sizeof buf, "%.17g", mj.t[k]);
        csv += buf;
        for (const auto* x : {&rp.trajectory.x[k], &rf.trajectory.x[k], &mj.x[k]})
            for (double v : *x) {
                std::snprintf(buf, sizeof buf, ",%.17g", v);
                csv += buf;
            }
        csv += "\n";
        for (int i = 0; i < 4; ++i) {
            paper_gap = std::max(paper_gap, std::fabs(rp.trajectory.x[k][i] - mj.x[k][i]));
            full_gap = std::max(full_gap, std::fabs(rf.trajectory.x[k][i] - mj.x[k][i]));
        }
    }
    try {
        write_file_atomically(dir + "/model_comparison.csv", csv);
        std::ofstream gp(dir + "/comparison.gp");
        gp << "set terminal pngcairo size 1000,620 enhanced font 'DejaVu Sans,12'\nset grid\nset key top left box opaque\n"
              "set datafile separator ','\nset xlabel 't [s]'\n";
        struct Fig {
            const char* file;
            const char* title;
            const char* unit;
            int column;  // of the paper model; full is +4, MuJoCo +8
        };
        for (const Fig& f : {Fig{"fig16_theta1.png", "Fig. 16: pendulum angle {/Symbol q}_1", "rad", 3},
                             Fig{"fig17_theta0.png", "Fig. 17: arm angle {/Symbol q}_0", "rad", 2},
                             Fig{"fig18_dtheta1.png", "Fig. 18: pendulum rate d{/Symbol q}_1/dt", "rad/s", 5},
                             Fig{"fig19_dtheta0.png", "Fig. 19: arm rate d{/Symbol q}_0/dt", "rad/s", 4}}) {
            gp << "set output '" << f.file << "'\nset title '" << f.title << ": paper model, full model, MuJoCo'\nset ylabel '["
               << f.unit << "]'\n"
               << "plot 'model_comparison.csv' every ::1 using 1:" << f.column << " with lines lw 3 lc rgb '#c0392b' title 'paper model (eqs. 32-33)', "
               << "'' every ::1 using 1:" << f.column + 4 << " with lines lw 5 lc rgb '#1f4e9c' title 'full rigid-body model', "
               << "'' every ::1 using 1:" << f.column + 8 << " with lines lw 1.5 dt 2 lc rgb '#f1c40f' title 'MuJoCo'\n";
        }
        gp.close();
        if (std::system(("cd '" + dir + "' && gnuplot comparison.gp 2> gnuplot.log").c_str()) != 0)
            throw std::runtime_error("gnuplot failed; see " + dir + "/gnuplot.log");
    } catch (const std::exception& e) {
        std::cerr << "model_comparison: " << e.what() << "\n";
        return 4;
    }
    std::printf("largest difference from MuJoCo over %g s: paper model %.3g, full model %.3g (any state, absolute)\n", t_end,
                paper_gap, full_gap);
    std::printf("written: %s/model_comparison.csv and fig16-fig19 PNG files\n", dir.c_str());
    return 0;
}
