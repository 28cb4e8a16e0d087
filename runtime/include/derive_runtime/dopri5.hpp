// Dormand–Prince 5(4) with dense output and standard step-size control: header-only, no heap,
// no SUNDIALS, no exceptions; usable on a microcontroller (T = float or double).
//
// The method is Hairer's DOPRI5 (Hairer, Nørsett, Wanner, "Solving Ordinary Differential
// Equations I", 2nd ed., Sect. II.5 and II.6, and the code dopri5.f): the 7-stage FSAL tableau
// of Dormand and Prince (1980), the 4th-order error estimate, the PI step-size controller
// (safety 0.9, β = 0.04, step ratio in [0.2, 10]), the initial-step heuristic of Sect. II.4,
// and the 4th-order continuous extension of Shampine (1986) for output between steps.
//
// Usage with a generated model (`Api` from DERIVE_API(ns)); u is held constant over a segment:
//
//     derive_runtime::Dopri5<furuta_paper_api::nx> ode;          // storage for 4 states, on the stack
//     double u[1] = {0.5};
//     auto f = derive_runtime::model_rhs<furuta_paper_api>(params, u);
//     ode.start(f, 0.0, x0);
//     while (ode.time() < t_end) if (ode.step(f, t_end) != Dopri5Status::ok) break;
//     ode.interpolate(t, x);   // any t in [previous step's time, time()]
//
// f(t, x, dx) writes dx = f(t, x); it may return bool, false meaning "stop: cannot evaluate".
#pragma once

#include <cmath>
#include <limits>
#include <type_traits>

namespace derive_runtime {

enum class Dopri5Status {
    ok,               // one step accepted; time() advanced
    rhs_failed,       // f returned false, or produced a non-finite value, at every step size tried
    step_too_small,   // the step fell below the resolution of t (a singularity, or a tolerance too tight)
    not_started,      // step() before start()
};

struct Dopri5Statistics {
    long steps = 0;      // accepted steps
    long rejected = 0;   // steps rejected by the error test (or repeated after a non-finite stage)
    long rhs_evals = 0;  // evaluations of f
};

/// The integrator for at most N states (n ≤ N chosen at construction), T the scalar type.
template <int N, class T = double>
class Dopri5 {
public:
    static_assert(N > 0, "Dopri5 needs at least one state");
    explicit Dopri5(int n = N) noexcept : n_(n < 1 ? 1 : (n > N ? N : n)) {}

    /// Tolerances on each component: |error_i| ≤ atol + rtol·max(|x_i(t)|, |x_i(t + h)|), in RMS.
    void set_tolerances(T rtol, T atol) noexcept {
        rtol_ = rtol;
        atol_ = atol;
    }
    /// Largest step (0: unlimited).
    void set_max_step(T h_max) noexcept { h_max_ = h_max; }
    int size() const noexcept { return n_; }

    /// Starts at (t, x). Keeps the step size of a previous run (a restart after an input jump
    /// need not climb up from a tiny step again); the first start estimates one. Evaluates f once.
    template <class F>
    bool start(F& f, T t, const T* x) noexcept {
        t_ = t_old_ = t;
        for (int i = 0; i < n_; ++i) x_[i] = x_old_[i] = x[i];
        started_ = evaluate(f, t_, x_, k1_);
        have_dense_ = false;
        return started_;
    }

    /// Takes one accepted step towards t_stop, never beyond it (lands on it exactly when the
    /// step reaches it). Rejected attempts are repeated with a smaller step inside the call.
    template <class F>
    Dopri5Status step(F& f, T t_stop) noexcept {
        if (!started_) return Dopri5Status::not_started;
        if (!(h_ > T(0))) h_ = initial_step(f, t_stop);
        bool last_rejected = false;
        for (;;) {
            T h = h_;
            if (h_max_ > T(0) && h > h_max_) h = h_max_;
            // Land on t_stop rather than leave a sliver behind (dopri5.f: 1.01 h).
            bool to_stop = t_ + T(1.01) * h >= t_stop;
            if (to_stop) h = t_stop - t_;
            if (!(h > T(0)) || t_ + h == t_) return Dopri5Status::step_too_small;

            T err = attempt(f, h);
            if (!(err == err) || err > T(1e300)) {  // a non-finite stage: retry much smaller
                ++stats_.rejected;
                h_ = h * T(0.1);
                last_rejected = true;
                if (h_ < step_floor()) return Dopri5Status::rhs_failed;
                continue;
            }
            const T expo = T(0.2) - T(0.75) * beta;
            const T fac11 = err > T(0) ? std::pow(err, expo) : T(0);
            if (err <= T(1)) {
                T fac = fac11 / std::pow(err_old_, beta) / safety;
                fac = fac < T(0.1) ? T(0.1) : (fac > T(5) ? T(5) : fac);  // h ratio in [0.2, 10]
                T h_new = h / fac;
                err_old_ = err > T(1e-4) ? err : T(1e-4);
                if (last_rejected && h_new > h) h_new = h;
                ++stats_.steps;
                t_old_ = t_;
                for (int i = 0; i < n_; ++i) {
                    x_old_[i] = x_[i];
                    k1_old_[i] = k1_[i];
                    x_[i] = y_new_[i];
                    k1_[i] = k7_[i];  // FSAL: the last stage is f at the new point
                }
                make_dense(h);
                t_ = to_stop ? t_stop : t_ + h;
                // A step shortened to land on t_stop says nothing about the step the solution
                // allows: keep the proposal for the next segment.
                if (!to_stop || h_new < h_) h_ = h_new;
                return Dopri5Status::ok;
            }
            ++stats_.rejected;
            T shrink = fac11 / safety;
            h_ = h / (shrink < T(5) ? shrink : T(5));
            last_rejected = true;
        }
    }

