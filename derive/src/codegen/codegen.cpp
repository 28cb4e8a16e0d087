// Builds the language-neutral functions of a model (CSE'd Lagrangian blocks or recursive programs), then emits them.
#include "codegen/codegen.hpp"

#include <algorithm>
#include <map>
#include <set>
#include <stdexcept>

#include "symbolic/cse.hpp"
#include "codegen/emitters.hpp"
#include "model/model.hpp"
#include "symbolic/printer.hpp"
#include "recursive/recursive_dynamics.hpp"

namespace derive {
namespace {

using GiNaC::ex;
using GiNaC::matrix;
using GiNaC::symbol;

/// A target of a block: a store into an output array or a local.
using Target = CodeStatement;

/// Model symbols renamed for the Lagrangian bodies: symbols named as the generated code reads
/// them (q[i], dq[i], p.name, u[k]; x[i], x[nq + i] for the state vector), so that the stable
/// order of operands, and with it the CSE numbering, follows the arrays. Each renamed symbol
/// has its input slot: the emitters print slots, never these names.
class CodeNames {
public:
    CodeNames(const Model& model, bool state_vector) {
        const std::size_t n = model.nq();
        auto slot = [&](const ex& s, const std::string& argument, std::size_t index) {
            symbol renamed(argument + "[" + std::to_string(index) + "]");
            map_[s] = renamed;
            slots_[renamed] = InputSlot{argument, static_cast<unsigned>(index), ""};
        };
        for (std::size_t i = 0; i < n; ++i) {
            const auto& c = model.coordinates[i];
            slot(c.q, state_vector ? "x" : "q", i);
            slot(c.dq, state_vector ? "x" : "dq", state_vector ? n + i : i);
            slot(c.ddq, "ddq", i);
        }
        for (const auto& p : model.parameters) {
            symbol renamed("p." + p.name);
            map_[p.symbol] = renamed;
            slots_[renamed] = InputSlot{"p", 0, p.name};
        }
        for (std::size_t k = 0; k < model.inputs.size(); ++k) slot(model.inputs[k].symbol, "u", k);
    }
    ex operator()(const ex& e) const { return e.subs(map_); }
    const InputSlots& slots() const { return slots_; }

private:
    GiNaC::exmap map_;
    InputSlots slots_;
};

OpCount program_ops(const Program& program) {
    OpCount ops;
    for (const auto& st : program.statements()) ops += count_operations(st.value);
    for (const auto& o : program.outputs()) ops += count_operations(o.value);
    return ops;
}

/// Every power of a sum, 1/(2 a l sin q - a² - l²) or sqrt(a² + l² - 2 a l sin q), as a power
/// of a symbol that stands for the sum: GiNaC chooses the sign of a sum under an integer power
/// by its hash order, which changes from process to process, so that the same values had
/// different nodes for CSE to share (and 1/f · sqrt(f) combined or not) in different runs
///. A sum takes the sign it has under a fractional power (which GiNaC leaves
/// alone), else its printed sign; sums are named in printed order.
class SumSymbols {
public:
    SumSymbols(std::string prefix, const std::set<ex, GiNaC::ex_is_less>& keep) : prefix_(std::move(prefix)), keep_(keep) {}

    /// Call on every value before replace(): the sums under fractional powers fix their signs.
    void see(const ex& e) {
        if (is_power_of_sum(e) && !GiNaC::ex_to<GiNaC::numeric>(e.op(1)).is_integer()) under_root_.insert(stable_print(e.op(0)));
        for (std::size_t i = 0; i < e.nops(); ++i) see(e.op(i));
    }

    ex replace(const ex& e) {
        if (e.nops() == 0) return e;
        struct Recurse : GiNaC::map_function {
            SumSymbols& self;
            explicit Recurse(SumSymbols& s) : self(s) {}
            ex operator()(const ex& x) override { return self.replace(x); }
        } recurse(*this);
        ex r = e.map(recurse);
        if (!is_power_of_sum(e)) return r;
        for (const ex& s : keep_)
            if (e.has(s)) return r;  // defined later in the body: left as it is
        ex base = r.op(0);
        if (!GiNaC::is_a<GiNaC::add>(base)) return r;
        const GiNaC::numeric& k = GiNaC::ex_to<GiNaC::numeric>(e.op(1));
        const std::string text = stable_print(e.op(0));
        bool negated = false;
        if (k.is_integer() && !under_root_.count(text))
            negated = under_root_.count(stable_print(-e.op(0))) ? true : prints_negated(e.op(0));
        ex sum = negated ? ex(-base) : base;
        std::string key = negated ? stable_print(-e.op(0)) : text;
        auto it = by_key_.find(key);
        if (it == by_key_.end()) it = by_key_.emplace(key, std::make_pair(GiNaC::symbol("sum" + std::to_string(by_key_.size())), sum)).first;
        return (negated && k.is_odd() ? -1 : 1) * GiNaC::pow(it->second.first, k);
    }

