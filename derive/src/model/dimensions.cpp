// Dimension analysis of GiNaC expressions, and the symbols' dimensions of a model.
#include "model/dimensions.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "symbolic/printer.hpp"

namespace derive {

using GiNaC::ex;
using GiNaC::is_a;
using GiNaC::numeric;

std::string term_text(const ex& e) {
    std::string t = stable_print(e);  // the same text in every process
    return t.size() > 120 ? t.substr(0, 117) + "..." : t;
}

namespace {

DimensionOf known(const Dimension& d) { return {DimensionOf::Kind::known, d}; }
const DimensionOf free_number{DimensionOf::Kind::free, Dimension()};
const DimensionOf unknown{DimensionOf::Kind::unknown, Dimension()};

bool dimensional(const DimensionOf& d) { return d.kind == DimensionOf::Kind::known && !d.dimension.dimensionless(); }

/// A floating-point exponent as a small rational (x^0.5 is sqrt(x)), or nullopt.
std::optional<numeric> small_rational(const numeric& p) {
    if (p.is_rational()) return p;
    if (!p.is_real()) return std::nullopt;
    double v = p.to_double();
    for (int den = 1; den <= 12; ++den) {
        double n = std::round(v * den);
        if (std::abs(v * den - n) < 1e-12 && std::abs(n) < 1e6) return numeric(static_cast<long>(n), den);
    }
    return std::nullopt;
}

}  // namespace

/// One analysis: the memo, and whether operands go in a reproducible order. GiNaC orders them
/// by hashes that change from process to process, so which of two wrong terms a message names
/// would too: after an error the walk is repeated in the order of their printed text.
struct DimensionAnalysis::Walk {
    std::map<ex, DimensionOf, GiNaC::ex_is_less> memo;
    bool stable = false;

