// Assembles the generated header from CSE'd statement blocks, one function at a time.
#include "codegen.hpp"

#include <cctype>
#include <map>
#include <set>
#include <sstream>

#include "cse.hpp"
#include "model.hpp"
#include "printer.hpp"
#include "program_codegen.hpp"
#include "recursive_dynamics.hpp"

#ifndef DERIVE_VERSION
#define DERIVE_VERSION "0.0.0"
#endif

namespace derive {
namespace {

using GiNaC::ex;
using GiNaC::matrix;
using GiNaC::symbol;

/// An output of a block: "M[3] = ..." or a local "const T m_0_1 = ...".
struct Target {
    std::string lvalue;
    ex value;
};

/// Model symbols renamed to what the generated code reads: q[i], dq[i], p.name, u[k].
class CodeNames {
public:
    CodeNames(const Model& model, bool state_vector) {
        const std::size_t n = model.nq();
        for (std::size_t i = 0; i < n; ++i) {
            const auto& c = model.coordinates[i];
            std::string k = std::to_string(i);
            map_[c.q] = symbol(state_vector ? "x[" + k + "]" : "q[" + k + "]");
            map_[c.dq] = symbol(state_vector ? "x[" + std::to_string(n + i) + "]" : "dq[" + k + "]");
            map_[c.ddq] = symbol("ddq[" + k + "]");
        }
        for (const auto& p : model.parameters) map_[p.symbol] = symbol("p." + p.name);
        for (std::size_t k = 0; k < model.inputs.size(); ++k) map_[model.inputs[k].symbol] = symbol("u[" + std::to_string(k) + "]");
    }
    ex operator()(const ex& e) const { return e.subs(map_); }

private:
    GiNaC::exmap map_;
};

OpCount program_ops(const Program& program) {
    OpCount ops;
    for (const auto& st : program.statements()) ops += count_operations(st.value);
    for (const auto& o : program.outputs()) ops += count_operations(o.value);
    return ops;
}

// Text from the model file as comment lines: a newline cannot end the comment, and a
// trailing backslash cannot continue it onto the next line.
std::string comment_lines(const std::string& text) {
    std::string out, line;
    auto flush = [&]() {
        while (!line.empty() && (line.back() == '\\' || line.back() == ' ' || line.back() == '\r')) line.pop_back();
        out += "// " + line + "\n";
        line.clear();
    };
    for (char c : text) {
        if (c == '\n') flush();
        else line += c;
    }
    flush();
    return out;
}

std::string cpp(const ex& e) {
    PrintStyle style;
    style.syntax = Syntax::cpp;
    return print_expression(e, style);
}

/// A function body under construction, with the operation counts of what it emits.
class Body {
public:
    explicit Body(bool cse) : cse_(cse) {}

    /// Emits `early` targets, then the `middle` statements (which define symbols), then the
    /// `late` targets. With CSE all targets share temporaries; those that need a symbol
    /// defined in `middle` are emitted after it.
    void block(const std::vector<Target>& early, const std::vector<Statement>& middle = {}, const std::vector<Target>& late = {}) {
        // Expanded, so that no sum sits inside a product: GiNaC normalizes the sign of such a
        // sum by its first term, and its term order changes from process to process.
        std::vector<ex> values;
        for (const auto& t : early) values.push_back(GiNaC::expand(t.value));
        for (const auto& t : late) values.push_back(GiNaC::expand(t.value));
        for (const ex& v : values) before_ += count_operations(v);
        std::set<ex, GiNaC::ex_is_less> defined_late;
        for (const auto& s : middle) defined_late.insert(s.first);
        if (!cse_) {
            for (std::size_t i = 0; i < early.size(); ++i) assign(early[i].lvalue, values[i]);
            plain(middle);
            for (std::size_t i = 0; i < late.size(); ++i) assign(late[i].lvalue, values[early.size() + i]);
            return;
        }
        CseResult r = eliminate_common_subexpressions(values, "t" + std::to_string(blocks_++) + "_");
        auto is_late = [&](const ex& v) {
            for (const ex& s : defined_late)
                if (v.has(s)) return true;
            return false;
        };
        std::vector<Assignment> late_temps;
        for (const auto& a : r.temporaries) {
            if (is_late(a.value)) {
                late_temps.push_back(a);
                defined_late.insert(a.name);
                continue;
            }
            assign("const T " + a.name.get_name(), a.value);
        }
        for (std::size_t i = 0; i < early.size(); ++i) assign(early[i].lvalue, r.outputs[i]);
        plain(middle);
        for (const auto& a : late_temps) assign("const T " + a.name.get_name(), a.value);
        for (std::size_t i = 0; i < late.size(); ++i) assign(late[i].lvalue, r.outputs[early.size() + i]);
    }

    /// Straight-line statements that need no CSE (solves over already computed locals); they
    /// count the same with and without optimization.
    void plain(const std::vector<Statement>& statements) {
        for (const auto& s : statements) {
            before_ += count_operations(s.second);
            assign("const T " + s.first.get_name(), s.second);
        }
    }

    void line(const std::string& text) { lines_.push_back(text); }
    const OpCount& before() const { return before_; }
    const OpCount& after() const { return after_; }

    std::string text() const {
        std::string out;
        for (const auto& l : lines_) out += "    " + l + "\n";
        return out;
    }

private:
    void assign(const std::string& lvalue, const ex& value) {
        after_ += count_operations(value);
        line(lvalue + " = " + cpp(value) + ";");
    }

