// What code generation takes and gives, whatever the formulation: options, the files' text, operation counts.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "codegen/linear_solve.hpp"
#include "codegen/op_count.hpp"

namespace derive {

/// The language of the generated files: a C++17 header, or a C99 header and source.
enum class Language { cpp, c };

struct GenerateOptions {
    bool cse = true;                                  // off: every output printed in full
    SolveMethod solve = SolveMethod::closed_form;     // how forward dynamics solves M ddq = b
    std::string source_name;                          // the model file's name, for the first line
    std::string name_space;                           // namespace and file name; empty: the model's name
    Language language = Language::cpp;
};

struct FunctionStats {
    std::string function;
    OpCount before, after;  // emitted without CSE, and as emitted
};

struct GeneratedHeader {
    std::string file_name;  // <model name>.hpp (C: <model name>.h)
    std::string text;
    std::string source_file_name, source_text;  // C only: <model name>.c
    std::vector<FunctionStats> stats;
};

/// The solve method chosen when the user does not choose: by measurement (bench/), the
/// closed form for nq ≤ 3, LDLᵀ above.
inline SolveMethod default_solve_method(std::size_t nq) { return nq <= 3 ? SolveMethod::closed_form : SolveMethod::ldlt; }

}  // namespace derive
