// C++ statements from a program, printed through the reproducible printer.
#include "program_codegen.hpp"

#include <stdexcept>

#include "printer.hpp"

namespace derive {

using GiNaC::ex;

namespace {

void note_reads(const ex& e, const InputSlots& inputs, EmittedProgram& out) {
    if (GiNaC::is_a<GiNaC::symbol>(e)) {
        auto it = inputs.find(e);
        if (it != inputs.end()) out.arguments_read.insert(it->second.argument);
        return;
    }
    if (GiNaC::is_a<GiNaC::function>(e)) out.functions.insert(GiNaC::ex_to<GiNaC::function>(e).get_name());
    if (GiNaC::is_a<GiNaC::power>(e) && !(GiNaC::is_a<GiNaC::numeric>(e.op(1)) && GiNaC::ex_to<GiNaC::numeric>(e.op(1)).is_integer()))
        out.functions.insert(e.op(1).is_equal(GiNaC::numeric(1, 2)) ? "sqrt" : "pow");
    for (std::size_t i = 0; i < e.nops(); ++i) note_reads(e.op(i), inputs, out);
}

}  // namespace

EmittedProgram emit_cpp_program(const Program& program, const InputSlots& inputs,
                                const std::function<std::string(const ProgramOutput&)>& lvalue) {
    EmittedProgram out;
    std::unordered_map<ex, std::string, std::hash<GiNaC::ex>, GiNaC::ex_is_equal> temporaries;
    PrintStyle style;
    style.syntax = Syntax::cpp;
    style.symbol_name = [&](const GiNaC::symbol& s) -> std::string {
        auto it = inputs.find(s);
        if (it != inputs.end()) return it->second.text;
        auto t = temporaries.find(s);
        if (t != temporaries.end()) return t->second;
        throw std::logic_error("emit_cpp_program: symbol " + s.get_name() + " is neither an input nor a temporary");
    };
    for (const auto& st : program.statements()) {
        std::string name = "t" + std::to_string(temporaries.size());
        out.lines.push_back("const T " + name + " = " + print_expression(st.value, style) + ";");
        out.ops += count_operations(st.value);
        note_reads(st.value, inputs, out);
        temporaries.emplace(st.name, name);
    }
    for (const auto& o : program.outputs()) {
        out.lines.push_back(lvalue(o) + " = " + print_expression(o.value, style) + ";");
        out.ops += count_operations(o.value);
        note_reads(o.value, inputs, out);
    }
    return out;
}

}  // namespace derive