    bool cse_;
    int blocks_ = 0;
    std::vector<std::string> lines_;
    OpCount before_, after_;
};

/// Collects the functions of the header and their statistics.
class HeaderWriter {
public:
    HeaderWriter(const Model& model, const Mechanics* mech, const GenerateOptions& options)
        : model_(model), mech_(mech ? *mech : no_mechanics()), recursive_(!mech), options_(options),
          n_(static_cast<unsigned>(model.nq())), ns_(options.name_space.empty() ? model.name : options.name_space) {}

    GeneratedHeader write() {
        GeneratedHeader h;
        h.file_name = ns_ + ".hpp";
        std::ostringstream out;
        preamble(out);
        if (recursive_) {
            write_recursive(out);
            out << "}  // namespace " << ns_ << "\n";
            h.text = out.str();
            h.stats = stats_;
            return h;
        }
        mass_matrix(out);
        coriolis_matrix(out);
        gravity(out);
        forward_dynamics(out);
        inverse_dynamics(out);
        energies(out);
        rhs(out);
        rhs_jacobian(out);
        out << "}  // namespace " << ns_ << "\n";
        h.text = out.str();
        h.stats = stats_;
        return h;
    }

private:
    static const Mechanics& no_mechanics() {
        static const Mechanics none;
        return none;
    }

    // Inputs of a function: coordinates as q[i], dq[i], ddq[i] (or x[i], x[nq + i] for the
    // state vector), parameters as p.name, inputs as u[k].
    InputSlots input_slots(bool state_vector) const {
        InputSlots s;
        for (unsigned i = 0; i < n_; ++i) {
            const auto& c = model_.coordinates[i];
            std::string k = std::to_string(i);
            s[c.q] = state_vector ? InputSlot{"x[" + k + "]", "x"} : InputSlot{"q[" + k + "]", "q"};
            s[c.dq] = state_vector ? InputSlot{"x[" + std::to_string(n_ + i) + "]", "x"} : InputSlot{"dq[" + k + "]", "dq"};
            s[c.ddq] = InputSlot{"ddq[" + k + "]", "ddq"};
        }
        for (const auto& p : model_.parameters) s[p.symbol] = InputSlot{"p." + p.name, "p"};
        for (std::size_t k = 0; k < model_.inputs.size(); ++k) s[model_.inputs[k].symbol] = InputSlot{"u[" + std::to_string(k) + "]", "u"};
        std::vector<GiNaC::symbol> d = direction_symbols(model_);
        for (unsigned i = 0; i < n_; ++i) {
            s[d[i]] = InputSlot{"sq[" + std::to_string(i) + "]", "sq"};
            s[d[n_ + i]] = InputSlot{"sdq[" + std::to_string(i) + "]", "sdq"};
        }
        return s;
    }

    void from_program(std::ostringstream& out, DynamicsFunction f, const std::string& signature, const std::string& doc,
                      const std::vector<std::string>& params, bool state_vector = false) {
        emit_program(out, recursive_program(model_, f), signature, doc, params, state_vector);
    }

    void emit_program(std::ostringstream& out, const Program& program, const std::string& signature, const std::string& doc,
                      const std::vector<std::string>& params, bool state_vector = false) {
        auto lvalue = [](const ProgramOutput& o) {
            return o.array == "energy" ? std::string("const T energy") : o.array + "[" + std::to_string(o.index) + "]";
        };
        EmittedProgram e = emit_cpp_program(program, input_slots(state_vector), lvalue);
        out << doc << "template <class T>\ninline " << signature << " noexcept {\n";
        for (const auto& fn : e.functions) out << "    using std::" << fn << ";\n";
        for (const auto& p : params)
            if (!e.arguments_read.count(p)) out << "    static_cast<void>(" << p << ");\n";
        for (const auto& l : e.lines) out << "    " << l << "\n";
        if (!program.outputs().empty() && program.outputs().front().array == "energy") out << "    return energy;\n";
        out << "}\n\n";
        std::string name = signature.substr(signature.find(' ') + 1);
        stats_.push_back({name.substr(0, name.find('(')), e.ops, e.ops});
    }

    // Above this many coordinates (8), forward dynamics, C and the Jacobian are emitted as loops
    // over generated pieces (CRBA, RNEA, directional derivatives) with the factorization as a
    // loop, not fully unrolled: unrolled, g++ -O2 needs 4 s for the Jacobian of a spatial
    // chain at nq = 6 and 47 s at nq = 12; an unrolled LtDL is n³/6 statements (measured).
    static constexpr unsigned unrolled_limit = recursive_unrolled_limit;
    // Forward dynamics stays unrolled longer: its LtDL is n³/6 statements (816 at nq = 16) and
    // unrolled it runs 2× faster than the loops at nq = 12 (bench/bench_scaling.py).
    static constexpr unsigned forward_unrolled_limit = 16;

