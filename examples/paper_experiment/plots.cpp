// Data files and one gnuplot script for the paper's figures; gnuplot renders the PNGs.
#include "plots.hpp"

#include <sys/stat.h>

#include <algorithm>
#include <numeric>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace {

using derive_runtime::Model;
using derive_runtime::Trajectory;

constexpr double pi = 3.14159265358979323846;

void write(const std::string& path, const std::string& text) {
    std::ofstream out(path, std::ios::binary);
    out << text;
    if (!out) throw std::runtime_error(path + ": cannot write");
}

// Energy of the pendulum alone, the arm at rest at θ0 = 0: the energy whose levels Fig. 21 draws.
double pendulum_energy(const Model& model, double theta1, double dtheta1) {
    double x[4] = {0, theta1, 0, dtheta1};
    return model.kinetic_energy(x) + model.potential_energy(x);
}

// Tick marks at multiples of π/denominator, labelled as people write them: -2π, -π, 0, π/2, π.
std::string pi_tics(double lo, double hi, int denominator) {
    std::string out = "set format x '%g'\nset xtics (";
    bool first = true;
    for (long k = static_cast<long>(std::ceil(lo / pi * denominator - 1e-9)); k * pi / denominator <= hi + 1e-9; ++k) {
        long g = std::gcd(std::labs(k), static_cast<long>(denominator)), num = k / (g ? g : 1), den = denominator / (g ? g : 1);
        std::string label = k == 0 ? "0" : (num == -1 ? "-" : num == 1 ? "" : std::to_string(num)) + "{/Symbol p}" +
                                               (den == 1 ? "" : "/" + std::to_string(den));
        char at[32];
        std::snprintf(at, sizeof at, "%.17g", k * pi / denominator);
        out += std::string(first ? "" : ", ") + "\"" + label + "\" " + at;
        first = false;
    }
    return out + ")\n";
}

double wrap(double angle) {
    double w = std::remainder(angle, 2 * pi);  // in [−π, π]
    return w <= -pi ? w + 2 * pi : w;          // (−π, π]
}

}  // namespace