    /// The sums, named prefix + "s" + i in printed order; `values` are renamed to match.
    std::vector<Assignment> definitions(std::vector<ex>& values) const {
        GiNaC::exmap rename;
        std::vector<Assignment> out;
        for (const auto& [key, named] : by_key_) {
            GiNaC::symbol s(prefix_ + "s" + std::to_string(out.size()));
            rename[named.first] = s;
            out.push_back({s, named.second});
        }
        for (auto& a : out) a.value = a.value.subs(rename);
        for (auto& v : values) v = v.subs(rename);
        return out;
    }

private:
    static bool is_power_of_sum(const ex& e) {
        return GiNaC::is_a<GiNaC::power>(e) && GiNaC::is_a<GiNaC::add>(e.op(0)) && GiNaC::is_a<GiNaC::numeric>(e.op(1)) &&
               GiNaC::ex_to<GiNaC::numeric>(e.op(1)).is_rational();
    }

    std::string prefix_;
    const std::set<ex, GiNaC::ex_is_less>& keep_;
    std::set<std::string> under_root_;
    std::map<std::string, std::pair<GiNaC::symbol, ex>> by_key_;
};

// Temporaries and sum definitions in an order where each follows what it reads; among the
// ready ones, the first in `items`.
std::vector<Assignment> in_dependency_order(const std::vector<Assignment>& items) {
    std::map<std::string, std::size_t> index;
    for (std::size_t i = 0; i < items.size(); ++i) index[items[i].name.get_name()] = i;
    std::vector<std::size_t> waiting(items.size(), 0);
    std::vector<std::vector<std::size_t>> readers(items.size());
    for (std::size_t i = 0; i < items.size(); ++i) {
        std::set<std::size_t> reads;
        for (auto it = items[i].value.preorder_begin(); it != items[i].value.preorder_end(); ++it)
            if (GiNaC::is_a<GiNaC::symbol>(*it))
                if (auto j = index.find(GiNaC::ex_to<GiNaC::symbol>(*it).get_name()); j != index.end()) reads.insert(j->second);
        waiting[i] = reads.size();
        for (std::size_t j : reads) readers[j].push_back(i);
    }
    std::set<std::size_t> ready;
    for (std::size_t i = 0; i < items.size(); ++i)
        if (waiting[i] == 0) ready.insert(i);
    std::vector<Assignment> out;
    while (!ready.empty()) {
        std::size_t i = *ready.begin();
        ready.erase(ready.begin());
        out.push_back(items[i]);
        for (std::size_t r : readers[i])
            if (--waiting[r] == 0) ready.insert(r);
    }
    if (out.size() != items.size()) throw std::logic_error("codegen: temporaries that read each other in a cycle");
    return out;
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
            for (std::size_t i = 0; i < early.size(); ++i) assign(early[i], values[i]);
            plain(middle);
            for (std::size_t i = 0; i < late.size(); ++i) assign(late[i], values[early.size() + i]);
            return;
        }
        const std::string prefix = "t" + std::to_string(blocks_++) + "_";
        SumSymbols sums(prefix, defined_late);
        for (const ex& v : values) sums.see(v);
        for (ex& v : values) v = sums.replace(v);
        std::vector<Assignment> sum_definitions = sums.definitions(values);
        std::vector<ex> all;  // the sums' definitions, then the targets: one CSE over both
        for (const auto& d : sum_definitions) all.push_back(d.value);
        all.insert(all.end(), values.begin(), values.end());
        CseResult r = eliminate_common_subexpressions(all, prefix);
        std::vector<Assignment> items;
        for (std::size_t i = 0; i < sum_definitions.size(); ++i) items.push_back({sum_definitions[i].name, r.outputs[i]});
        items.insert(items.end(), r.temporaries.begin(), r.temporaries.end());
        r.outputs.erase(r.outputs.begin(), r.outputs.begin() + static_cast<std::ptrdiff_t>(sum_definitions.size()));
        if (!sum_definitions.empty()) r.temporaries = in_dependency_order(items);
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
            assign(Target::local(a.name, 0), a.value);
        }
        for (std::size_t i = 0; i < early.size(); ++i) assign(early[i], r.outputs[i]);
        plain(middle);
        for (const auto& a : late_temps) assign(Target::local(a.name, 0), a.value);
        for (std::size_t i = 0; i < late.size(); ++i) assign(late[i], r.outputs[early.size() + i]);
    }

    /// Straight-line statements that need no CSE (solves over already computed locals); they
    /// count the same with and without optimization.
    void plain(const std::vector<Statement>& statements) {
        for (const auto& s : statements) {
            before_ += count_operations(s.second);
            assign(Target::local(s.first, 0), s.second);
        }
    }

    /// A statement outside the counted blocks (fills, copies of solved values).
    void add(const CodeStatement& s) { statements_.push_back(s); }
    const OpCount& before() const { return before_; }
    const OpCount& after() const { return after_; }
    std::vector<CodeStatement>& statements() { return statements_; }

    /// Drops every local that no later statement reads (rhs_jacobian declared every
    /// x_i of the solve, and -Wunused-variable failed the header whenever the Jacobian needs
    /// only some of them, as for a polar point mass); stores and returns always stay.
    void drop_dead_locals() {
        std::set<ex, GiNaC::ex_is_less> needed;
        std::vector<CodeStatement> live;
        OpCount ops;
        for (std::size_t i = statements_.size(); i-- > 0;) {
            CodeStatement& st = statements_[i];
            if (st.kind == CodeStatement::Kind::local && !needed.count(st.symbol)) continue;
            for (auto it = st.value.preorder_begin(); it != st.value.preorder_end(); ++it)
                if (GiNaC::is_a<GiNaC::symbol>(*it)) needed.insert(*it);
            ops += count_operations(st.value);
            live.push_back(std::move(st));
        }
        std::reverse(live.begin(), live.end());
        statements_ = std::move(live);
        after_ = ops;
    }