    void write_recursive(std::ostringstream& out) {
        using F = DynamicsFunction;
        const bool loops = n_ > unrolled_limit;
        if (loops) write_loop_helpers(out);
        from_program(out, F::mass_matrix, "void mass_matrix(const Params<T>& p, const T* q, T* M)",
                     "/// Mass matrix M(q) [nq × nq], symmetric positive definite (composite-rigid-body algorithm).\n", {"p", "q"});
        if (loops) {
            out << "/// Coriolis matrix C(q, dq) [nq × nq] from the Christoffel symbols of M: dM/dt - 2C is skew.\n"
                   "/// C = (dM/dt + V - V^T) / 2 with V = d(M dq)/dq; column j of dM/dt is d(M e_j)/dq dq.\n"
                   "template <class T>\ninline void coriolis_matrix(const Params<T>& p, const T* q, const T* dq, T* C) noexcept {\n"
                   "    T Mdot[nq * nq], V[nq * nq], e[nq], column[nq];\n"
                   "    for (int j = 0; j < nq; ++j) {\n"
                   "        for (int i = 0; i < nq; ++i) e[i] = T(i == j ? 1 : 0);\n"
                   "        detail::momentum_tangent(p, q, e, dq, column);\n"
                   "        for (int k = 0; k < nq; ++k) Mdot[k + j * nq] = column[k];\n"
                   "        detail::momentum_tangent(p, q, dq, e, column);\n"
                   "        for (int k = 0; k < nq; ++k) V[k + j * nq] = column[k];\n"
                   "    }\n"
                   "    for (int j = 0; j < nq; ++j)\n"
                   "        for (int k = 0; k < nq; ++k) C[k + j * nq] = T(0.5) * (Mdot[k + j * nq] + V[k + j * nq] - V[j + k * nq]);\n"
                   "}\n\n";
            OpCount c = helper_ops_["momentum_tangent"];
            OpCount total;
            for (unsigned j = 0; j < 2 * n_; ++j) total += c;
            total.additions += 2 * n_ * n_;
            total.multiplications += n_ * n_;
            stats_.push_back({"coriolis_matrix", total, total});
        } else {
            from_program(out, F::coriolis_matrix, "void coriolis_matrix(const Params<T>& p, const T* q, const T* dq, T* C)",
                         "/// Coriolis matrix C(q, dq) [nq × nq] from the Christoffel symbols of M: dM/dt - 2C is skew.\n",
                         {"p", "q", "dq"});
        }
        from_program(out, F::gravity, "void gravity(const Params<T>& p, const T* q, T* G)", "/// Gravity vector G(q) = dU/dq [nq].\n",
                     {"p", "q"});
        // Forward dynamics: whichever of the articulated-body algorithm and CRBA + RNEA + LtDL
        // (unrolled, or its loops for large trees) has fewer operations for this model.
        const Program aba = recursive_program(model_, F::forward_dynamics_aba);
        const Program crba = n_ > forward_unrolled_limit ? Program() : recursive_program(model_, F::forward_dynamics);
        const long aba_ops = program_ops(aba).total();
        const long crba_ops = n_ > forward_unrolled_limit ? forward_ops_.total() : program_ops(crba).total();
        if (aba_ops < crba_ops) {
            emit_program(out, aba, "void forward_dynamics(const Params<T>& p, const T* q, const T* dq, const T* u, T* ddq)",
                         "/// Accelerations ddq [nq] solving M(q) ddq = Q(u) - C(q, dq) dq - G(q) (articulated-body algorithm).\n",
                         {"p", "q", "dq", "u"});
        } else if (n_ > forward_unrolled_limit) {
            out << "/// Accelerations ddq [nq] solving M(q) ddq = Q(u) - C(q, dq) dq - G(q) (CRBA, RNEA, LtDL along the tree).\n"
                   "template <class T>\ninline void forward_dynamics(const Params<T>& p, const T* q, const T* dq, const T* u, T* ddq) noexcept {\n"
                   "    T M[nq * nq], L[nq * nq], inv_d[nq];\n"
                   "    detail::mass_and_bias(p, q, dq, M, ddq);\n"
                   "    for (int i = 0; i < nq; ++i) ddq[i] = -ddq[i];\n"
                   "    for (int j = 0; j < nu; ++j) ddq[detail::input_coordinate[j]] = ddq[detail::input_coordinate[j]] + u[j];\n"
                   "    detail::ltdl_factor(M, L, inv_d);\n"
                   "    detail::ltdl_solve(L, inv_d, ddq);\n"
                   "}\n\n";
            stats_.push_back({"forward_dynamics", forward_ops_, forward_ops_});
        } else {
            emit_program(out, crba, "void forward_dynamics(const Params<T>& p, const T* q, const T* dq, const T* u, T* ddq)",
                         "/// Accelerations ddq [nq] solving M(q) ddq = Q(u) - C(q, dq) dq - G(q) (CRBA, RNEA, LtDL along the tree).\n",
                         {"p", "q", "dq", "u"});
        }
        from_program(out, F::inverse_dynamics, "void inverse_dynamics(const Params<T>& p, const T* q, const T* dq, const T* ddq, T* Q)",
                     "/// Generalized forces Q [nq] = M(q) ddq + C(q, dq) dq + G(q) that produce ddq (RNEA).\n",
                     {"p", "q", "dq", "ddq"});
        from_program(out, F::kinetic_energy, "T kinetic_energy(const Params<T>& p, const T* q, const T* dq)",
                     "/// Kinetic energy K(q, dq) [J].\n", {"p", "q", "dq"});
        from_program(out, F::potential_energy, "T potential_energy(const Params<T>& p, const T* q)", "/// Potential energy U(q) [J].\n",
                     {"p", "q"});
        rhs(out);
        if (loops) {
            out << "/// Jacobians of rhs: A = df/dx [nx × nx] and B = df/du [nx × nu], column-major\n"
                   "/// (exact: d ddq/dx = -M^-1 d RNEA/dx at the solved ddq, one directional derivative and one LtDL solve a column).\n"
                   "template <class T>\ninline void rhs_jacobian(const Params<T>& p, const T* x, const T* u, T* A, T* B) noexcept {\n"
                   "    T ddq[nq], M[nq * nq], L[nq * nq], inv_d[nq], sq[nq], sdq[nq], col[nq];\n"
                   "    detail::mass_and_bias(p, x, x + nq, M, ddq);\n"
                   "    for (int i = 0; i < nq; ++i) ddq[i] = -ddq[i];\n"
                   "    for (int j = 0; j < nu; ++j) ddq[detail::input_coordinate[j]] = ddq[detail::input_coordinate[j]] + u[j];\n"
                   "    detail::ltdl_factor(M, L, inv_d);\n"
                   "    detail::ltdl_solve(L, inv_d, ddq);\n"
                   "    for (int i = 0; i < nx * nx; ++i) A[i] = T(0);\n"
                   "    for (int i = 0; i < nx * nu; ++i) B[i] = T(0);\n"
                   "    for (int i = 0; i < nq; ++i) A[i + (nq + i) * nx] = T(1);\n"
                   "    for (int k = 0; k < nx; ++k) {\n"
                   "        for (int i = 0; i < nq; ++i) {\n"
                   "            sq[i] = T(i == k ? 1 : 0);\n"
                   "            sdq[i] = T(i + nq == k ? 1 : 0);\n"
                   "        }\n"
                   "        detail::inverse_dynamics_tangent(p, x, x + nq, ddq, sq, sdq, col);\n"
                   "        for (int i = 0; i < nq; ++i) col[i] = -col[i];\n"
                   "        detail::ltdl_solve(L, inv_d, col);\n"
                   "        for (int i = 0; i < nq; ++i) A[nq + i + k * nx] = col[i];\n"
                   "    }\n"
                   "    for (int j = 0; j < nu; ++j) {\n"
                   "        for (int i = 0; i < nq; ++i) col[i] = T(i == detail::input_coordinate[j] ? 1 : 0);\n"
                   "        detail::ltdl_solve(L, inv_d, col);\n"
                   "        for (int i = 0; i < nq; ++i) B[nq + i + j * nx] = col[i];\n"
                   "    }\n"
                   "}\n\n";
            OpCount total = forward_ops_;
            for (unsigned k = 0; k < 2 * n_; ++k) {
                total += helper_ops_["inverse_dynamics_tangent"];
                total += solve_ops_;
            }
            for (unsigned j = 0; j < model_.nu(); ++j) total += solve_ops_;
            stats_.push_back({"rhs_jacobian", total, total});
        } else {
            from_program(out, F::rhs_jacobian, "void rhs_jacobian(const Params<T>& p, const T* x, const T* u, T* A, T* B)",
                         "/// Jacobians of rhs: A = df/dx [nx × nx] and B = df/du [nx × nu], column-major\n"
                         "/// (exact: forward-mode derivatives of the RNEA at the solved ddq, one LtDL solve a column).\n",
                         model_.nu() == 0 ? std::vector<std::string>{"p", "x", "u", "B"} : std::vector<std::string>{"p", "x", "u"}, true);
        }
    }