    /// x(t) for t in [previous step's time, time()] (the last step), 4th order.
    void interpolate(T t, T* x) const noexcept {
        if (!have_dense_ || h_last_ == T(0)) {
            for (int i = 0; i < n_; ++i) x[i] = x_[i];
            return;
        }
        const T s = (t - t_old_) / h_last_, s1 = T(1) - s;
        for (int i = 0; i < n_; ++i)
            x[i] = r_[0][i] + s * (r_[1][i] + s1 * (r_[2][i] + s * (r_[3][i] + s1 * r_[4][i])));
    }

    T time() const noexcept { return t_; }
    const T* state() const noexcept { return x_; }
    /// The step the controller proposes next.
    T step_size() const noexcept { return h_; }
    void set_step_size(T h) noexcept { h_ = h; }
    const Dopri5Statistics& statistics() const noexcept { return stats_; }

private:
    static constexpr T safety = T(0.9), beta = T(0.04);

    template <class F>
    bool evaluate(F& f, T t, const T* x, T* dx) noexcept {
        ++stats_.rhs_evals;
        bool ok = true;
        if constexpr (std::is_same_v<decltype(f(t, x, dx)), bool>) {
            ok = f(t, x, dx);
        } else {
            f(t, x, dx);
        }
        for (int i = 0; ok && i < n_; ++i) ok = std::isfinite(dx[i]);
        return ok;
    }

    T step_floor() const noexcept {
        T scale = std::fabs(t_) > T(1) ? std::fabs(t_) : T(1);
        return scale * T(16) * std::numeric_limits<T>::epsilon();
    }

    // The 6 new stages of one step of size h from (t_, x_) with k1_ known; returns the error
    // norm (NaN if a stage was not finite) and leaves the 5th-order solution in y_new_.
    template <class F>
    T attempt(F& f, T h) noexcept {
        // Dormand–Prince coefficients (Hairer, Table II.5.2).
        constexpr T c2 = T(1) / 5, c3 = T(3) / 10, c4 = T(4) / 5, c5 = T(8) / 9;
        constexpr T a21 = T(1) / 5;
        constexpr T a31 = T(3) / 40, a32 = T(9) / 40;
        constexpr T a41 = T(44) / 45, a42 = T(-56) / 15, a43 = T(32) / 9;
        constexpr T a51 = T(19372) / 6561, a52 = T(-25360) / 2187, a53 = T(64448) / 6561, a54 = T(-212) / 729;
        constexpr T a61 = T(9017) / 3168, a62 = T(-355) / 33, a63 = T(46732) / 5247, a64 = T(49) / 176,
                    a65 = T(-5103) / 18656;
        constexpr T a71 = T(35) / 384, a73 = T(500) / 1113, a74 = T(125) / 192, a75 = T(-2187) / 6784, a76 = T(11) / 84;
        // b − b̂: the difference of the 5th- and 4th-order weights.
        constexpr T e1 = T(71) / 57600, e3 = T(-71) / 16695, e4 = T(71) / 1920, e5 = T(-17253) / 339200, e6 = T(22) / 525,
                    e7 = T(-1) / 40;
        const int n = n_;
        T* y = y_tmp_;
        for (int i = 0; i < n; ++i) y[i] = x_[i] + h * a21 * k1_[i];
        if (!evaluate(f, t_ + c2 * h, y, k2_)) return std::numeric_limits<T>::quiet_NaN();
        for (int i = 0; i < n; ++i) y[i] = x_[i] + h * (a31 * k1_[i] + a32 * k2_[i]);
        if (!evaluate(f, t_ + c3 * h, y, k3_)) return std::numeric_limits<T>::quiet_NaN();
        for (int i = 0; i < n; ++i) y[i] = x_[i] + h * (a41 * k1_[i] + a42 * k2_[i] + a43 * k3_[i]);
        if (!evaluate(f, t_ + c4 * h, y, k4_)) return std::numeric_limits<T>::quiet_NaN();
        for (int i = 0; i < n; ++i) y[i] = x_[i] + h * (a51 * k1_[i] + a52 * k2_[i] + a53 * k3_[i] + a54 * k4_[i]);
        if (!evaluate(f, t_ + c5 * h, y, k5_)) return std::numeric_limits<T>::quiet_NaN();
        for (int i = 0; i < n; ++i)
            y[i] = x_[i] + h * (a61 * k1_[i] + a62 * k2_[i] + a63 * k3_[i] + a64 * k4_[i] + a65 * k5_[i]);
        if (!evaluate(f, t_ + h, y, k6_)) return std::numeric_limits<T>::quiet_NaN();
        for (int i = 0; i < n; ++i)
            y_new_[i] = x_[i] + h * (a71 * k1_[i] + a73 * k3_[i] + a74 * k4_[i] + a75 * k5_[i] + a76 * k6_[i]);
        if (!evaluate(f, t_ + h, y_new_, k7_)) return std::numeric_limits<T>::quiet_NaN();
        T sum = 0;
        for (int i = 0; i < n; ++i) {
            T e = h * (e1 * k1_[i] + e3 * k3_[i] + e4 * k4_[i] + e5 * k5_[i] + e6 * k6_[i] + e7 * k7_[i]);
            T a = std::fabs(x_[i]), b = std::fabs(y_new_[i]);
            T sk = atol_ + rtol_ * (a > b ? a : b);
            sum += (e / sk) * (e / sk);
        }
        return std::sqrt(sum / T(n));
    }