private:
    void assign(Target target, const ex& value) {
        after_ += count_operations(value);
        target.value = value;
        statements_.push_back(std::move(target));
    }

    bool cse_;
    int blocks_ = 0;
    std::vector<CodeStatement> statements_;
    OpCount before_, after_;
};

/// Arguments of a function: "p" is the parameter struct, the others arrays of the scalar type.
std::vector<Argument> arguments(std::initializer_list<const char*> inputs, std::initializer_list<const char*> outputs) {
    std::vector<Argument> a;
    for (const char* name : inputs) a.push_back({std::string(name) == "p" ? Argument::Kind::parameters : Argument::Kind::input, name});
    for (const char* name : outputs) a.push_back({Argument::Kind::output, name});
    return a;
}

// The documentation of what both formulations emit alike.
const char* const inverse_dynamics_doc =
    "/// Generalized forces Q [nq] = M(q) ddq + C(q, dq) dq + G(q) - Qd(q, dq) that the inputs must supply\n"
    "/// to produce ddq (Qd: dissipative_forces).\n";
const char* const dissipative_forces_doc =
    "/// Dissipative generalized forces Qd(q, dq) [nq]: viscous damping, Coulomb friction smoothed as\n"
    "/// Fc dq/sqrt(dq^2 + eps^2), and -dR/ddq of the dissipation function R; Qd . dq <= 0.\n";

/// Builds the language-neutral functions of a model, with their statistics.
class CodeBuilder {
public:
    CodeBuilder(const Model& model, const Mechanics* mech, const GenerateOptions& options)
        : model_(model), mech_(mech ? *mech : no_mechanics()), recursive_(!mech), options_(options),
          n_(static_cast<unsigned>(model.nq())) {
        code_.model = &model;
        code_.source_name = options.source_name;
        code_.name = options.name_space.empty() ? model.name : options.name_space;
        if (recursive_) code_.formulation_note = "Formulation: recursive (CRBA for M, RNEA for the bias and inverse dynamics, LtDL solves).";
    }

    GeneratedHeader build() {
        if (recursive_) {
            recursive();
            prepare_parameters(code_);  // the C emitter leaves prepare() out
        } else {
            mass_matrix();
            coriolis_matrix();
            gravity();
            forward_dynamics();
            inverse_dynamics();
            dissipative_forces();
            energies();
            rhs();
            rhs_jacobian();
        }
        GeneratedHeader h;
        if (options_.language == Language::c) {
            CFiles files = emit_c(code_);
            h.file_name = code_.name + ".h";
            h.text = files.header;
            h.source_file_name = code_.name + ".c";
            h.source_text = files.source;
        } else {
            h.file_name = code_.name + ".hpp";
            h.text = emit_cpp(code_);
        }
        h.stats = stats_;
        return h;
    }

private:
    static const Mechanics& no_mechanics() {
        static const Mechanics none;
        return none;
    }

    /// A function into the file, its counts into the statistics (helpers' counts are kept
    /// apart: --stats reports the functions built from them).
    void add(FunctionCode f, const OpCount& before, const OpCount& after) {
        f.helper = adding_helpers_;
        if (f.helper) helper_ops_[f.name] = after;
        else stats_.push_back({f.name, before, after});
        code_.functions.push_back(std::move(f));
    }

    static FunctionCode function(const std::string& name, const std::string& doc, std::vector<Argument> args, bool scalar = false) {
        FunctionCode f;
        f.name = name;
        f.doc = doc;
        f.arguments = std::move(args);
        f.returns_scalar = scalar;
        return f;
    }

    /// A function written as loops in the shared notation (see expand_loops).
    void add_loops(FunctionCode f, std::vector<std::string> lines, const OpCount& ops) {
        f.loops = std::move(lines);
        add(std::move(f), ops, ops);
    }

    // Inputs of a recursive program: coordinates as q[i], dq[i], ddq[i] (or x[i], x[nq + i]
    // for the state vector), parameters as members of p, inputs as u[k], tangent directions
    // as sq[i], sdq[i].
    InputSlots input_slots(bool state_vector) const {
        InputSlots s;
        for (unsigned i = 0; i < n_; ++i) {
            const auto& c = model_.coordinates[i];
            s[c.q] = state_vector ? InputSlot{"x", i, ""} : InputSlot{"q", i, ""};
            s[c.dq] = state_vector ? InputSlot{"x", n_ + i, ""} : InputSlot{"dq", i, ""};
            s[c.ddq] = InputSlot{"ddq", i, ""};
        }
        for (const auto& p : model_.parameters) s[p.symbol] = InputSlot{"p", 0, p.name};
        for (std::size_t k = 0; k < model_.inputs.size(); ++k) s[model_.inputs[k].symbol] = InputSlot{"u", static_cast<unsigned>(k), ""};
        std::vector<GiNaC::symbol> d = direction_symbols(model_);
        for (unsigned i = 0; i < n_; ++i) {
            s[d[i]] = InputSlot{"sq", i, ""};
            s[d[n_ + i]] = InputSlot{"sdq", i, ""};
        }
        return s;
    }

    void from_program(FunctionCode f, DynamicsFunction which, bool state_vector = false) {
        add_program(std::move(f), recursive_program(model_, which), state_vector);
    }

