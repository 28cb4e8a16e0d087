// Evaluates a straight-line program in double precision, for the structural checks of large models.
#pragma once

#include <ginac/ginac.h>

#include <unordered_map>
#include <vector>

#include "recursive/program.hpp"

namespace derive {

/// Evaluates a program in double precision, for the structural checks of large models.
class ProgramEvaluator {
public:
    ProgramEvaluator(const Program& program, const std::vector<GiNaC::ex>& inputs);
    /// Output values in the program's output order, for these input values.
    std::vector<double> run(const std::vector<double>& inputs) const;

private:
    struct Op {
        enum Kind { slot, constant, add, mul, powi, powr, sin, cos, tan, sqrt, exp, log, abs } kind;
        double value = 0;  // constant, or the exponent of powi
        int arg = 0;       // slot index, or operand count of add/mul
    };
    void compile(const GiNaC::ex& e, std::vector<Op>& code);
    double eval(const std::vector<Op>& code, const std::vector<double>& slots) const;

    std::unordered_map<GiNaC::ex, int, std::hash<GiNaC::ex>, GiNaC::ex_is_equal> slot_of_;
    std::size_t ninputs_ = 0;
    std::vector<std::vector<Op>> statement_code_, output_code_;
};

}  // namespace derive
