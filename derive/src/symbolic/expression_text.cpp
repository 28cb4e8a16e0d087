// Expressions and matrices as one-line text, in the printer's stable term order.
#include "symbolic/expression_text.hpp"

#include <cstdio>

#include "symbolic/printer.hpp"

namespace derive {

using GiNaC::ex;
using GiNaC::matrix;

std::string format_expression(const ex& e) { return stable_print(e); }

std::string format_matrix(const matrix& m) {
    if (m.rows() == 1 && m.cols() == 1) return format_expression(m(0, 0));
    std::string out = "[";
    for (unsigned i = 0; i < m.rows(); ++i) {
        if (i) out += ", ";
        if (m.cols() == 1) {
            out += format_expression(m(i, 0));
            continue;
        }
        out += "[";
        for (unsigned j = 0; j < m.cols(); ++j) out += (j ? ", " : "") + format_expression(m(i, j));
        out += "]";
    }
    return out + "]";
}

std::string format_number(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.6g", v);
    return buf;
}

}  // namespace derive