    // The continuous extension over the step just taken (dopri5.f, contd5), from the stages
    // still in k1_old_ (f at the old point), k3_..k6_, k7_ and the end points.
    void make_dense(T h) noexcept {
        constexpr T d1 = T(-12715105075.0) / T(11282082432.0), d3 = T(87487479700.0) / T(32700410799.0),
                    d4 = T(-10690763975.0) / T(1880347072.0), d5 = T(701980252875.0) / T(199316789632.0),
                    d6 = T(-1453857185.0) / T(822651844.0), d7 = T(69997945.0) / T(29380423.0);
        for (int i = 0; i < n_; ++i) {
            T diff = x_[i] - x_old_[i], bspl = h * k1_old_[i] - diff;
            r_[0][i] = x_old_[i];
            r_[1][i] = diff;
            r_[2][i] = bspl;
            r_[3][i] = diff - h * k7_[i] - bspl;
            r_[4][i] = h * (d1 * k1_old_[i] + d3 * k3_[i] + d4 * k4_[i] + d5 * k5_[i] + d6 * k6_[i] + d7 * k7_[i]);
        }
        h_last_ = h;
        have_dense_ = true;
    }

    // Hairer's starting step (Sect. II.4): from the sizes of x, f and an estimate of f'.
    template <class F>
    T initial_step(F& f, T t_stop) noexcept {
        T d0 = 0, d1 = 0;
        for (int i = 0; i < n_; ++i) {
            T sk = atol_ + rtol_ * std::fabs(x_[i]);
            d0 += (x_[i] / sk) * (x_[i] / sk);
            d1 += (k1_[i] / sk) * (k1_[i] / sk);
        }
        d0 = std::sqrt(d0 / T(n_));
        d1 = std::sqrt(d1 / T(n_));
        T h0 = (d0 < T(1e-5) || d1 < T(1e-5)) ? T(1e-6) : T(0.01) * d0 / d1;
        const T span = t_stop - t_;
        if (h0 > span) h0 = span;
        for (int i = 0; i < n_; ++i) y_tmp_[i] = x_[i] + h0 * k1_[i];
        if (!evaluate(f, t_ + h0, y_tmp_, k2_)) return h0 * T(0.01);
        T d2 = 0;
        for (int i = 0; i < n_; ++i) {
            T sk = atol_ + rtol_ * std::fabs(x_[i]);
            T d = (k2_[i] - k1_[i]) / sk;
            d2 += d * d;
        }
        d2 = std::sqrt(d2 / T(n_)) / h0;
        T m = d1 > d2 ? d1 : d2;
        T h1 = m <= T(1e-15) ? (h0 * T(1e-3) > T(1e-6) ? h0 * T(1e-3) : T(1e-6)) : std::pow(T(0.01) / m, T(0.2));
        T h = T(100) * h0 < h1 ? T(100) * h0 : h1;
        return h < span ? h : span;
    }

    int n_;
    T rtol_ = T(1e-6), atol_ = T(1e-9), h_max_ = 0;
    T t_ = 0, t_old_ = 0, h_ = 0, h_last_ = 0, err_old_ = T(1e-4);
    bool started_ = false, have_dense_ = false;
    T x_[N] = {}, x_old_[N] = {}, y_new_[N] = {}, y_tmp_[N] = {};
    T k1_[N] = {}, k1_old_[N] = {}, k2_[N] = {}, k3_[N] = {}, k4_[N] = {}, k5_[N] = {}, k6_[N] = {}, k7_[N] = {};
    T r_[5][N] = {};
    Dopri5Statistics stats_;
};

/// f(t, x, dx) = Api::rhs(params, x, u, dx) with u read from `u` at every call (hold it
/// constant over a segment, restart at a change: zero-order hold).
template <class Api, class T = double>
struct ModelRhs {
    const typename Api::template Params<T>* params;
    const T* u;
    void operator()(T, const T* x, T* dx) const noexcept { Api::rhs(*params, x, u, dx); }
};
template <class Api, class T>
ModelRhs<Api, T> model_rhs(const typename Api::template Params<T>& params, const T* u) noexcept {
    return {&params, u};
}

}  // namespace derive_runtime
