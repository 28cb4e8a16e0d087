// The input signals and their discontinuity times.
#include "derive_runtime/signals.hpp"

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace derive_runtime {
namespace {

class Constant final : public Signal {
public:
    explicit Constant(double v) : v_(v) {}
    double value(double, bool) const override { return v_; }
    std::vector<double> discontinuities(double, double) const override { return {}; }

private:
    double v_;
};

class Step final : public Signal {
public:
    Step(double t, double before, double after) : t_(t), before_(before), after_(after) {}
    double value(double t, bool left) const override { return t < t_ || (t == t_ && left) ? before_ : after_; }
    std::vector<double> discontinuities(double t0, double t1) const override {
        return t_ > t0 && t_ < t1 ? std::vector<double>{t_} : std::vector<double>{};
    }

private:
    double t_, before_, after_;
};

class Pulse final : public Signal {
public:
    Pulse(double start, double width, double amplitude, double period)
        : start_(start), width_(width), amplitude_(amplitude), period_(period) {}
    double value(double t, bool left) const override {
        if (t < start_ || (t == start_ && left)) return 0;
        double phase = period_ > 0 ? std::fmod(t - start_, period_) : t - start_;
        bool on = phase < width_ || (phase == width_ && left);
        if (period_ > 0 && phase == 0 && left && t > start_) on = false;  // left limit at a rising edge
        return on ? amplitude_ : 0;
    }
    std::vector<double> discontinuities(double t0, double t1) const override {
        std::vector<double> out;
        for (long k = 0;; ++k) {
            double rise = start_ + static_cast<double>(k) * period_;
            if (rise >= t1) break;
            if (rise > t0) out.push_back(rise);
            if (rise + width_ > t0 && rise + width_ < t1) out.push_back(rise + width_);
            if (period_ <= 0) break;
        }
        return out;
    }

private:
    double start_, width_, amplitude_, period_;
};

class Sine final : public Signal {
public:
    Sine(double a, double f, double phase, double offset) : a_(a), f_(f), phase_(phase), offset_(offset) {}
    double value(double t, bool) const override { return offset_ + a_ * std::sin(2 * M_PI * f_ * t + phase_); }
    std::vector<double> discontinuities(double, double) const override { return {}; }

private:
    double a_, f_, phase_, offset_;
};

class PiecewiseLinear final : public Signal {
public:
    PiecewiseLinear(std::vector<double> t, std::vector<double> v) : t_(std::move(t)), v_(std::move(v)) {}
    double value(double t, bool left) const override {
        if (t <= t_.front()) return t == t_.front() && !left ? v_[last_at(0)] : v_.front();
        if (t >= t_.back()) return t == t_.back() && left ? v_[first_at(t_.size() - 1)] : v_.back();
        std::size_t i = 0;
        while (i + 1 < t_.size() && t_[i + 1] < t) ++i;
        if (t_[i + 1] == t) return left ? v_[first_at(i + 1)] : v_[last_at(i + 1)];
        double w = (t - t_[i]) / (t_[i + 1] - t_[i]);
        return v_[i] + w * (v_[i + 1] - v_[i]);
    }
    std::vector<double> discontinuities(double t0, double t1) const override {
        std::vector<double> out;
        for (double t : t_)
            if (t > t0 && t < t1 && (out.empty() || out.back() != t)) out.push_back(t);
        return out;
    }

private:
    // Of several points at one time, the first gives the left limit and the last the right.
    std::size_t first_at(std::size_t i) const {
        while (i > 0 && t_[i - 1] == t_[i]) --i;
        return i;
    }
    std::size_t last_at(std::size_t i) const {
        while (i + 1 < t_.size() && t_[i + 1] == t_[i]) ++i;
        return i;
    }
    std::vector<double> t_, v_;
};

}  // namespace

std::unique_ptr<Signal> constant_signal(double value) { return std::make_unique<Constant>(value); }
std::unique_ptr<Signal> step_signal(double t, double before, double after) { return std::make_unique<Step>(t, before, after); }
std::unique_ptr<Signal> pulse_signal(double start, double width, double amplitude, double period) {
    if (!(width > 0) || (period > 0 && width > period)) throw std::invalid_argument("pulse width must be in (0, period]");
    return std::make_unique<Pulse>(start, width, amplitude, period);
}
std::unique_ptr<Signal> sine_signal(double a, double f, double phase, double offset) {
    return std::make_unique<Sine>(a, f, phase, offset);
}

std::unique_ptr<Signal> piecewise_linear_signal(std::vector<double> times, std::vector<double> values) {
    if (times.empty() || times.size() != values.size()) throw std::invalid_argument("piecewise-linear signal needs matching, non-empty times and values");
    for (std::size_t i = 1; i < times.size(); ++i)
        if (times[i] < times[i - 1]) throw std::invalid_argument("piecewise-linear times must not decrease");
    return std::make_unique<PiecewiseLinear>(std::move(times), std::move(values));
}

std::unique_ptr<Signal> piecewise_linear_from_csv(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw std::invalid_argument(path + ": cannot open file");
    std::vector<double> t, v;
    std::string line;
    for (int number = 1; std::getline(in, line); ++number) {
        if (line.empty() || line[0] == '#') continue;
        std::istringstream row(line);
        double a, b;
        char comma;
        if (!(row >> a >> comma >> b) || comma != ',') {
            if (number == 1) continue;  // a header
            throw std::invalid_argument(path + ":" + std::to_string(number) + ": expected \"t,value\", got \"" + line + "\"");
        }
        if (!std::isfinite(a) || !std::isfinite(b)) throw std::invalid_argument(path + ":" + std::to_string(number) + ": not finite");
        if (!t.empty() && a < t.back())
            throw std::invalid_argument(path + ":" + std::to_string(number) + ": time goes backwards");
        t.push_back(a);
        v.push_back(b);
    }
    if (t.empty()) throw std::invalid_argument(path + ": no \"t,value\" rows");
    return piecewise_linear_signal(std::move(t), std::move(v));
}

}  // namespace derive_runtime
