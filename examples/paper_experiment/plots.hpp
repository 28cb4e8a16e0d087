// The paper's figures from a simulated trajectory, drawn by gnuplot (pngcairo).
#pragma once

#include <string>

#include "derive_runtime/model.hpp"
#include "derive_runtime/simulate.hpp"

/// Writes into `dir`: fig07_torque.png, fig12_theta1.png, fig13_theta0.png, fig14_dtheta1.png,
/// fig15_dtheta0.png, fig20_potential_energy.png, fig21_phase_portrait.png (θ1 unwrapped, with
/// energy levels and both equilibria), fig21_phase_cylinder_wrapped.png (θ1 in (−π, π]) and
/// fig21_phase_cylinder_3d.png (S¹ × R as a cylinder); the data, the gnuplot script and its log
/// go into `dir`/data/. Coordinate 0 is the arm and coordinate 1 the pendulum. `trajectory`
/// should be dense (e.g. every 0.001 s) for smooth curves. Throws std::runtime_error.
void write_paper_figures(const std::string& dir, const derive_runtime::Model& model,
                         const derive_runtime::Trajectory& trajectory, const std::string& title);