    void add_program(FunctionCode f, const Program& program, bool state_vector = false) {
        f.inputs = input_slots(state_vector);
        append_program(f, program);
        OpCount ops = program_ops(program);
        add(std::move(f), ops, ops);
    }

    // Above this many coordinates (8), forward dynamics, C and the Jacobian are emitted as loops
    // over generated pieces (CRBA, RNEA, directional derivatives) with the factorization as a
    // loop, not fully unrolled: unrolled, g++ -O2 needs 4 s for the Jacobian of a spatial
    // chain at nq = 6 and 47 s at nq = 12; an unrolled LtDL is n³/6 statements (measured).
    static constexpr unsigned unrolled_limit = recursive_unrolled_limit;
    // Forward dynamics stays unrolled longer: its LtDL is n³/6 statements (816 at nq = 16) and
    // unrolled it runs 2× faster than the loops at nq = 12 (bench/bench_scaling.py).
    static constexpr unsigned forward_unrolled_limit = 16;

    void recursive() {
        using F = DynamicsFunction;
        const bool loops = n_ > unrolled_limit;
        if (loops) loop_helpers();
        from_program(function("mass_matrix", "/// Mass matrix M(q) [nq × nq], symmetric positive definite (composite-rigid-body algorithm).\n",
                              arguments({"p", "q"}, {"M"})),
                     F::mass_matrix);
        const std::string coriolis_doc = "/// Coriolis matrix C(q, dq) [nq × nq] from the Christoffel symbols of M: dM/dt - 2C is skew.\n";
        if (loops) {
            OpCount total;
            for (unsigned j = 0; j < 2 * n_; ++j) total += helper_ops_["momentum_tangent"];
            total.additions += 2 * n_ * n_;
            total.multiplications += n_ * n_;
            add_loops(function("coriolis_matrix",
                               coriolis_doc + "/// C = (dM/dt + V - V^T) / 2 with V = d(M dq)/dq; column j of dM/dt is d(M e_j)/dq dq.\n",
                               arguments({"p", "q", "dq"}, {"C"})),
                      {"$T Mdot[nq * nq], V[nq * nq], e[nq], column[nq];",
                       "for (int j = 0; j < nq; ++j) {",
                       "    for (int i = 0; i < nq; ++i) e[i] = $T(i == j ? 1 : 0);",
                       "    $detail::momentum_tangent(p, q, e, dq, column);",
                       "    for (int k = 0; k < nq; ++k) Mdot[k + j * nq] = column[k];",
                       "    $detail::momentum_tangent(p, q, dq, e, column);",
                       "    for (int k = 0; k < nq; ++k) V[k + j * nq] = column[k];",
                       "}",
                       "for (int j = 0; j < nq; ++j)",
                       "    for (int k = 0; k < nq; ++k) C[k + j * nq] = $T(0.5) * (Mdot[k + j * nq] + V[k + j * nq] - V[j + k * nq]);"},
                      total);
        } else {
            from_program(function("coriolis_matrix", coriolis_doc, arguments({"p", "q", "dq"}, {"C"})), F::coriolis_matrix);
        }
        from_program(function("gravity", "/// Gravity vector G(q) = dU/dq [nq].\n", arguments({"p", "q"}, {"G"})), F::gravity);
        // Forward dynamics: whichever of the articulated-body algorithm and CRBA + RNEA + LtDL
        // (unrolled, or its loops for large trees) has fewer operations for this model.
        const Program aba = recursive_program(model_, F::forward_dynamics_aba);
        const Program crba = n_ > forward_unrolled_limit ? Program() : recursive_program(model_, F::forward_dynamics);
        const long aba_ops = program_ops(aba).total();
        const long crba_ops = n_ > forward_unrolled_limit ? forward_ops_.total() : program_ops(crba).total();
        const std::string forward_doc = "/// Accelerations ddq [nq] solving M(q) ddq = Q(u) - C(q, dq) dq - G(q)";
        const std::vector<Argument> forward_args = arguments({"p", "q", "dq", "u"}, {"ddq"});
        if (aba_ops < crba_ops) {
            add_program(function("forward_dynamics", forward_doc + " (articulated-body algorithm).\n", forward_args), aba);
        } else if (n_ > forward_unrolled_limit) {
            add_loops(function("forward_dynamics", forward_doc + " (CRBA, RNEA, LtDL along the tree).\n", forward_args),
                      {"$T M[nq * nq], L[nq * nq], inv_d[nq], Q[nq];", "$detail::mass_and_bias(p, q, dq, M, ddq);",
                       "$detail::generalized_force(p, q, dq, u, Q);", solved_bias_line, "$detail::ltdl_factor(M, L, inv_d);",
                       "$detail::ltdl_solve(L, inv_d, ddq);"},
                      forward_ops_);
        } else {
            add_program(function("forward_dynamics", forward_doc + " (CRBA, RNEA, LtDL along the tree).\n", forward_args), crba);
        }
        from_program(function("inverse_dynamics", inverse_dynamics_doc, arguments({"p", "q", "dq", "ddq"}, {"Q"})), F::inverse_dynamics);
        from_program(function("dissipative_forces", dissipative_forces_doc, arguments({"p", "q", "dq"}, {"Qd"})), F::dissipative_forces);
        from_program(function("kinetic_energy", "/// Kinetic energy K(q, dq) [J].\n", arguments({"p", "q", "dq"}, {}), true), F::kinetic_energy);
        from_program(function("potential_energy", "/// Potential energy U(q) [J].\n", arguments({"p", "q"}, {}), true), F::potential_energy);
        rhs();
        const std::string jacobian_doc = "/// Jacobians of rhs: A = df/dx [nx × nx] and B = df/du [nx × nu], column-major\n";
        const std::vector<Argument> jacobian_args = arguments({"p", "x", "u"}, {"A", "B"});
        if (loops) {
            OpCount total = forward_ops_;
            for (unsigned k = 0; k < 2 * n_; ++k) {
                total += helper_ops_["inverse_dynamics_tangent"];
                total += solve_ops_;
            }
            total += helper_ops_["generalized_force"];
            total += helper_ops_["input_map"];
            for (unsigned j = 0; j < model_.nu(); ++j) total += solve_ops_;
            add_loops(function("rhs_jacobian",
                               jacobian_doc + "/// (exact: d ddq/dx = -M^-1 d RNEA/dx at the solved ddq, one directional derivative and one LtDL "
                                              "solve a column).\n",
                               jacobian_args),
                      {"$T ddq[nq], M[nq * nq], L[nq * nq], inv_d[nq], sq[nq], sdq[nq], col[nq], Q[nq], Bu[nq * nu + 1];",
                       "$detail::mass_and_bias(p, x, x + nq, M, ddq);",
                       "$detail::generalized_force(p, x, x + nq, u, Q);",
                       solved_bias_line,
                       "$detail::ltdl_factor(M, L, inv_d);",
                       "$detail::ltdl_solve(L, inv_d, ddq);",
                       "for (int i = 0; i < nx * nx; ++i) A[i] = $T(0);",
                       "for (int i = 0; i < nx * nu; ++i) B[i] = $T(0);",
                       "for (int i = 0; i < nq; ++i) A[i + (nq + i) * nx] = $T(1);",
                       "for (int k = 0; k < nx; ++k) {",
                       "    for (int i = 0; i < nq; ++i) {",
                       "        sq[i] = $T(i == k ? 1 : 0);",
                       "        sdq[i] = $T(i + nq == k ? 1 : 0);",
                       "    }",
                       "    $detail::inverse_dynamics_tangent(p, x, x + nq, ddq, u, sq, sdq, col);",
                       "    for (int i = 0; i < nq; ++i) col[i] = -col[i];",
                       "    $detail::ltdl_solve(L, inv_d, col);",
                       "    for (int i = 0; i < nq; ++i) A[nq + i + k * nx] = col[i];",
                       "}",
                       "$detail::input_map(p, x, x + nq, Bu);",
                       "for (int j = 0; j < nu; ++j) {",
                       "    for (int i = 0; i < nq; ++i) col[i] = Bu[i + j * nq];",
                       "    $detail::ltdl_solve(L, inv_d, col);",
                       "    for (int i = 0; i < nq; ++i) B[nq + i + j * nx] = col[i];",
                       "}"},
                      total);
        } else {
            FunctionCode f = function("rhs_jacobian",
                                      jacobian_doc + "/// (exact: forward-mode derivatives of the RNEA at the solved ddq, one LtDL solve a column).\n",
                                      jacobian_args);
            from_program(std::move(f), F::rhs_jacobian, true);
        }
    }

