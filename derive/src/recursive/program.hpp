// A straight-line program: the language-neutral form of a generated function (inputs as
// symbols, temporaries in dependency order, outputs into arrays), with forward-mode
// differentiation (program_evaluator.hpp evaluates one in double precision).
#pragma once

#include <ginac/ginac.h>

#include <map>
#include <set>
#include <string>
#include <unordered_map>
#include <vector>

namespace derive {

struct ProgramStatement {
    GiNaC::symbol name;
    GiNaC::ex value;  // a sum of products of atoms (numbers, inputs, earlier temporaries)
    int section = -1;  // index into Program::sections() of the step that created it; −1: none
};

/// An output: array[index] = value (value is an atom: a number, an input or a temporary).
struct ProgramOutput {
    std::string array;
    unsigned index = 0;
    GiNaC::ex value;
};

/// Temporaries are created by let(): identical values share one temporary (hash-consing), so
/// common subexpressions are shared as they are built, in time linear in the program. Zeros
/// and ones vanish by GiNaC's own evaluation (0*x = 0, 1*x = x, x - x = 0), also across
/// temporaries: a sum whose terms cancel once a temporary holding a sum is written out
/// (c − (c − 1)) is bound as the shorter sum (1).
class Program {
public:
    /// `value` reduced to an atom: itself if it already is one (a number, a symbol, a number
    /// times a symbol, an integer power of a symbol), else a temporary holding it. Nested
    /// sums, products and function calls are bound level by level.
    GiNaC::ex let(const GiNaC::ex& value);
    /// A new temporary holding `value`, shared with nothing (a cut for forward_tangents).
    GiNaC::symbol copy(const GiNaC::ex& value);
    void output(const std::string& array, unsigned index, const GiNaC::ex& value);
    /// Names the step that the following statements belong to ("upper_arm (joint alpha):
    /// velocity"); a statement shared by a later step keeps the name of the first.
    void section(const std::string& name);
    const std::vector<std::string>& sections() const { return sections_; }

    const std::vector<ProgramStatement>& statements() const { return statements_; }
    const std::vector<ProgramOutput>& outputs() const { return outputs_; }
    /// The value bound to a temporary, or nullptr for an input symbol.
    const GiNaC::ex* value_of(const GiNaC::ex& symbol) const;

    /// Tangents of symbols (inputs and temporaries), by the program's own numbering.
    struct Tangents {
        std::vector<GiNaC::ex> of_statement;             // zero where none
        std::unordered_map<int, GiNaC::ex> of_input;      // by input id
    };
    /// Tangents of all temporaries for the seeds (input symbol → its tangent); temporaries in
    /// `frozen` are held constant. Only the first `upto` statements are differentiated (the
    /// program before earlier tangents were appended). New temporaries are appended.
    Tangents forward_tangents(const GiNaC::exmap& seeds, const std::set<GiNaC::ex, GiNaC::ex_is_less>& frozen = {},
                              std::size_t upto = static_cast<std::size_t>(-1));
    /// The tangent of an atom or small expression, given forward_tangents' result.
    GiNaC::ex tangent_of(const GiNaC::ex& e, const Tangents& tangents);

    /// The program without temporaries that no output needs.
    Program pruned() const;

private:
    using ExMap = std::unordered_map<GiNaC::ex, GiNaC::ex, std::hash<GiNaC::ex>, GiNaC::ex_is_equal>;
    GiNaC::ex atomize(const GiNaC::ex& e);
    GiNaC::ex folded(const GiNaC::ex& sum) const;
    std::vector<GiNaC::ex> in_stable_order(const GiNaC::ex& e);
    GiNaC::ex bind(const GiNaC::ex& value);
    GiNaC::symbol push(const GiNaC::ex& value);
    /// Id of a symbol: its statement's index for a temporary, −1, −2, ... for inputs.
    int id(const GiNaC::ex& symbol);
    const std::vector<std::pair<int, GiNaC::ex>>& dependencies(std::size_t statement);

    std::vector<ProgramStatement> statements_;
    std::vector<ProgramOutput> outputs_;
    std::vector<std::string> sections_;
    ExMap bound_;  // value → temporary
    std::unordered_map<GiNaC::ex, int, std::hash<GiNaC::ex>, GiNaC::ex_is_equal> ids_;
    int inputs_seen_ = 0;
    std::vector<std::vector<std::pair<int, GiNaC::ex>>> dependencies_;  // (id, symbol) each statement reads
};

/// True for what a program treats as an atom (see Program::let).
bool is_program_atom(const GiNaC::ex& e);

}  // namespace derive
