// Input signals u(t) that declare their discontinuities, so integrators never step across one.
#pragma once

#include <memory>
#include <string>
#include <vector>

namespace derive_runtime {

class Signal {
public:
    virtual ~Signal() = default;
    /// The value at t; at a discontinuity, the limit from the left when `left_limit` is set
    /// (the value a segment ending there sees) and from the right otherwise.
    virtual double value(double t, bool left_limit = false) const = 0;
    /// Times in (t0, t1) where the signal or its slope jumps.
    virtual std::vector<double> discontinuities(double t0, double t1) const = 0;
};

std::unique_ptr<Signal> constant_signal(double value);
/// `before` until t_step, `after` from t_step on (the paper's torque: step(0.2, 0, 0.5)).
std::unique_ptr<Signal> step_signal(double t_step, double before, double after);
/// `amplitude` on [start + k·period, start + k·period + width), 0 elsewhere; period 0: once.
std::unique_ptr<Signal> pulse_signal(double start, double width, double amplitude, double period = 0);
/// offset + amplitude·sin(2π·frequency·t + phase): smooth, no discontinuities.
std::unique_ptr<Signal> sine_signal(double amplitude, double frequency, double phase = 0, double offset = 0);
/// Linear between (t, value) points, constant outside; two points at one time make a jump.
/// The kinks count as discontinuities (of the slope).
std::unique_ptr<Signal> piecewise_linear_signal(std::vector<double> times, std::vector<double> values);
/// Reads "t,value" rows (a header line is allowed) from a CSV file; errors name file and line.
std::unique_ptr<Signal> piecewise_linear_from_csv(const std::string& path);

}  // namespace derive_runtime