    // ddq = Q(q, dq, u) - h, with h from mass_and_bias already in ddq and Q from generalized_force.
    static constexpr const char* solved_bias_line = "for (int i = 0; i < nq; ++i) ddq[i] = Q[i] - ddq[i];";

    // LtDL along a general tree: the walks follow tree_parent, so branches cost nothing.
    void tree_solvers() {
        add_loops(function("ltdl_factor",
                           "/// M = L^T D L along the tree (Featherstone's LTDL: leaves first, so branches make no fill-in):\n"
                           "/// L[k + nq*i] for each ancestor position i of position k, and 1/D.\n",
                           arguments({"M"}, {"L", "inv_d"})),
                  {"for (int k = 0; k < nq; ++k)",
                   "    for (int i = 0; i < nq; ++i) L[k + nq * i] = M[tree_order[k] + nq * tree_order[i]];",
                   "for (int k = nq - 1; k >= 0; --k) {",
                   "    inv_d[k] = $T(1) / L[k + nq * k];",
                   "    for (int i = tree_parent[k]; i >= 0; i = tree_parent[i]) {",
                   "        const $T a = L[k + nq * i] * inv_d[k];",
                   "        for (int j = i; j >= 0; j = tree_parent[j]) L[i + nq * j] = L[i + nq * j] - a * L[k + nq * j];",
                   "        L[k + nq * i] = a;",
                   "    }",
                   "}"},
                  {});
        add_loops(function("ltdl_solve", "/// b = M^-1 b in place, from ltdl_factor's L and 1/D.\n", arguments({"L", "inv_d"}, {"b"})),
                  {"$T y[nq];",
                   "for (int k = 0; k < nq; ++k) y[k] = b[tree_order[k]];",
                   "for (int k = nq - 1; k >= 0; --k)",
                   "    for (int i = tree_parent[k]; i >= 0; i = tree_parent[i]) y[i] = y[i] - L[k + nq * i] * y[k];",
                   "for (int k = 0; k < nq; ++k) y[k] = y[k] * inv_d[k];",
                   "for (int k = 0; k < nq; ++k)",
                   "    for (int i = tree_parent[k]; i >= 0; i = tree_parent[i]) y[k] = y[k] - L[k + nq * i] * y[i];",
                   "for (int k = 0; k < nq; ++k) b[tree_order[k]] = y[k];"},
                  {});
    }

