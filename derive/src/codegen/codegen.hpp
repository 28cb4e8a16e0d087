// The generated code: the embedding API of a model, in C++ or C (see README, "Generated code").
#pragma once

#include <string>
#include <vector>

#include "codegen/linear_solve.hpp"
#include "mechanics/mechanics.hpp"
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

/// The header text for `model`: byte-identical for the same model, whatever the process,
/// working folder, locale or order of declarations in the model file.
GeneratedHeader generate_header(const Model& model, const Mechanics& mech, const GenerateOptions& options);

/// Above this many coordinates the recursive header builds forward dynamics, C and the
/// Jacobian from loops over generated pieces instead of unrolling them (compile time).
inline constexpr std::size_t recursive_unrolled_limit = 8;

/// The header of a tree-form model from its recursive formulation (no symbolic M, C, G):
/// cost polynomial in the number of joints.
GeneratedHeader generate_recursive_header(const Model& model, const GenerateOptions& options);

/// The solve method chosen when the user does not choose: by measurement (bench/), the
/// closed form for nq ≤ 3, LDLᵀ above.
SolveMethod default_solve_method(std::size_t nq);

}  // namespace derive