    // LtDL along a general tree: the walks follow tree_parent, so branches cost nothing.
    static void write_tree_solvers(std::ostringstream& out) {
        out << "/// M = L^T D L along the tree (Featherstone's LTDL: leaves first, so branches make no fill-in):\n"

               "/// L[k + nq*i] for each ancestor position i of position k, and 1/D.\n"
               "template <class T>\ninline void ltdl_factor(const T* M, T* L, T* inv_d) noexcept {\n"
               "    for (int k = 0; k < nq; ++k)\n"
               "        for (int i = 0; i < nq; ++i) L[k + nq * i] = M[tree_order[k] + nq * tree_order[i]];\n"
               "    for (int k = nq - 1; k >= 0; --k) {\n"
               "        inv_d[k] = T(1) / L[k + nq * k];\n"
               "        for (int i = tree_parent[k]; i >= 0; i = tree_parent[i]) {\n"
               "            const T a = L[k + nq * i] * inv_d[k];\n"
               "            for (int j = i; j >= 0; j = tree_parent[j]) L[i + nq * j] = L[i + nq * j] - a * L[k + nq * j];\n"
               "            L[k + nq * i] = a;\n"
               "        }\n"
               "    }\n"
               "}\n\n"
               "/// b = M^-1 b in place, from ltdl_factor's L and 1/D.\n"
               "template <class T>\ninline void ltdl_solve(const T* L, const T* inv_d, T* b) noexcept {\n"
               "    T y[nq];\n"
               "    for (int k = 0; k < nq; ++k) y[k] = b[tree_order[k]];\n"
               "    for (int k = nq - 1; k >= 0; --k)\n"
               "        for (int i = tree_parent[k]; i >= 0; i = tree_parent[i]) y[i] = y[i] - L[k + nq * i] * y[k];\n"
               "    for (int k = 0; k < nq; ++k) y[k] = y[k] * inv_d[k];\n"
               "    for (int k = 0; k < nq; ++k)\n"
               "        for (int i = tree_parent[k]; i >= 0; i = tree_parent[i]) y[k] = y[k] - L[k + nq * i] * y[i];\n"
               "    for (int k = 0; k < nq; ++k) b[tree_order[k]] = y[k];\n"
               "}\n\n";
    }