    // A chain (every coordinate the child of the one before): the same factorization as dense
    // loops with constant bounds, which the compiler unrolls and vectorizes.
    void chain_solvers() {
        add_loops(function("ltdl_factor",
                           "/// M = L^T D L from the last coordinate up (a chain: every earlier coordinate is an ancestor):\n"
                           "/// L[k + nq*i] for i < k, and 1/D.\n",
                           arguments({"M"}, {"L", "inv_d"})),
                  {"for (int i = 0; i < nq * nq; ++i) L[i] = M[i];",
                   "for (int k = nq - 1; k >= 0; --k) {",
                   "    inv_d[k] = $T(1) / L[k + nq * k];",
                   "    for (int i = k - 1; i >= 0; --i) {",
                   "        const $T a = L[k + nq * i] * inv_d[k];",
                   "        for (int j = 0; j <= i; ++j) L[i + nq * j] = L[i + nq * j] - a * L[k + nq * j];",
                   "        L[k + nq * i] = a;",
                   "    }",
                   "}"},
                  {});
        add_loops(function("ltdl_solve", "/// b = M^-1 b in place, from ltdl_factor's L and 1/D.\n", arguments({"L", "inv_d"}, {"b"})),
                  {"for (int k = nq - 1; k >= 0; --k)",
                   "    for (int i = 0; i < k; ++i) b[i] = b[i] - L[k + nq * i] * b[k];",
                   "for (int k = 0; k < nq; ++k) b[k] = b[k] * inv_d[k];",
                   "for (int k = 0; k < nq; ++k)",
                   "    for (int i = 0; i < k; ++i) b[k] = b[k] - L[k + nq * i] * b[i];"},
                  {});
    }

    // The pieces of the loop forms (helpers: C++ namespace detail, C static). Their operation
    // counts, times the calls a loop makes, are what --stats reports for the functions built from them.
    void loop_helpers() {
        using F = DynamicsFunction;
        CoordinateTree tree = coordinate_tree(model_);
        code_.tables_doc = "/// Coordinates in tree order (parents first) and the position of each one's nearest moving\n"
                           "/// ancestor (-1: none).\n";
        code_.tables = {{"tree_order", "nq", tree.order}, {"tree_parent", "nq", tree.parent}};
        bool chain = true;
        for (unsigned k = 0; k < n_; ++k) chain = chain && tree.order[k] == static_cast<int>(k) && tree.parent[k] == static_cast<int>(k) - 1;
        adding_helpers_ = true;
        if (chain) {
            chain_solvers();  // the dense loops need no tree tables
            code_.tables[0].read = code_.tables[1].read = false;
        } else {
            tree_solvers();
        }
        from_program(function("mass_and_bias", "/// M(q) [nq × nq] (CRBA) and h = C dq + G [nq] (RNEA), sharing one set of sin/cos.\n",
                              arguments({"p", "q", "dq"}, {"M", "h"})),
                     F::mass_and_bias);
        from_program(function("inverse_dynamics_tangent", "/// Directional derivative of RNEA - Q(q, dq, u) along (sq, sdq), with ddq and u held.\n",
                              arguments({"p", "q", "dq", "ddq", "u", "sq", "sdq"}, {"dtau"})),
                     F::inverse_dynamics_tangent);
        // The generalized forces (input maps and dissipation) and B's columns dQ/du; Bu has one
        // spare entry so that a model without inputs declares no zero-length array.
        from_program(function("generalized_force", "/// Q(q, dq, u) [nq]: the inputs through their maps plus the dissipative forces.\n",
                              arguments({"p", "q", "dq", "u"}, {"Q"})),
                     F::generalized_force);
        from_program(function("input_map", "/// dQ/du [nq × nu], column-major (free of u: input maps are affine).\n",
                              arguments({"p", "q", "dq"}, {"Bu"})),
                     F::input_map);
        from_program(function("momentum_tangent", "/// Directional derivative along sq of the generalized momentum p = M(q) dq, with dq held.\n",
                              arguments({"p", "q", "dq", "sq"}, {"dp"})),
                     F::momentum_tangent);
        adding_helpers_ = false;
        // The loops of ltdl_factor and ltdl_solve make the steps of ltdl.hpp's walks: their counts.
        const LtdlOperations ltdl = ltdl_operations(tree);
        solve_ops_ = OpCount{};
        solve_ops_.multiplications = ltdl.solve_multiplications;
        solve_ops_.additions = ltdl.solve_additions;
        OpCount factor;
        factor.divisions = ltdl.factor_divisions;
        factor.multiplications = ltdl.factor_multiplications;
        factor.additions = ltdl.factor_additions;
        forward_ops_ = helper_ops_["mass_and_bias"];
        forward_ops_ += factor;
        forward_ops_ += solve_ops_;
        forward_ops_ += helper_ops_["generalized_force"];
        forward_ops_.additions += static_cast<long>(n_);
    }