    std::vector<ex> operands(const ex& e) const {
        std::vector<ex> ops(e.begin(), e.end());
        if (stable) {
            std::vector<std::pair<std::string, ex>> keyed;
            for (const ex& o : ops) keyed.emplace_back(stable_print(o), o);
            std::stable_sort(keyed.begin(), keyed.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
            for (std::size_t i = 0; i < ops.size(); ++i) ops[i] = keyed[i].second;
        }
        return ops;
    }
};

template <class F>
auto DimensionAnalysis::reproducibly(F&& f) const {
    try {
        Walk fast;
        return f(fast);
    } catch (const DimensionError&) {
        Walk stable;
        stable.stable = true;
        return f(stable);
    }
}

DimensionOf DimensionAnalysis::of(const ex& e) const {
    return reproducibly([&](Walk& w) { return visit(e, w); });
}

DimensionOf DimensionAnalysis::visit(const ex& e, Walk& w) const {
    // Subexpressions are shared in GiNaC's trees: each is analysed once.
    auto it = w.memo.find(e);
    if (it != w.memo.end()) return it->second;
    DimensionOf d = visit_uncached(e, w);
    w.memo.emplace(e, d);
    return d;
}

DimensionOf DimensionAnalysis::visit_uncached(const ex& e, Walk& w) const {
    using Kind = DimensionOf::Kind;
    if (is_a<numeric>(e) || is_a<GiNaC::constant>(e)) return free_number;
    if (is_a<GiNaC::symbol>(e)) {
        auto it = symbols_.find(e);
        return it == symbols_.end() ? unknown : known(it->second);
    }
    if (is_a<GiNaC::add>(e)) {
        // The first term of known dimension is the reference; unknown and free terms adapt.
        std::optional<ex> reference;
        Dimension r;
        DimensionOf result = free_number;
        for (const ex& term : w.operands(e)) {
            DimensionOf t = visit(term, w);
            if (t.kind == Kind::unknown) result = unknown;
            if (t.kind != Kind::known) continue;
            if (!reference) {
                reference = term;
                r = t.dimension;
                continue;
            }
            if (t.dimension != r)
                throw DimensionError("the terms of " + term_text(e) + " do not agree: " + term_text(*reference) +
                                     " has dimension " + r.describe() + " but " + term_text(term) + " has " +
                                     t.dimension.describe());
        }
        return reference ? known(r) : result;
    }
    if (is_a<GiNaC::mul>(e)) {
        Dimension d;
        bool any_known = false, any_unknown = false;
        for (const ex& factor : w.operands(e)) {
            DimensionOf f = visit(factor, w);
            any_unknown = any_unknown || f.kind == Kind::unknown;
            if (f.kind == Kind::known) {
                d = d * f.dimension;
                any_known = true;
            }
        }
        if (any_unknown) return unknown;
        return any_known ? known(d) : free_number;
    }
    if (is_a<GiNaC::power>(e)) {
        DimensionOf base = visit(e.op(0), w);
        const ex& exponent = e.op(1);
        if (is_a<numeric>(exponent)) {
            if (base.kind != Kind::known || base.dimension.dimensionless()) return base;
            if (auto p = small_rational(GiNaC::ex_to<numeric>(exponent))) return known(base.dimension.pow(*p));
            throw DimensionError(term_text(e) + " raises a quantity of dimension " + base.dimension.describe() +
                                 " to a power that is not a rational number");
        }
        DimensionOf power = visit(exponent, w);
        if (dimensional(power))
            throw DimensionError("the exponent of " + term_text(e) + " has dimension " + power.dimension.describe() +
                                 " but must be dimensionless");
        if (dimensional(base))
            throw DimensionError(term_text(e) + " raises a quantity of dimension " + base.dimension.describe() +
                                 " to a power that is not a number: the base must be dimensionless");
        if (base.kind == Kind::unknown || power.kind == Kind::unknown) return unknown;
        return base.kind == Kind::free && power.kind == Kind::free ? free_number : known(Dimension());
    }
    if (is_a<GiNaC::function>(e)) {
        std::string name = GiNaC::ex_to<GiNaC::function>(e).get_name();
        std::vector<DimensionOf> args;
        for (const ex& a : e) args.push_back(visit(a, w));  // in argument order: atan2(y, x) is not symmetric
        // Functions that keep their argument's dimension, and sign-like ones that take any.
        if (args.size() == 1 && (name == "abs" || name == "conjugate" || name == "real_part" || name == "imag_part"))
            return args[0];
        bool all_free = true;
        for (const DimensionOf& a : args) all_free = all_free && a.kind == Kind::free;
        if (args.size() == 1 && (name == "csgn" || name == "step" || name == "sign"))
            return all_free ? free_number : known(Dimension());
        if (args.size() == 1 && dimensional(args[0]))
            throw DimensionError("the argument of " + term_text(e) + " has dimension " + args[0].dimension.describe() +
                                 " but must be dimensionless (an angle in rad, or a ratio)");
        // atan2(y, x) and the like: the arguments agree with each other.
        for (std::size_t i = 1; i < args.size(); ++i)
            if (args[i].kind == Kind::known && args[0].kind == Kind::known && args[i].dimension != args[0].dimension)
                throw DimensionError("the arguments of " + term_text(e) + " do not agree: " + args[0].dimension.describe() +
                                     " and " + args[i].dimension.describe());
        return all_free ? free_number : known(Dimension());
    }
    return unknown;  // no other kind of expression comes from a model file
}

void DimensionAnalysis::expect(const ex& e, const std::optional<Dimension>& want, const SourcePos& pos,
                               const std::string& what) const {
    try {
        reproducibly([&](Walk& w) {
            if (!want) {
                visit(e, w);
                return 0;
            }
            // Term by term, so that the message names the term that is wrong, not only the sum.
            for (const ex& t : is_a<GiNaC::add>(e) ? w.operands(e) : std::vector<ex>{e}) {
                DimensionOf d = visit(t, w);
                if (d.kind == DimensionOf::Kind::known && d.dimension != *want)
                    throw DimensionError("term " + term_text(t) + " has dimension " + d.dimension.describe() + " but " +
                                         want->describe() + " was expected");
            }
            return 0;
        });
    } catch (const DimensionError& err) {
        throw InputError(pos, what + ": " + err.what());
    }
}

DimensionAnalysis dimension_analysis(const Model& model) {
    DimensionAnalysis a;
    for (const Coordinate& c : model.coordinates) {
        if (!c.dimension) continue;
        a.set(c.q, *c.dimension);
        a.set(c.dq, *c.dimension / Dimension::time());
        a.set(c.ddq, *c.dimension / Dimension::time().pow(2));
    }
    for (const Parameter& p : model.parameters) a.set(p.symbol, p.dimension);
    for (const Input& u : model.inputs)
        if (u.dimension) a.set(u.symbol, *u.dimension);
    return a;
}

std::optional<Dimension> generalized_force_dimension(const Model& model, std::size_t i) {
    const auto& d = model.coordinates.at(i).dimension;
    if (!d) return std::nullopt;
    return Dimension::energy() / *d;
}

}  // namespace derive
