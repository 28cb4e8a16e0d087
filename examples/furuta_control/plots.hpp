// The control example's figures, drawn by gnuplot (pngcairo).
#pragma once

#include <string>
#include <vector>

#include "derive_runtime/model.hpp"
#include "derive_runtime/simulate.hpp"

namespace furuta_control {

/// A run to overlay in the robustness figure.
struct LabelledRun {
    std::string label;
    derive_runtime::Trajectory trajectory;
};

/// Writes into `dir`: control_angles.png (θ0, θ1 wrapped; mode switches marked),
/// control_voltage.png (V and its limit), control_energy.png (the pendulum's energy against
/// the swing-up target 0), control_robustness.png (θ1 of every run in `variants`, full span and
/// the last seconds), control_snapshots.png (the machine from above and from the side at six
/// moments of the swing-up) and control_animation.gif (the whole run, 200 frames, in real time); data,
/// script and log in `dir`/data/. Throws std::runtime_error.
void write_control_figures(const std::string& dir, const derive_runtime::Model& rig, const derive_runtime::Trajectory& tr,
                           double v_max, const std::vector<LabelledRun>& variants, const std::string& title);

}  // namespace furuta_control
