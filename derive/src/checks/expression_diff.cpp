// Canonical differences and the terms found on one side only.
#include "checks/expression_diff.hpp"

#include <algorithm>
#include <sstream>

#include "symbolic/printer.hpp"

namespace derive {

using GiNaC::ex;
using GiNaC::matrix;

namespace {

std::string prefix(const matrix& m, unsigned i, unsigned j) {
    if (m.rows() == 1 && m.cols() == 1) return "";
    if (m.cols() == 1) return "[" + std::to_string(i) + "] ";
    return "[" + std::to_string(i) + "," + std::to_string(j) + "] ";
}

// Terms of x not matched by an equal term of y (as multisets).
std::vector<ex> unmatched(const std::vector<ex>& x, std::vector<ex> y) {
    std::vector<ex> out;
    for (const ex& t : x) {
        auto it = std::find_if(y.begin(), y.end(), [&](const ex& u) { return (t - u).is_zero(); });
        if (it == y.end()) {
            out.push_back(t);
        } else {
            y.erase(it);
        }
    }
    return out;
}

// Pairs t and −t·sin²q (or −t·cos²q) read better as one term t·cos²q (t·sin²q).
std::vector<ex> merge_pythagorean(const TrigCanonical& trig, std::vector<ex> terms) {
    for (const ex& q : trig.angle_symbols()) {
        const ex s2 = GiNaC::pow(GiNaC::sin(q), 2), c2 = GiNaC::pow(GiNaC::cos(q), 2);
        for (bool merged = true; merged;) {
            merged = false;
            for (std::size_t i = 0; i < terms.size() && !merged; ++i)
                for (std::size_t j = 0; j < terms.size() && !merged; ++j) {
                    if (i == j) continue;
                    for (const auto& [square, other] : {std::pair<ex, ex>{s2, c2}, std::pair<ex, ex>{c2, s2}})
                        if ((terms[j] + terms[i] * square).expand().is_zero()) {
                            terms[i] = terms[i] * other;
                            terms.erase(terms.begin() + static_cast<std::ptrdiff_t>(j));
                            merged = true;
                            break;
                        }
                }
        }
    }
    return terms;
}

ex sum_of(const std::vector<ex>& terms) {
    ex s = 0;
    for (const ex& t : terms) s += t;
    return s;
}

}  // namespace

TermDiff compare_terms(const TrigCanonical& trig, const matrix& a, const matrix& b) {
    TermDiff d;
    if (a.rows() != b.rows() || a.cols() != b.cols()) {
        d.difference = "shapes differ: " + std::to_string(a.rows()) + "x" + std::to_string(a.cols()) + " against " +
                       std::to_string(b.rows()) + "x" + std::to_string(b.cols());
        d.only_in_a.push_back(format_matrix(a));
        d.only_in_b.push_back(format_matrix(b));
        return d;
    }
    matrix diff(a.rows(), a.cols());
    d.equal = true;
    for (unsigned i = 0; i < a.rows(); ++i)
        for (unsigned j = 0; j < a.cols(); ++j) {
            diff(i, j) = trig.simplest(a(i, j) - b(i, j));
            if (!trig.is_zero(diff(i, j))) d.equal = false;
            diff(i, j) = sum_of(merge_pythagorean(trig, terms_of(diff(i, j))));
        }
    d.difference = d.equal ? "0" : format_matrix(diff);
    if (d.equal) return d;
    for (unsigned i = 0; i < a.rows(); ++i)
        for (unsigned j = 0; j < a.cols(); ++j) {
            if (diff(i, j).is_zero()) continue;
            // Both normal forms are canonical; report in the one where fewer terms differ.
            std::vector<ex> best_a, best_b;
            bool first = true;
            for (bool in_cos : {false, true}) {
                auto form = [&](const ex& e) { return in_cos ? trig.canonical_in_cos(e) : trig.canonical(e); };
                std::vector<ex> ta = terms_of(form(a(i, j))), tb = terms_of(form(b(i, j)));
                std::vector<ex> ua = unmatched(ta, tb), ub = unmatched(tb, ta);
                if (first || ua.size() + ub.size() < best_a.size() + best_b.size()) {
                    best_a = ua;
                    best_b = ub;
                    first = false;
                }
            }
            // Sorted by text: GiNaC's own term order changes from process to process.
            auto listed = [&](const std::vector<ex>& terms, std::vector<std::string>& out) {
                std::vector<std::string> texts;
                for (const ex& t : merge_pythagorean(trig, terms)) texts.push_back(format_expression(t));
                std::sort(texts.begin(), texts.end());
                for (const auto& t : texts) out.push_back(prefix(a, i, j) + t);
            };
            listed(best_a, d.only_in_a);
            listed(best_b, d.only_in_b);
        }
    return d;
}

}  // namespace derive
