// The double-precision evaluator of programs: each value compiled once to a small stack code.
#include "recursive/program_evaluator.hpp"

#include <cmath>
#include <stdexcept>

namespace derive {

using GiNaC::ex;
using GiNaC::is_a;

namespace {

bool is_integer_numeric(const ex& e) { return is_a<GiNaC::numeric>(e) && GiNaC::ex_to<GiNaC::numeric>(e).is_integer(); }

}  // namespace

ProgramEvaluator::ProgramEvaluator(const Program& program, const std::vector<GiNaC::ex>& inputs) : ninputs_(inputs.size()) {
    int slot = 0;
    for (const auto& s : inputs) slot_of_[s] = slot++;
    for (const auto& st : program.statements()) {
        std::vector<Op> code;
        compile(st.value, code);
        statement_code_.push_back(std::move(code));
        slot_of_[st.name] = slot++;
    }
    for (const auto& o : program.outputs()) {
        std::vector<Op> code;
        compile(o.value, code);
        output_code_.push_back(std::move(code));
    }
}

void ProgramEvaluator::compile(const ex& e, std::vector<Op>& code) {
    if (is_a<GiNaC::symbol>(e)) {
        auto it = slot_of_.find(e);
        if (it == slot_of_.end()) throw std::logic_error("program evaluator: unbound symbol " + GiNaC::ex_to<GiNaC::symbol>(e).get_name());
        code.push_back({Op::slot, 0, it->second});
    } else if (is_a<GiNaC::numeric>(e) || is_a<GiNaC::constant>(e)) {
        ex v = GiNaC::evalf(e);
        code.push_back({Op::constant, GiNaC::ex_to<GiNaC::numeric>(v).to_double(), 0});
    } else if (is_a<GiNaC::add>(e) || is_a<GiNaC::mul>(e)) {
        for (std::size_t i = 0; i < e.nops(); ++i) compile(e.op(i), code);
        code.push_back({is_a<GiNaC::add>(e) ? Op::add : Op::mul, 0, static_cast<int>(e.nops())});
    } else if (is_a<GiNaC::power>(e)) {
        compile(e.op(0), code);
        if (is_integer_numeric(e.op(1))) {
            code.push_back({Op::powi, GiNaC::ex_to<GiNaC::numeric>(e.op(1)).to_double(), 0});
        } else {
            compile(e.op(1), code);
            code.push_back({Op::powr, 0, 0});
        }
    } else if (is_a<GiNaC::function>(e)) {
        std::string name = GiNaC::ex_to<GiNaC::function>(e).get_name();
        compile(e.op(0), code);
        Op::Kind k = name == "sin" ? Op::sin : name == "cos" ? Op::cos : name == "tan" ? Op::tan : name == "exp" ? Op::exp
                     : name == "log" ? Op::log : name == "abs" ? Op::abs : throw std::logic_error("program evaluator: function " + name);
        code.push_back({k, 0, 0});
    } else {
        throw std::logic_error("program evaluator: unsupported expression");
    }
}

double ProgramEvaluator::eval(const std::vector<Op>& code, const std::vector<double>& slots) const {
    thread_local std::vector<double> stack;
    if (stack.size() < code.size() + 1) stack.resize(code.size() + 1);  // a stack never outgrows its code
    std::size_t top = 0;
    for (const Op& op : code) {
        switch (op.kind) {
            case Op::slot: stack[top++] = slots[static_cast<std::size_t>(op.arg)]; break;
            case Op::constant: stack[top++] = op.value; break;
            case Op::add: {
                double s = 0;
                for (int i = 0; i < op.arg; ++i) s += stack[--top];
                stack[top++] = s;
                break;
            }
            case Op::mul: {
                double s = 1;
                for (int i = 0; i < op.arg; ++i) s *= stack[--top];
                stack[top++] = s;
                break;
            }
            case Op::powi: stack[top - 1] = std::pow(stack[top - 1], op.value); break;
            case Op::powr: --top; stack[top - 1] = std::pow(stack[top - 1], stack[top]); break;
            case Op::sin: stack[top - 1] = std::sin(stack[top - 1]); break;
            case Op::cos: stack[top - 1] = std::cos(stack[top - 1]); break;
            case Op::tan: stack[top - 1] = std::tan(stack[top - 1]); break;
            case Op::sqrt: stack[top - 1] = std::sqrt(stack[top - 1]); break;
            case Op::exp: stack[top - 1] = std::exp(stack[top - 1]); break;
            case Op::log: stack[top - 1] = std::log(stack[top - 1]); break;
            case Op::abs: stack[top - 1] = std::fabs(stack[top - 1]); break;
        }
    }
    return stack[0];
}

std::vector<double> ProgramEvaluator::run(const std::vector<double>& inputs) const {
    std::vector<double> slots(inputs);
    slots.resize(ninputs_ + statement_code_.size());
    for (std::size_t i = 0; i < statement_code_.size(); ++i) slots[ninputs_ + i] = eval(statement_code_[i], slots);
    std::vector<double> out;
    for (const auto& code : output_code_) out.push_back(eval(code, slots));
    return out;
}

}  // namespace derive