    // A chain (every coordinate the child of the one before): the same factorization as dense
    // loops with constant bounds, which the compiler unrolls and vectorizes.
    static void write_chain_solvers(std::ostringstream& out) {
        out << "/// M = L^T D L from the last coordinate up (a chain: every earlier coordinate is an ancestor):\n"
               "/// L[k + nq*i] for i < k, and 1/D.\n"
               "template <class T>\ninline void ltdl_factor(const T* M, T* L, T* inv_d) noexcept {\n"
               "    for (int i = 0; i < nq * nq; ++i) L[i] = M[i];\n"
               "    for (int k = nq - 1; k >= 0; --k) {\n"
               "        inv_d[k] = T(1) / L[k + nq * k];\n"
               "        for (int i = k - 1; i >= 0; --i) {\n"
               "            const T a = L[k + nq * i] * inv_d[k];\n"
               "            for (int j = 0; j <= i; ++j) L[i + nq * j] = L[i + nq * j] - a * L[k + nq * j];\n"
               "            L[k + nq * i] = a;\n"
               "        }\n"
               "    }\n"
               "}\n\n"
               "/// b = M^-1 b in place, from ltdl_factor's L and 1/D.\n"
               "template <class T>\ninline void ltdl_solve(const T* L, const T* inv_d, T* b) noexcept {\n"
               "    for (int k = nq - 1; k >= 0; --k)\n"
               "        for (int i = 0; i < k; ++i) b[i] = b[i] - L[k + nq * i] * b[k];\n"
               "    for (int k = 0; k < nq; ++k) b[k] = b[k] * inv_d[k];\n"
               "    for (int k = 0; k < nq; ++k)\n"
               "        for (int i = 0; i < k; ++i) b[k] = b[k] - L[k + nq * i] * b[i];\n"
               "}\n\n";
    }

    // The pieces of the loop forms, in namespace detail. Their operation counts, times the
    // calls a loop makes, are what --stats reports for the functions built from them.
    void write_loop_helpers(std::ostringstream& out) {
        using F = DynamicsFunction;
        CoordinateTree tree = coordinate_tree(model_);
        auto list = [](const std::vector<int>& v) {
            std::string s;
            for (int x : v) s += std::to_string(x) + ", ";
            return s;
        };
        std::vector<int> input_coordinate;
        for (const auto& u : model_.inputs) input_coordinate.push_back(static_cast<int>(u.coordinate));
        input_coordinate.push_back(-1);
        out << "namespace detail {\n\n"
            << "/// Coordinates in tree order (parents first), the position of each one's nearest moving\n"
               "/// ancestor (-1: none), and the coordinate each input acts on (then -1).\n"
            << "constexpr int tree_order[nq] = {" << list(tree.order) << "};\n"
            << "constexpr int tree_parent[nq] = {" << list(tree.parent) << "};\n"
            << "constexpr int input_coordinate[nu + 1] = {" << list(input_coordinate) << "};\n\n";
        bool chain = true;
        for (unsigned k = 0; k < n_; ++k) chain = chain && tree.order[k] == static_cast<int>(k) && tree.parent[k] == static_cast<int>(k) - 1;
        if (chain) {
            write_chain_solvers(out);
        } else {
            write_tree_solvers(out);
        }
        std::size_t at = stats_.size();
        from_program(out, F::mass_and_bias, "void mass_and_bias(const Params<T>& p, const T* q, const T* dq, T* M, T* h)",
                     "/// M(q) [nq × nq] (CRBA) and h = C dq + G [nq] (RNEA), sharing one set of sin/cos.\n", {"p", "q", "dq"});
        from_program(out, F::inverse_dynamics_tangent,
                     "void inverse_dynamics_tangent(const Params<T>& p, const T* q, const T* dq, const T* ddq, const T* sq, const T* sdq, T* dtau)",
                     "/// Directional derivative of inverse_dynamics along (sq, sdq), with ddq held.\n",
                     {"p", "q", "dq", "ddq", "sq", "sdq"});
        from_program(out, F::momentum_tangent, "void momentum_tangent(const Params<T>& p, const T* q, const T* dq, const T* sq, T* dp)",
                     "/// Directional derivative along sq of the generalized momentum p = M(q) dq, with dq held.\n",
                     {"p", "q", "dq", "sq"});
        out << "}  // namespace detail\n\n";
        for (std::size_t i = at; i < stats_.size(); ++i) helper_ops_[stats_[i].function] = stats_[i].after;
        stats_.erase(stats_.begin() + static_cast<std::ptrdiff_t>(at), stats_.end());
        long ancestors = 0;
        for (unsigned k = 0; k < n_; ++k)
            for (int i = tree.parent[k]; i >= 0; i = tree.parent[static_cast<unsigned>(i)]) ++ancestors;
        solve_ops_ = OpCount{};
        solve_ops_.multiplications = 2 * ancestors + n_;
        solve_ops_.additions = 2 * ancestors;
        OpCount factor;  // Σ over k of its ancestors i: 1 mul + (depth of i + 1) multiply-adds
        factor.divisions = n_;
        for (unsigned k = 0; k < n_; ++k)
            for (int i = tree.parent[k]; i >= 0; i = tree.parent[static_cast<unsigned>(i)]) {
                factor.multiplications += 1;
                for (int j = i; j >= 0; j = tree.parent[static_cast<unsigned>(j)]) {
                    factor.multiplications += 1;
                    factor.additions += 1;
                }
            }
        forward_ops_ = helper_ops_["mass_and_bias"];
        forward_ops_ += factor;
        forward_ops_ += solve_ops_;
        forward_ops_.additions += static_cast<long>(model_.nu());
    }

