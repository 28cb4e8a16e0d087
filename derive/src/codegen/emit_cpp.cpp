// The C++ emitter: a header-only, templated, dependency-free <name>.hpp.
#include <sstream>

#include "codegen/emitters.hpp"

namespace derive {
namespace {

std::string signature(const FunctionCode& f) {
    std::string s = std::string(f.returns_scalar ? "T " : "void ") + f.name + "(";
    for (std::size_t i = 0; i < f.arguments.size(); ++i) {
        const Argument& a = f.arguments[i];
        s += i ? ", " : "";
        s += a.kind == Argument::Kind::parameters ? "const Params<T>& " : a.kind == Argument::Kind::input ? "const T* " : "T* ";
        s += a.name;
    }
    return s + ")";
}

void function(std::ostringstream& out, const FunctionCode& f) {
    out << f.doc << "template <class T>\nDERIVE_HOST_DEVICE inline " << signature(f) << " noexcept {\n";
    if (!f.loops.empty()) {
        for (const auto& l : f.loops) out << "    " << expand_loops(l, "T(", "T", "detail::", "") << "\n";
        out << "}\n\n";
        return;
    }
    for (const auto& fn : f.functions_called()) out << "    using std::" << fn << ";\n";
    std::set<std::string> used = f.arguments_used();
    for (const auto& a : f.arguments)
        if (!used.count(a.name)) out << "    static_cast<void>(" << a.name << ");\n";
    for (const auto& l : body_lines(f, {Syntax::cpp, "const T ", "."})) out << "    " << l << "\n";
    out << "}\n\n";
}

void names(std::ostringstream& out, const char* what, const std::vector<std::string>& list) {
    out << "/// Names of the " << what << ", in array order, followed by nullptr.\n";
    out << "constexpr const char* " << what << "_names[] = {";
    for (const auto& s : list) out << "\"" << s << "\", ";
    out << "nullptr};\n";
}

}  // namespace

std::string emit_cpp(const ModelCode& code) {
    const Model& model = *code.model;
    std::ostringstream out;
    out << model_comment(code, "Params", true);
    out << "#pragma once\n\n#include <cmath>\n\n"
           "// Every function is usable in CUDA device code: nvcc defines __CUDACC__ (define\n"
           "// DERIVE_HOST_DEVICE yourself to override).\n"
           "#ifndef DERIVE_HOST_DEVICE\n#ifdef __CUDACC__\n#define DERIVE_HOST_DEVICE __host__ __device__\n#else\n"
           "#define DERIVE_HOST_DEVICE\n#endif\n#endif\n\n";
    out << "namespace " << code.name << " {\n\n";
    out << "constexpr int nq = " << model.nq() << ";\nconstexpr int nu = " << model.nu() << ";\nconstexpr int nx = 2 * nq;\n"
        << "constexpr int np = " << model.parameters.size() << ";\n\n";
    std::vector<std::string> coords, inputs, params;
    for (const auto& c : model.coordinates) coords.push_back(c.name);
    for (const auto& u : model.inputs) inputs.push_back(u.name);
    for (const auto& p : model.parameters) params.push_back(p.name);
    names(out, "coordinate", coords);
    names(out, "input", inputs);
    names(out, "parameter", params);
    out << "\n/// The model's parameters; the defaults are the model file's values.\ntemplate <class T>\nstruct Params {\n";
    for (const auto& p : model.parameters) {
        out << "    T " << p.name << " = T(" << double_literal(p.value) << ");  ///< [" << p.unit << "]";
        if (!p.description.empty()) out << " " << p.description;
        out << "\n";
    }
    out << "};\n\n/// Parameter number i (in parameter_names order), or nullptr.\ntemplate <class T>\n"
           "DERIVE_HOST_DEVICE inline T* parameter(Params<T>& p, int i) noexcept {\n    switch (i) {\n";
    for (std::size_t i = 0; i < model.parameters.size(); ++i) out << "        case " << i << ": return &p." << model.parameters[i].name << ";\n";
    out << "        default: return nullptr;\n    }\n}\n\n";

    bool in_detail = false;
    for (const auto& f : code.functions) {
        if (f.helper && !in_detail) {
            out << "namespace detail {\n\n" << code.tables_doc;
            for (const auto& t : code.tables) {
                out << "constexpr int " << t.name << "[" << t.extent << "] = {";
                for (int v : t.values) out << v << ", ";
                out << "};\n";
            }
            out << "\n";
        }
        if (!f.helper && in_detail) out << "}  // namespace detail\n\n";
        in_detail = f.helper;
        function(out, f);
    }
    out << "}  // namespace " << code.name << "\n";
    return out.str();
}

}  // namespace derive
