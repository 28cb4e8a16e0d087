// Printing expressions as presentation MathML, in the reproducible operand order of the text printers.
#pragma once

#include <ginac/ginac.h>

#include <map>
#include <string>
#include <vector>

namespace derive {

/// MathML of GiNaC expressions: operands in the order of the text printers (stable_print),
/// negative terms as subtractions, negative powers as fractions, x^(1/2) as a root, and chosen
/// terms of a sum marked (the differing ones of a check).
class MathMLPrinter {
public:
    /// `names`: the MathML of particular symbols by GiNaC name (say a rate with a dot over its
    /// coordinate); every other symbol is printed as mathml_symbol(its name).
    explicit MathMLPrinter(std::map<std::string, std::string> names = {});

    std::string expression(const GiNaC::ex& e) const;

    /// A sum printed term by term; `marked[i]` says whether terms[i] gets class `mark_class`.
    /// `stacked`: one term a row, for sums too long for a column (with more than two terms).
    std::string sum(const std::vector<GiNaC::ex>& terms, const std::vector<bool>& marked, const std::string& mark_class,
                    bool stacked = false) const;

    /// The entries in brackets (a 1×1 matrix is its entry); `stacked`: each entry's terms one a row.
    std::string matrix(const GiNaC::matrix& m, bool stacked = false) const;

    /// A matrix of MathML cells in brackets; a 1×1 one is its entry.
    static std::string table(const std::vector<std::vector<std::string>>& cells);

private:
    // level: 0 anywhere, 1 a term of a sum (no leading sign), 2 a factor, 3 a power's base.
    std::string print(const GiNaC::ex& e, int level) const;

    std::map<std::string, std::string> names_;
};

}  // namespace derive