    // The b of M ddq = b: Q − (C q̇ + G). The linear-solve recipe's m_i_j symbols are matched
    // by name with the locals emitted here.
    std::vector<Target> mass_and_bias_targets(const CodeNames& names, bool with_bias = true) {
        std::vector<Target> t;
        for (unsigned i = 0; i < n_; ++i)
            for (unsigned j = i; j < n_; ++j)
                t.push_back({"const T m_" + std::to_string(i) + "_" + std::to_string(j), names(mech_.M(i, j))});
        if (with_bias)
            for (unsigned i = 0; i < n_; ++i) t.push_back({"const T b_" + std::to_string(i), names(mech_.Q(i, 0) - mech_.h(i, 0))});
        return t;
    }

    std::vector<ex> b_symbols() const {
        std::vector<ex> b;
        for (unsigned i = 0; i < n_; ++i) b.push_back(symbol("b_" + std::to_string(i)));
        return b;
    }

    // True if the body reads the array or struct `name` (q[, p.): "dq[0]" does not read q.
    static bool reads(const std::string& text, const std::string& name) {
        const std::string access = name + (name == "p" ? "." : "[");
        for (std::size_t at = text.find(access); at != std::string::npos; at = text.find(access, at + 1)) {
            char before = at == 0 ? ' ' : text[at - 1];
            if (!std::isalnum(static_cast<unsigned char>(before)) && before != '_' && before != '.') return true;
        }
        return false;
    }

    void finish(std::ostringstream& out, const std::string& signature, const std::string& doc, Body& body,
                const std::vector<std::string>& params) {
        std::string text = body.text();
        out << doc << "template <class T>\ninline " << signature << " noexcept {\n";
        for (const char* f : {"sin", "cos", "tan", "sqrt", "pow", "exp", "log", "abs"})
            if (text.find(std::string(f) + "(") != std::string::npos) out << "    using std::" << f << ";\n";
        for (const auto& p : params)
            if (!reads(text, p)) out << "    static_cast<void>(" << p << ");\n";
        out << text << "}\n\n";
        std::string name = signature.substr(signature.find(' ') + 1);
        stats_.push_back({name.substr(0, name.find('(')), body.before(), body.after()});
    }

    void preamble(std::ostringstream& out) {
        out << "// Generated by derive " << DERIVE_VERSION << " from " << options_.source_name << ". DO NOT EDIT.\n";
        out << "// SPDX-License-Identifier: MIT. This generated code may be used, changed and sold in any product, "
               "closed ones included (derive's GPL does not extend to it).\n";
        out << "// Model " << model_.name << ", content hash " << content_hash(model_.canonical_text()) << ".\n";
        if (!model_.description.empty()) out << comment_lines(model_.description);
        if (recursive_) out << "// Formulation: recursive (CRBA for M, RNEA for the bias and inverse dynamics, LtDL solves).\n";
        out << "//\n// Array layouts; every matrix is column-major (entry (i, j) at [i + j*rows]), so\n"
               "// Eigen::Map<Eigen::Matrix<T, rows, cols>> reads it as is.\n";
        out << "//   q, dq, ddq [nq]:";
        for (unsigned i = 0; i < n_; ++i) out << " " << i << " " << model_.coordinates[i].name << (i + 1 < n_ ? "," : "");
        out << "\n//   u [nu]:";
        if (model_.inputs.empty()) out << " (none)";
        for (std::size_t k = 0; k < model_.inputs.size(); ++k)
            out << " " << k << " " << model_.inputs[k].name << " (on " << model_.coordinates[model_.inputs[k].coordinate].name << ")"
                << (k + 1 < model_.inputs.size() ? "," : "");
        out << "\n//   x [nx = 2 nq] = [q; dq], dx = [dq; ddq]\n//   parameters (members of Params):";
        for (const auto& p : model_.parameters) out << " " << p.name;
        out << "\n//   Units: SI, as the model file gives them.\n";
        out << "#pragma once\n\n#include <cmath>\n\nnamespace " << ns_ << " {\n\n";
        out << "constexpr int nq = " << n_ << ";\nconstexpr int nu = " << model_.nu() << ";\nconstexpr int nx = 2 * nq;\n"
            << "constexpr int np = " << model_.parameters.size() << ";\n\n";
        auto names = [&](const char* what, const std::vector<std::string>& list) {
            out << "/// Names of the " << what << ", in array order, followed by nullptr.\n";
            out << "constexpr const char* " << what << "_names[] = {";
            for (const auto& s : list) out << "\"" << s << "\", ";
            out << "nullptr};\n";
        };
        std::vector<std::string> coords, inputs, params;
        for (const auto& c : model_.coordinates) coords.push_back(c.name);
        for (const auto& u : model_.inputs) inputs.push_back(u.name);
        for (const auto& p : model_.parameters) params.push_back(p.name);
        names("coordinate", coords);
        names("input", inputs);
        names("parameter", params);
        out << "\n/// The model's parameters; the defaults are the model file's values.\ntemplate <class T>\nstruct Params {\n";
        for (const auto& p : model_.parameters) {
            out << "    T " << p.name << " = T(" << double_literal(p.value) << ");  ///< [" << p.unit << "]";
            if (!p.description.empty()) out << " " << p.description;
            out << "\n";
        }
        out << "};\n\n/// Parameter number i (in parameter_names order), or nullptr.\ntemplate <class T>\n"
               "inline T* parameter(Params<T>& p, int i) noexcept {\n    switch (i) {\n";
        for (std::size_t i = 0; i < model_.parameters.size(); ++i)
            out << "        case " << i << ": return &p." << model_.parameters[i].name << ";\n";
        out << "        default: return nullptr;\n    }\n}\n\n";
    }