    // The b of M ddq = b: Q − (C q̇ + G), as locals bound to the solve recipe's own symbols:
    // m_i_j of the recipe, b_i of b_symbols.
    std::vector<Target> mass_and_bias_targets(const CodeNames& names, const LinearSolveRecipe& solve, const std::vector<symbol>& b,
                                              bool with_bias = true) {
        std::vector<Target> t;
        for (unsigned i = 0; i < n_; ++i)
            for (unsigned j = i; j < n_; ++j) t.push_back(Target::local(solve.m(i, j), names(mech_.M(i, j))));
        if (with_bias)
            for (unsigned i = 0; i < n_; ++i) t.push_back(Target::local(b[i], names(mech_.Q(i, 0) - mech_.h(i, 0))));
        return t;
    }

    std::vector<symbol> b_symbols() const {
        std::vector<symbol> b;
        for (unsigned i = 0; i < n_; ++i) b.push_back(symbol("b_" + std::to_string(i)));
        return b;
    }

    static std::vector<ex> as_ex(const std::vector<symbol>& v) { return std::vector<ex>(v.begin(), v.end()); }

    /// A Lagrangian function from its body: the inputs are the renamed symbols of `names`.
    void finish(FunctionCode f, Body& body, const CodeNames& names) {
        body.drop_dead_locals();
        f.inputs = names.slots();
        f.statements = std::move(body.statements());
        add(std::move(f), body.before(), body.after());
    }

    // One target per entry, written to array[i + j*rows]: column-major.
    static std::vector<Target> column_major_targets(const std::string& array, const matrix& m, const CodeNames& names) {
        std::vector<Target> t;
        for (unsigned j = 0; j < m.cols(); ++j)
            for (unsigned i = 0; i < m.rows(); ++i) t.push_back(Target::store(array, i + j * m.rows(), names(m(i, j))));
        return t;
    }

    void mass_matrix() {
        CodeNames names(model_, false);
        Body body(options_.cse);
        body.block(column_major_targets("M", mech_.M, names));
        finish(function("mass_matrix", "/// Mass matrix M(q) [nq × nq], symmetric positive definite.\n", arguments({"p", "q"}, {"M"})), body, names);
    }

    void coriolis_matrix() {
        CodeNames names(model_, false);
        Body body(options_.cse);
        body.block(column_major_targets("C", mech_.C, names));
        finish(function("coriolis_matrix", "/// Coriolis matrix C(q, dq) [nq × nq] from the Christoffel symbols of M: dM/dt - 2C is skew.\n",
                        arguments({"p", "q", "dq"}, {"C"})),
               body, names);
    }

    void gravity() {
        CodeNames names(model_, false);
        Body body(options_.cse);
        body.block(column_major_targets("G", mech_.G, names));
        finish(function("gravity", "/// Gravity vector G(q) = dU/dq [nq].\n", arguments({"p", "q"}, {"G"})), body, names);
    }

    void forward_dynamics() {
        CodeNames names(model_, false);
        Body body(options_.cse);
        LinearSolveRecipe solve(n_, options_.solve);
        std::vector<symbol> b = b_symbols();
        std::vector<Statement> x = solve.factor_and_solve_once(as_ex(b), "x");
        body.block(mass_and_bias_targets(names, solve, b), x);
        for (unsigned i = 0; i < n_; ++i) body.add(CodeStatement::store("ddq", i, solution(x, i)));
        finish(function("forward_dynamics", "/// Accelerations ddq [nq] solving M(q) ddq = Q(u) - C(q, dq) dq - G(q).\n",
                        arguments({"p", "q", "dq", "u"}, {"ddq"})),
               body, names);
    }

    /// The symbol tag_i among a solve's statements (the LDLᵀ recipe defines them in backward order).
    static symbol solution(const std::vector<Statement>& solve, unsigned i, const std::string& tag = "x") {
        for (const auto& s : solve)
            if (s.first.get_name() == tag + "_" + std::to_string(i)) return s.first;
        throw std::logic_error("linear solve defines no " + tag + "_" + std::to_string(i));
    }

    void inverse_dynamics() {
        CodeNames names(model_, false);
        Body body(options_.cse);
        std::vector<Target> t;
        for (unsigned i = 0; i < n_; ++i) {
            ex Qi = mech_.h(i, 0) - mech_.Qd(i, 0);
            for (unsigned j = 0; j < n_; ++j) Qi += mech_.M(i, j) * model_.coordinates[j].ddq;
            t.push_back(Target::store("Q", i, names(Qi)));
        }
        body.block(t);
        finish(function("inverse_dynamics", inverse_dynamics_doc, arguments({"p", "q", "dq", "ddq"}, {"Q"})), body, names);
    }

    void dissipative_forces() {
        CodeNames names(model_, false);
        Body body(options_.cse);
        body.block(column_major_targets("Qd", mech_.Qd, names));
        finish(function("dissipative_forces", dissipative_forces_doc, arguments({"p", "q", "dq"}, {"Qd"})), body, names);
    }

    void energies() {
        CodeNames names(model_, false);
        for (int which = 0; which < 2; ++which) {
            Body body(options_.cse);
            symbol energy("energy");
            body.block({Target::local(energy, names(which == 0 ? mech_.K : mech_.U))});
            body.add(CodeStatement::give(energy));
            if (which == 0)
                finish(function("kinetic_energy", "/// Kinetic energy K(q, dq) [J].\n", arguments({"p", "q", "dq"}, {}), true), body, names);
            else
                finish(function("potential_energy", "/// Potential energy U(q) [J].\n", arguments({"p", "q"}, {}), true), body, names);
        }
    }

