// Prints a straight-line program as the body of a C++ function: one statement a temporary.
#pragma once

#include <functional>
#include <map>
#include <set>
#include <string>
#include <unordered_map>

#include "op_count.hpp"
#include "program.hpp"

namespace derive {

/// How the function reads one input symbol: its text ("q[0]", "p.m1") and the argument it
/// comes from ("q", "p"), so that unused arguments are known without looking at text.
struct InputSlot {
    std::string text, argument;
};
using InputSlots = std::unordered_map<GiNaC::ex, InputSlot, std::hash<GiNaC::ex>, GiNaC::ex_is_equal>;

struct EmittedProgram {
    std::vector<std::string> lines;      // without indentation
    OpCount ops;                         // of the statements and outputs, as printed
    std::set<std::string> arguments_read;
    std::set<std::string> functions;     // sin, cos, ... called
};

/// Temporaries become `const T t<k> = ...;` in program order; outputs are written by
/// `lvalue(output)` (e.g. "M[3]"). Every symbol must be an input slot or a temporary.
EmittedProgram emit_cpp_program(const Program& program, const InputSlots& inputs,
                                const std::function<std::string(const ProgramOutput&)>& lvalue);

}  // namespace derive