    // One target per entry, written to array[i + j*rows]: column-major.
    static std::vector<Target> column_major_targets(const std::string& array, const matrix& m, const CodeNames& names) {
        std::vector<Target> t;
        for (unsigned j = 0; j < m.cols(); ++j)
            for (unsigned i = 0; i < m.rows(); ++i)
                t.push_back({array + "[" + std::to_string(i + j * m.rows()) + "]", names(m(i, j))});
        return t;
    }

    void mass_matrix(std::ostringstream& out) {
        Body body(options_.cse);
        body.block(column_major_targets("M", mech_.M, CodeNames(model_, false)));
        finish(out, "void mass_matrix(const Params<T>& p, const T* q, T* M)",
               "/// Mass matrix M(q) [nq × nq], symmetric positive definite.\n", body, {"p", "q"});
    }

    void coriolis_matrix(std::ostringstream& out) {
        Body body(options_.cse);
        body.block(column_major_targets("C", mech_.C, CodeNames(model_, false)));
        finish(out, "void coriolis_matrix(const Params<T>& p, const T* q, const T* dq, T* C)",
               "/// Coriolis matrix C(q, dq) [nq × nq] from the Christoffel symbols of M: dM/dt - 2C is skew.\n", body,
               {"p", "q", "dq"});
    }

    void gravity(std::ostringstream& out) {
        Body body(options_.cse);
        body.block(column_major_targets("G", mech_.G, CodeNames(model_, false)));
        finish(out, "void gravity(const Params<T>& p, const T* q, T* G)", "/// Gravity vector G(q) = dU/dq [nq].\n", body, {"p", "q"});
    }

    void forward_dynamics(std::ostringstream& out) {
        CodeNames names(model_, false);
        Body body(options_.cse);
        LinearSolveRecipe solve(n_, options_.solve);
        body.block(mass_and_bias_targets(names), solve.factor_and_solve_once(b_symbols(), "x"));
        for (unsigned i = 0; i < n_; ++i) body.line("ddq[" + std::to_string(i) + "] = x_" + std::to_string(i) + ";");
        finish(out, "void forward_dynamics(const Params<T>& p, const T* q, const T* dq, const T* u, T* ddq)",
               "/// Accelerations ddq [nq] solving M(q) ddq = Q(u) - C(q, dq) dq - G(q).\n", body, {"p", "q", "dq", "u"});
    }

    void inverse_dynamics(std::ostringstream& out) {
        CodeNames names(model_, false);
        Body body(options_.cse);
        std::vector<Target> t;
        for (unsigned i = 0; i < n_; ++i) {
            ex Qi = mech_.h(i, 0);
            for (unsigned j = 0; j < n_; ++j) Qi += mech_.M(i, j) * model_.coordinates[j].ddq;
            t.push_back({"Q[" + std::to_string(i) + "]", names(Qi)});
        }
        body.block(t);
        finish(out, "void inverse_dynamics(const Params<T>& p, const T* q, const T* dq, const T* ddq, T* Q)",
               "/// Generalized forces Q [nq] = M(q) ddq + C(q, dq) dq + G(q) that produce ddq.\n", body,
               {"p", "q", "dq", "ddq"});
    }

    void energies(std::ostringstream& out) {
        CodeNames names(model_, false);
        for (int which = 0; which < 2; ++which) {
            Body body(options_.cse);
            body.block({{"const T energy", names(which == 0 ? mech_.K : mech_.U)}});
            body.line("return energy;");
            if (which == 0)
                finish(out, "T kinetic_energy(const Params<T>& p, const T* q, const T* dq)", "/// Kinetic energy K(q, dq) [J].\n", body,
                       {"p", "q", "dq"});
            else
                finish(out, "T potential_energy(const Params<T>& p, const T* q)", "/// Potential energy U(q) [J].\n", body, {"p", "q"});
        }
    }

    void rhs(std::ostringstream& out) {
        out << "/// State derivative dx = f(x, u) [nx] for x = [q; dq].\n"
               "template <class T>\ninline void rhs(const Params<T>& p, const T* x, const T* u, T* dx) noexcept {\n"
               "    for (int i = 0; i < nq; ++i) dx[i] = x[nq + i];\n"
               "    forward_dynamics(p, x, x + nq, u, dx + nq);\n}\n\n";
        for (const auto& s : stats_)
            if (s.function == "forward_dynamics") {
                stats_.push_back({"rhs", s.before, s.after});
                break;
            }
    }

