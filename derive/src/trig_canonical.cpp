// Canonical trigonometric form: substitute sᵢ, cᵢ, expand, reduce modulo sᵢ² + cᵢ² − 1.
#include "trig_canonical.hpp"

namespace derive {

using GiNaC::ex;

TrigCanonical::TrigCanonical(const std::vector<GiNaC::symbol>& angles) {
    for (const auto& q : angles) {
        GiNaC::symbol s("sin(" + q.get_name() + ")"), c("cos(" + q.get_name() + ")");
        angles_.push_back({q, s, c});
    }
}

// sin and cos of an argument, as polynomials in the sᵢ, cᵢ where the argument allows it.
std::pair<ex, ex> TrigCanonical::sin_cos_of(const ex& arg) const {
    ex a = arg.expand();
    if (GiNaC::is_a<GiNaC::add>(a)) {
        ex first = a.op(0), rest = a - a.op(0);
        auto [s1, c1] = sin_cos_of(first);
        auto [s2, c2] = sin_cos_of(rest);
        return {s1 * c2 + c1 * s2, c1 * c2 - s1 * s2};
    }
    for (const auto& angle : angles_) {
        if (a.is_equal(angle.q)) return {angle.s, angle.c};
        if (GiNaC::is_a<GiNaC::mul>(a) && a.nops() == 2 && a.has(angle.q)) {
            ex n = a.coeff(angle.q, 1);
            if (GiNaC::is_a<GiNaC::numeric>(n) && GiNaC::ex_to<GiNaC::numeric>(n).is_integer() &&
                (n * angle.q - a).is_zero()) {
                long k = GiNaC::ex_to<GiNaC::numeric>(n).to_long();
                if (k < 0) {
                    auto [s, c] = sin_cos_of(-a);
                    return {-s, c};
                }
                if (k <= 12) {
                    ex s = angle.s, c = angle.c;
                    for (long i = 1; i < k; ++i) {
                        ex s_next = s * angle.c + c * angle.s;
                        c = c * angle.c - s * angle.s;
                        s = s_next;
                    }
                    return {s, c};
                }
            }
        }
    }
    return {GiNaC::sin(a), GiNaC::cos(a)};
}

ex TrigCanonical::to_polynomial(const ex& e) const {
    if (GiNaC::is_the_function<GiNaC::sin_SERIAL>(e)) return sin_cos_of(to_polynomial(e.op(0))).first;
    if (GiNaC::is_the_function<GiNaC::cos_SERIAL>(e)) return sin_cos_of(to_polynomial(e.op(0))).second;
    if (GiNaC::is_the_function<GiNaC::tan_SERIAL>(e)) {
        auto [s, c] = sin_cos_of(to_polynomial(e.op(0)));
        return s / c;
    }
    if (e.nops() == 0) return e;
    struct Recurse : GiNaC::map_function {
        const TrigCanonical& self;
        explicit Recurse(const TrigCanonical& t) : self(t) {}
        ex operator()(const ex& x) override { return self.to_polynomial(x); }
    } recurse(*this);
    return e.map(recurse);
}

ex TrigCanonical::from_polynomial(const ex& e) const {
    GiNaC::exmap back;
    for (const auto& a : angles_) {
        back[a.s] = GiNaC::sin(a.q);
        back[a.c] = GiNaC::cos(a.q);
    }
    return e.subs(back);
}

ex TrigCanonical::reduce(const ex& poly, bool reduce_cos) const {
    ex p = poly.expand();
    for (const auto& a : angles_) {
        const GiNaC::symbol& high = reduce_cos ? a.c : a.s;
        const GiNaC::symbol& other = reduce_cos ? a.s : a.c;
        int degree = p.degree(high);
        if (degree < 2) continue;
        ex out = 0;
        for (int k = 0; k <= degree; ++k)
            out += p.coeff(high, k) * GiNaC::pow(high, k % 2) * GiNaC::pow(1 - GiNaC::pow(other, 2), k / 2);
        p = out.expand();
    }
    return p;
}

namespace {
// True if some power has a negative exponent over a non-numeric base: a rational function.
bool has_symbolic_denominator(const ex& e) {
    if (GiNaC::is_a<GiNaC::power>(e)) {
        ex n = e.op(1);
        if (!GiNaC::is_a<GiNaC::numeric>(n) || !GiNaC::ex_to<GiNaC::numeric>(n).is_pos_integer()) return true;
    }
    for (std::size_t i = 0; i < e.nops(); ++i)
        if (has_symbolic_denominator(e.op(i))) return true;
    return false;
}
}  // namespace

ex TrigCanonical::normal_form(const ex& e, bool reduce_cos) const {
    ex p = to_polynomial(e);
    // Polynomials (all the mechanics quantities) skip GiNaC's costly normal().
    if (!has_symbolic_denominator(p)) return from_polynomial(reduce(p, reduce_cos));
    ex num_den = GiNaC::normal(p).numer_denom();
    ex num = reduce(num_den.op(0), reduce_cos), den = reduce(num_den.op(1), reduce_cos);
    if (GiNaC::is_a<GiNaC::numeric>(den)) return from_polynomial((num / den).expand());
    return from_polynomial(num) / from_polynomial(den);
}

ex TrigCanonical::canonical(const ex& e) const { return normal_form(e, true); }
ex TrigCanonical::canonical_in_cos(const ex& e) const { return normal_form(e, false); }

ex TrigCanonical::simplest(const ex& e) const {
    ex a = canonical(e), b = canonical_in_cos(e);
    return term_count(b) < term_count(a) ? b : a;
}

bool TrigCanonical::is_zero(const ex& e) const {
    ex p = to_polynomial(e);
    ex num = has_symbolic_denominator(p) ? GiNaC::normal(p).numer() : p;
    return reduce(num, true).is_zero();
}

GiNaC::matrix TrigCanonical::canonical(const GiNaC::matrix& m) const {
    GiNaC::matrix r(m.rows(), m.cols());
    for (unsigned i = 0; i < m.rows(); ++i)
        for (unsigned j = 0; j < m.cols(); ++j) r(i, j) = canonical(m(i, j));
    return r;
}

GiNaC::matrix TrigCanonical::simplest(const GiNaC::matrix& m) const {
    GiNaC::matrix r(m.rows(), m.cols());
    for (unsigned i = 0; i < m.rows(); ++i)
        for (unsigned j = 0; j < m.cols(); ++j) r(i, j) = simplest(m(i, j));
    return r;
}

std::vector<ex> TrigCanonical::angle_symbols() const {
    std::vector<ex> out;
    for (const auto& a : angles_) out.push_back(a.q);
    return out;
}

std::size_t term_count(const ex& e) {
    if (e.is_zero()) return 0;
    return GiNaC::is_a<GiNaC::add>(e) ? e.nops() : 1;
}

std::vector<ex> terms_of(const ex& e) {
    std::vector<ex> out;
    if (e.is_zero()) return out;
    if (GiNaC::is_a<GiNaC::add>(e)) {
        for (std::size_t i = 0; i < e.nops(); ++i) out.push_back(e.op(i));
    } else {
        out.push_back(e);
    }
    return out;
}

}  // namespace derive