void write_paper_figures(const std::string& dir, const Model& model, const Trajectory& tr, const std::string& raw_title) {
    // gnuplot's enhanced text reads _ as a subscript.
    std::string title;
    for (char c : raw_title) title += c == '_' ? std::string("\\_") : std::string(1, c);
    if (model.info().nq != 2 || model.info().nu != 1)
        throw std::runtime_error("the paper's figures need a model with two coordinates (arm, pendulum) and one input");
    ::mkdir(dir.c_str(), 0755);
    char line[256];

    std::string traj = "# t theta0 theta1 dtheta0 dtheta1 tau\n", wrapped = "# theta1 wrapped to (-pi, pi], dtheta1\n";
    double th_min = 0, th_max = 0, w_max = 1;
    for (std::size_t k = 0; k < tr.t.size(); ++k) {
        const auto& x = tr.x[k];
        std::snprintf(line, sizeof line, "%.9g %.9g %.9g %.9g %.9g %.9g\n", tr.t[k], x[0], x[1], x[2], x[3], tr.u[k][0]);
        traj += line;
        // A blank line where the wrapped angle jumps, so no line is drawn across the seam.
        if (k > 0 && std::fabs(wrap(x[1]) - wrap(tr.x[k - 1][1])) > pi) wrapped += "\n";
        std::snprintf(line, sizeof line, "%.9g %.9g\n", wrap(x[1]), x[3]);
        wrapped += line;
        th_min = std::min(th_min, x[1]);
        th_max = std::max(th_max, x[1]);
        w_max = std::max(w_max, std::fabs(x[3]));
    }
    write(dir + "/trajectory.dat", traj);
    write(dir + "/trajectory_wrapped.dat", wrapped);

    // The phase plane around the trajectory, at least one period either side of upright.
    double lo = std::min(-2 * pi, std::floor(th_min / pi) * pi - pi), hi = std::max(2 * pi, std::ceil(th_max / pi) * pi + pi);
    double vmax = 1.3 * w_max;
    std::string potential = "# theta1 U\n", grid, grid_wrapped, stable = "", unstable = "";
    for (int i = 0; i <= 800; ++i) {
        double th = lo + (hi - lo) * i / 800.0;
        double x[4] = {0, th, 0, 0};
        std::snprintf(line, sizeof line, "%.9g %.9g\n", th, model.potential_energy(x));
        potential += line;
    }
    for (int i = 0; i <= 240; ++i) {
        double th = lo + (hi - lo) * i / 240.0, thw = -pi + 2 * pi * i / 240.0;
        for (int j = 0; j <= 160; ++j) {
            double w = -vmax + 2 * vmax * j / 160.0;
            std::snprintf(line, sizeof line, "%.9g %.9g %.9g\n", th, w, pendulum_energy(model, th, w));
            grid += line;
            std::snprintf(line, sizeof line, "%.9g %.9g %.9g\n", thw, w, pendulum_energy(model, thw, w));
            grid_wrapped += line;
        }
        grid += "\n";
        grid_wrapped += "\n";
    }
    // Equilibria of the pendulum: upright (θ1 = 2kπ, unstable: a maximum of U), hanging
    // (θ1 = (2k+1)π, stable: a minimum), as the paper reads them off Fig. 20.
    for (long k = static_cast<long>(std::ceil(lo / pi)); k * pi <= hi; ++k) {
        std::snprintf(line, sizeof line, "%.9g 0\n", k * pi);
        (k % 2 == 0 ? unstable : stable) += line;
    }
    write(dir + "/potential.dat", potential);
    write(dir + "/energy_grid.dat", grid);
    write(dir + "/energy_grid_wrapped.dat", grid_wrapped);
    write(dir + "/equilibria_stable.dat", stable);
    write(dir + "/equilibria_unstable.dat", unstable);

    // Energy levels: between the two equilibria, the separatrix through upright, and above.
    double e_min = pendulum_energy(model, pi, 0), e_max = pendulum_energy(model, 0, 0), span = e_max - e_min;
    std::string levels;
    for (int k = 1; k <= 7; ++k) levels += (levels.empty() ? "" : ",") + std::to_string(e_min + span * k / 8);
    levels += "," + std::to_string(e_max);
    for (int k = 1; k <= 4; ++k) levels += "," + std::to_string(e_max + span * k / 3);

    std::ostringstream gp;
    gp << "# Written by paper_experiment: the paper's figures from trajectory.dat.\n"
       << "set terminal pngcairo size 1000,620 enhanced font 'DejaVu Sans,12'\nset grid\nset key top right box opaque\n"
       << "set style line 1 lw 2 lc rgb '#1f4e9c'\n";
    auto time_plot = [&](const char* file, const char* fig, const char* what, const char* unit, int column) {
        gp << "set output '" << file << "'\nset title '" << fig << ": " << what << " — " << title << "'\n"
           << "set xlabel 't [s]'\nset ylabel '" << what << " [" << unit << "]'\n"
           << "plot 'trajectory.dat' using 1:" << column << " with lines ls 1 title '" << what << "'\n";
    };
    time_plot("fig07_torque.png", "Fig. 7", "motor torque {/Symbol t}", "N m", 6);
    time_plot("fig12_theta1.png", "Fig. 12", "pendulum angle {/Symbol q}_1", "rad", 3);
    time_plot("fig13_theta0.png", "Fig. 13", "arm angle {/Symbol q}_0", "rad", 2);
    time_plot("fig14_dtheta1.png", "Fig. 14", "pendulum rate d{/Symbol q}_1/dt", "rad/s", 5);
    time_plot("fig15_dtheta0.png", "Fig. 15", "arm rate d{/Symbol q}_0/dt", "rad/s", 4);

    gp << "set output 'fig20_potential_energy.png'\nset title 'Fig. 20: potential energy of the pendulum U({/Symbol q}_1) — maxima upright, minima hanging'\n"
       << "set xlabel '{/Symbol q}_1 [rad]'\nset ylabel 'U [J]'\n" << pi_tics(lo, hi, 1)
       << "plot 'potential.dat' with lines ls 1 title 'U({/Symbol q}_1)', "
       << "'equilibria_unstable.dat' using 1:(" << e_max << ") with points pt 7 ps 1.6 lc rgb '#c0392b' title 'unstable (upright)', "
       << "'equilibria_stable.dat' using 1:(" << e_min << ") with points pt 7 ps 1.6 lc rgb '#27ae60' title 'stable (hanging)'\n";

    // Contours of the energy, computed by gnuplot into tables, then drawn as lines.
    gp << "set format x '%g'\nset format y '%g'\nset table 'contours.dat'\nunset surface\nset contour base\nset cntrparam levels discrete " << levels << "\n"
       << "splot 'energy_grid.dat' using 1:2:3 with lines notitle\nunset table\n"
       << "set table 'contours_wrapped.dat'\nsplot 'energy_grid_wrapped.dat' using 1:2:3 with lines notitle\nunset table\n"
       << "unset contour\nset surface\n" << pi_tics(lo, hi, 1);
    gp << "set output 'fig21_phase_portrait.png'\nset title 'Fig. 21: phase space of the pendulum in R^2 (energy levels, trajectory)'\n"
       << "set xlabel '{/Symbol q}_1 [rad]'\nset ylabel 'd{/Symbol q}_1/dt [rad/s]'\nset key bottom right box opaque\n"
       << "plot 'contours.dat' using 1:2 with lines lc rgb '#aaaaaa' title 'energy levels', "
       << "'trajectory.dat' using 3:5 with lines ls 1 title 'trajectory', "
       << "'equilibria_unstable.dat' with points pt 7 ps 1.6 lc rgb '#c0392b' title 'unstable (upright)', "
       << "'equilibria_stable.dat' with points pt 7 ps 1.6 lc rgb '#27ae60' title 'stable (hanging)'\n";
    gp << "set output 'fig21_phase_cylinder_wrapped.png'\n"
       << "set title 'Phase space S^1 x R: {/Symbol q}_1 wrapped to (-{/Symbol p}, {/Symbol p}] (left and right edges are one line)'\n"
       << "set xrange [-pi:pi]\n" << pi_tics(-pi, pi, 2)
       << "plot 'contours_wrapped.dat' using 1:2 with lines lc rgb '#aaaaaa' title 'energy levels', "
       << "'trajectory_wrapped.dat' using 1:2 with lines ls 1 title 'trajectory', "
       << "'equilibria_unstable.dat' using (0):2 with points pt 7 ps 1.6 lc rgb '#c0392b' title 'unstable (upright)', "
       << "'equilibria_stable.dat' using (pi):2 with points pt 7 ps 1.6 lc rgb '#27ae60' title 'stable (hanging)'\n"
       << "set xrange [*:*]\nset format x '%g'\nset xtics autofreq\n";
    gp << "set output 'fig21_phase_cylinder_3d.png'\nset title 'Phase space as the cylinder S^1 x R: one upright and one hanging equilibrium'\n"
       << "set xlabel 'cos {/Symbol q}_1'\nset ylabel 'sin {/Symbol q}_1'\nset zlabel 'd{/Symbol q}_1/dt [rad/s]' rotate\n"
       << "set view 62, 28\nset xyplane 0\nset key top left box opaque\n"
       << "splot 'contours_wrapped.dat' using (cos($1)):(sin($1)):2 with lines lc rgb '#aaaaaa' title 'energy levels', "
       << "'trajectory.dat' using (cos($3)):(sin($3)):5 with lines ls 1 title 'trajectory', "
       << "'+' using (1):(0):(0) every ::0::0 with points pt 7 ps 1.8 lc rgb '#c0392b' title 'unstable (upright)', "
       << "'+' using (-1):(0):(0) every ::0::0 with points pt 7 ps 1.8 lc rgb '#27ae60' title 'stable (hanging)'\n";
    write(dir + "/plots.gp", gp.str());

    std::string command = "cd '" + dir + "' && gnuplot plots.gp 2> gnuplot.log";
    int status = std::system(command.c_str());
    if (status != 0)
        throw std::runtime_error("gnuplot failed (exit status " + std::to_string(status) + "); see " + dir +
                                 "/gnuplot.log (install gnuplot-nox: bash .ci/install-deps)");
}