    // ∂ddq/∂q_k = M⁻¹ (∂b/∂q_k − (∂M/∂q_k) ddq), ∂ddq/∂dq_k = M⁻¹ ∂b/∂dq_k, ∂ddq/∂u_j = M⁻¹ ∂b/∂u_j,
    // with b = Q − h: one factorization of M, 2 nq + nu solves.
    void rhs_jacobian(std::ostringstream& out) {
        CodeNames names(model_, true);
        Body body(options_.cse);
        LinearSolveRecipe solve(n_, options_.solve);
        auto x = solve.solve(b_symbols(), "x");

        // The late targets refer to ddq through the solve's own x_i symbols (found by name: the
        // LDLᵀ recipe defines them in backward order).
        GiNaC::exmap to_solution;
        for (const auto& s : x)
            for (unsigned i = 0; i < n_; ++i)
                if (s.first.get_name() == "x_" + std::to_string(i)) to_solution[model_.coordinates[i].ddq] = s.first;

        matrix b(n_, 1);
        for (unsigned i = 0; i < n_; ++i) b(i, 0) = mech_.Q(i, 0) - mech_.h(i, 0);
        struct Column {
            std::string tag;
            unsigned a_column;
            bool in_B;
            std::vector<ex> rhs;
        };
        std::vector<Column> columns;
        for (unsigned k = 0; k < n_; ++k) {
            const auto& c = model_.coordinates[k];
            Column dq_col{"s" + std::to_string(k), n_ + k, false, {}}, q_col{"r" + std::to_string(k), k, false, {}};
            for (unsigned i = 0; i < n_; ++i) {
                ex r = b(i, 0).diff(c.q);
                for (unsigned j = 0; j < n_; ++j) r -= mech_.M(i, j).diff(c.q) * model_.coordinates[j].ddq;
                q_col.rhs.push_back(r);
                dq_col.rhs.push_back(b(i, 0).diff(c.dq));
            }
            columns.push_back(q_col);
            columns.push_back(dq_col);
        }
        for (unsigned j = 0; j < model_.nu(); ++j) {
            Column w{"w" + std::to_string(j), j, true, {}};
            for (unsigned i = 0; i < n_; ++i) w.rhs.push_back(b(i, 0).diff(model_.inputs[j].symbol));
            columns.push_back(w);
        }
        // The late targets: every nonzero right-hand side entry, with ddq replaced by x_i.
        std::vector<Target> late;
        bool needs_ddq = false;  // only through (∂M/∂q) ddq: with a constant M, no solve for ddq
        for (auto& col : columns)
            for (unsigned i = 0; i < n_; ++i) {
                col.rhs[i] = GiNaC::expand(col.rhs[i]);
                if (col.rhs[i].is_zero()) continue;
                for (const auto& c : model_.coordinates) needs_ddq = needs_ddq || col.rhs[i].has(c.ddq);
                late.push_back({"const T " + col.tag + "_" + std::to_string(i), names(col.rhs[i].subs(to_solution))});
            }
        std::vector<Statement> middle = solve.factor();
        if (needs_ddq) middle.insert(middle.end(), x.begin(), x.end());
        body.block(mass_and_bias_targets(names, needs_ddq), middle, late);

        const unsigned nx = 2 * n_;
        body.line("for (int i = 0; i < nx * nx; ++i) A[i] = T(0);");
        body.line("for (int i = 0; i < nx * nu; ++i) B[i] = T(0);");
        for (unsigned i = 0; i < n_; ++i) body.line("A[" + std::to_string(i + (n_ + i) * nx) + "] = T(1);");
        for (const auto& col : columns) {
            bool any = false;
            std::vector<ex> rhs;
            for (unsigned i = 0; i < n_; ++i) {
                any = any || !col.rhs[i].is_zero();
                rhs.push_back(col.rhs[i].is_zero() ? ex(0) : ex(symbol(col.tag + "_" + std::to_string(i))));
            }
            if (!any) continue;
            body.plain(solve.solve(rhs, "y" + col.tag));
            for (unsigned i = 0; i < n_; ++i) {
                unsigned index = (n_ + i) + col.a_column * nx;  // rows nq.. of A or B, both nx rows
                body.line(std::string(col.in_B ? "B[" : "A[") + std::to_string(index) + "] = y" + col.tag + "_" + std::to_string(i) + ";");
            }
        }
        finish(out, "void rhs_jacobian(const Params<T>& p, const T* x, const T* u, T* A, T* B)",
               "/// Jacobians of rhs: A = df/dx [nx × nx] and B = df/du [nx × nu], column-major.\n", body, {"p", "x", "u"});
    }

    const Model& model_;
    const Mechanics& mech_;
    bool recursive_;
    const GenerateOptions& options_;
    unsigned n_;
    std::string ns_;
    std::vector<FunctionStats> stats_;
    std::map<std::string, OpCount> helper_ops_;  // of the loop forms' pieces
    OpCount solve_ops_, forward_ops_;
};

}  // namespace

SolveMethod default_solve_method(std::size_t nq) { return nq <= 3 ? SolveMethod::closed_form : SolveMethod::ldlt; }

GeneratedHeader generate_header(const Model& model, const Mechanics& mech, const GenerateOptions& options) {
    return HeaderWriter(model, &mech, options).write();
}

GeneratedHeader generate_recursive_header(const Model& model, const GenerateOptions& options) {
    return HeaderWriter(model, nullptr, options).write();
}

}  // namespace derive