    void rhs() {
        OpCount before, after;
        for (const auto& s : stats_)
            if (s.function == "forward_dynamics") {
                before = s.before;
                after = s.after;
            }
        FunctionCode f = function("rhs", "/// State derivative dx = f(x, u) [nx] for x = [q; dq].\n", arguments({"p", "x", "u"}, {"dx"}));
        f.loops = {"for (int i = 0; i < nq; ++i) dx[i] = x[nq + i];", "$api::forward_dynamics(p, x, x + nq, u, dx + nq);"};
        add(std::move(f), before, after);
    }

    // ∂ddq/∂q_k = M⁻¹ (∂b/∂q_k − (∂M/∂q_k) ddq), ∂ddq/∂dq_k = M⁻¹ ∂b/∂dq_k, ∂ddq/∂u_j = M⁻¹ ∂b/∂u_j,
    // with b = Q − h: one factorization of M, 2 nq + nu solves.
    void rhs_jacobian() {
        CodeNames names(model_, true);
        Body body(options_.cse);
        LinearSolveRecipe solve(n_, options_.solve);
        std::vector<symbol> bs = b_symbols();
        auto x = solve.solve(as_ex(bs), "x");

        // The late targets refer to ddq through the solve's own x_i symbols.
        GiNaC::exmap to_solution;
        for (unsigned i = 0; i < n_; ++i) to_solution[model_.coordinates[i].ddq] = solution(x, i);

        matrix b(n_, 1);
        for (unsigned i = 0; i < n_; ++i) b(i, 0) = mech_.Q(i, 0) - mech_.h(i, 0);
        struct Column {
            std::string tag;
            unsigned a_column;
            bool in_B;
            std::vector<ex> rhs;
            std::vector<symbol> entries;  // the local holding each nonzero rhs entry
        };
        std::vector<Column> columns;
        for (unsigned k = 0; k < n_; ++k) {
            const auto& c = model_.coordinates[k];
            Column dq_col{"s" + std::to_string(k), n_ + k, false, {}, {}}, q_col{"r" + std::to_string(k), k, false, {}, {}};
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
            Column w{"w" + std::to_string(j), j, true, {}, {}};
            for (unsigned i = 0; i < n_; ++i) w.rhs.push_back(b(i, 0).diff(model_.inputs[j].symbol));
            columns.push_back(w);
        }
        // The late targets: every nonzero right-hand side entry, with ddq replaced by x_i.
        std::vector<Target> late;
        bool needs_ddq = false;  // only through (∂M/∂q) ddq: with a constant M, no solve for ddq
        for (auto& col : columns)
            for (unsigned i = 0; i < n_; ++i) {
                col.rhs[i] = GiNaC::expand(col.rhs[i]);
                col.entries.push_back(symbol(col.tag + "_" + std::to_string(i)));
                if (col.rhs[i].is_zero()) continue;
                for (const auto& c : model_.coordinates) needs_ddq = needs_ddq || col.rhs[i].has(c.ddq);
                late.push_back(Target::local(col.entries[i], names(col.rhs[i].subs(to_solution))));
            }
        std::vector<Statement> middle = solve.factor();
        if (needs_ddq) middle.insert(middle.end(), x.begin(), x.end());
        body.block(mass_and_bias_targets(names, solve, bs, needs_ddq), middle, late);

        const unsigned nx = 2 * n_;
        body.add(CodeStatement::fill("A", {"nx", "nx"}, 0));
        body.add(CodeStatement::fill("B", {"nx", "nu"}, 0));
        for (unsigned i = 0; i < n_; ++i) body.add(CodeStatement::store("A", i + (n_ + i) * nx, 1));
        for (const auto& col : columns) {
            bool any = false;
            std::vector<ex> rhs;
            for (unsigned i = 0; i < n_; ++i) {
                any = any || !col.rhs[i].is_zero();
                rhs.push_back(col.rhs[i].is_zero() ? ex(0) : ex(col.entries[i]));
            }
            if (!any) continue;
            std::vector<Statement> y = solve.solve(rhs, "y" + col.tag);
            body.plain(y);
            for (unsigned i = 0; i < n_; ++i) {
                unsigned index = (n_ + i) + col.a_column * nx;  // rows nq.. of A or B, both nx rows
                body.add(CodeStatement::store(col.in_B ? "B" : "A", index, solution(y, i, "y" + col.tag)));
            }
        }
        finish(function("rhs_jacobian", "/// Jacobians of rhs: A = df/dx [nx × nx] and B = df/du [nx × nu], column-major.\n",
                        arguments({"p", "x", "u"}, {"A", "B"})),
               body, names);
    }

    const Model& model_;
    const Mechanics& mech_;
    bool recursive_;
    const GenerateOptions& options_;
    unsigned n_;
    ModelCode code_;
    bool adding_helpers_ = false;
    std::vector<FunctionStats> stats_;
    std::map<std::string, OpCount> helper_ops_;  // of the loop forms' pieces
    OpCount solve_ops_, forward_ops_;
};

}  // namespace

SolveMethod default_solve_method(std::size_t nq) { return nq <= 3 ? SolveMethod::closed_form : SolveMethod::ldlt; }

GeneratedHeader generate_header(const Model& model, const Mechanics& mech, const GenerateOptions& options) {
    return CodeBuilder(model, &mech, options).build();
}

GeneratedHeader generate_recursive_header(const Model& model, const GenerateOptions& options) {
    return CodeBuilder(model, nullptr, options).build();
}

}  // namespace derive
