// The Python module of one generated model (pybind11 + NumPy). Compiled once per model with
// -DDERIVE_MODEL_HEADER="<name>.hpp" -DDERIVE_MODEL_NAMESPACE=<name>; the module is named <name>.
//
// Every function takes one state (q of shape (nq,)) or a batch (shape (N, nq)): the loop over N
// runs in C++. A 1-D argument next to batched ones is used for every state of the batch (e.g.
// one u for N states). Matrices come back as (nq, nq) or (N, nq, nq) NumPy arrays indexed
// [i, j] as the paper writes them (the generated code's column-major layout, via strides).
// Wrong shapes, non-finite numbers and non-numeric arguments raise ValueError or TypeError
// naming the argument and the shape it needs; nothing reaches the generated code unchecked.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cmath>
#include <algorithm>
#include <cstddef>
#include <deque>
#include <string>
#include <vector>

#include DERIVE_MODEL_HEADER

namespace py = pybind11;
namespace model = DERIVE_MODEL_NAMESPACE;

namespace {

using Params = model::Params<double>;
using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;

std::string shape_text(const std::vector<py::ssize_t>& shape) {
    std::string s = "(";
    for (std::size_t i = 0; i < shape.size(); ++i) s += (i ? ", " : "") + std::to_string(shape[i]);
    return s + (shape.size() == 1 ? ",)" : ")");
}

/// One array argument: (n,) for one state or (N, n) for a batch.
struct Argument {
    Array array;
    const double* data = nullptr;
    bool batched = false;
    py::ssize_t count = 1;  // N
    int n = 0;
    const double* at(py::ssize_t k) const { return batched ? data + k * n : data; }
};

/// Collects the array arguments of one call, checks them, and decides the batch size.
class Call {
public:
    /// `optional`: None stands for zeros (the inputs u: "no input").
    Argument& add(py::handle object, const char* name, int n, bool optional = false) {
        std::string expected = std::string(name) + " must have shape (" + std::to_string(n) + ",) or (N, " + std::to_string(n) + ")";
        py::array_t<double> zeros;
        if (object.is_none()) {
            if (!optional) throw py::type_error(expected + ", got None");
            zeros = py::array_t<double>(n);
            std::fill_n(zeros.mutable_data(), n, 0.0);
            object = zeros;
        }
        if (py::isinstance<py::str>(object) || py::isinstance<py::bytes>(object))
            throw py::type_error(expected + " and real numbers, got a string");
        // numpy.asarray first, so that the element type can be checked before any cast: a
        // complex, string or object array is a type error, not a silent conversion.
        py::array raw;
        try {
            raw = py::module_::import("numpy").attr("asarray")(object);
        } catch (py::error_already_set& e) {  // ragged lists, objects NumPy cannot read
            if (e.matches(PyExc_ValueError)) throw py::value_error(expected + ": " + e.what());
            throw py::type_error(expected + ": " + e.what());
        }
        char kind = raw.dtype().kind();
        if (kind != 'f' && kind != 'i' && kind != 'u' && kind != 'b')
            throw py::type_error(expected + " and real numbers, got dtype " + std::string(py::str(raw.dtype())));
        std::vector<py::ssize_t> shape(raw.shape(), raw.shape() + raw.ndim());
        if ((raw.ndim() != 1 && raw.ndim() != 2) || shape.back() != n) throw py::value_error(expected + ", got " + shape_text(shape));
        Argument a;
        a.array = Array::ensure(raw);
        if (!a.array) throw py::type_error(expected + " and real numbers");
        a.data = a.array.data();
        a.n = n;
        a.batched = raw.ndim() == 2;
        a.count = a.batched ? shape[0] : 1;
        for (py::ssize_t i = 0; i < a.array.size(); ++i)
            if (!std::isfinite(a.data[i])) throw py::value_error(std::string(name) + " contains NaN or Inf (at flat index " + std::to_string(i) + ")");
        if (a.batched) {
            if (batched_ && a.count != count_)
                throw py::value_error(std::string(name) + " has " + std::to_string(a.count) + " states but " + first_ + " has " +
                                      std::to_string(count_) + ": batched arguments need the same N");
            if (!batched_) first_ = name;
            batched_ = true;
            count_ = a.count;
        }
        arguments_.push_back(a);
        return arguments_.back();
    }

    bool batched() const { return batched_; }
    py::ssize_t count() const { return count_; }

    /// An output with `dims` per state ({} a scalar, {n} a vector, {rows, cols} a matrix), in the
    /// generated code's column-major layout, exposed through strides.
    py::array_t<double> output(const std::vector<py::ssize_t>& dims) const {
        std::vector<py::ssize_t> shape, strides;
        py::ssize_t stride = static_cast<py::ssize_t>(sizeof(double));
        for (py::ssize_t d : dims) {
            shape.push_back(d);
            strides.push_back(stride);
            stride *= std::max<py::ssize_t>(d, 1);
        }
        if (batched_) {
            shape.insert(shape.begin(), count_);
            strides.insert(strides.begin(), stride);
        }
        return py::array_t<double>(shape, strides);
    }

private:
    std::deque<Argument> arguments_;  // (stable references) owns the converted arrays while the call runs
    bool batched_ = false;
    py::ssize_t count_ = 1;
    std::string first_;
};

double* out_at(py::array_t<double>& out, py::ssize_t k, py::ssize_t per_state) { return out.mutable_data() + k * per_state; }

/// The value returned for a scalar output: a float for one state, an (N,) array for a batch.
py::object scalar_result(const Call& call, py::array_t<double>& out) {
    if (call.batched()) return std::move(out);
    return py::float_(out.data()[0]);
}

}  // namespace

PYBIND11_MODULE(DERIVE_MODEL_NAMESPACE, m) {
    m.doc() = "Equations of motion of the model '" PYBIND11_TOSTRING(DERIVE_MODEL_NAMESPACE) "', generated by derive. "
              "Arrays: one state (shape (n,)) or a batch (shape (N, n)); matrices indexed [i, j].";
    constexpr int nq = model::nq, nu = model::nu, nx = model::nx;
    m.attr("nq") = nq;
    m.attr("nu") = nu;
    m.attr("nx") = nx;
    m.attr("np") = model::np;
    auto names = [](const char* const* list) {
        py::list out;
        for (; *list; ++list) out.append(*list);
        return py::tuple(out);
    };
    m.attr("coordinate_names") = names(model::coordinate_names);
    m.attr("input_names") = names(model::input_names);
    m.attr("parameter_names") = names(model::parameter_names);

    py::class_<Params> params(m, "Params", "The model's parameters, as attributes; the defaults are the model file's values.");
    params.def(py::init([](const py::kwargs& values) {
                   Params p;
                   for (auto item : values) {
                       std::string key = py::str(item.first);
                       bool found = false;
                       for (int i = 0; i < model::np; ++i)
                           if (key == model::parameter_names[i]) {
                               if (!py::isinstance<py::float_>(item.second) && !py::isinstance<py::int_>(item.second))
                                   throw py::type_error("parameter " + key + " must be a number, got " +
                                                        std::string(py::str(py::type::of(item.second).attr("__name__"))));
                               double v = item.second.cast<double>();
                               if (!std::isfinite(v)) throw py::value_error("parameter " + key + " must be finite");
                               *model::parameter(p, i) = v;
                               found = true;
                           }
                       if (!found) throw py::type_error("Params() got an unknown parameter '" + key + "'");
                   }
                   return p;
               }),
               "Params(**values): the defaults, with the given parameters replaced (e.g. Params(m1=0.3)).");
    for (int i = 0; i < model::np; ++i) {
        std::string name = model::parameter_names[i];
        params.def_property(
            name.c_str(), [i](Params& p) { return *model::parameter(p, i); },
            [i, name](Params& p, double v) {
                if (!std::isfinite(v)) throw py::value_error("parameter " + name + " must be finite");
                *model::parameter(p, i) = v;
            });
    }
    params.def("__repr__", [](Params& p) {
        std::string s = "Params(";
        for (int i = 0; i < model::np; ++i) s += std::string(i ? ", " : "") + model::parameter_names[i] + "=" + std::string(py::repr(py::float_(*model::parameter(p, i))));
        return s + ")";
    });
    params.def("to_dict", [](Params& p) {
        py::dict d;
        for (int i = 0; i < model::np; ++i) d[model::parameter_names[i]] = *model::parameter(p, i);
        return d;
    });

    const auto p_default = py::arg("p") = Params();

    m.def(
        "mass_matrix",
        [](py::handle q, const Params& p) {
            Call call;
            const Argument& aq = call.add(q, "q", nq);
            auto out = call.output({nq, nq});
            for (py::ssize_t k = 0; k < call.count(); ++k) model::mass_matrix(p, aq.at(k), out_at(out, k, nq * nq));
            return out;
        },
        py::arg("q"), p_default, "M(q), shape (nq, nq) or (N, nq, nq).");
    m.def(
        "coriolis_matrix",
        [](py::handle q, py::handle dq, const Params& p) {
            Call call;
            const Argument& aq = call.add(q, "q", nq);
            const Argument& adq = call.add(dq, "dq", nq);
            auto out = call.output({nq, nq});
            for (py::ssize_t k = 0; k < call.count(); ++k) model::coriolis_matrix(p, aq.at(k), adq.at(k), out_at(out, k, nq * nq));
            return out;
        },
        py::arg("q"), py::arg("dq"), p_default, "C(q, dq) from the Christoffel symbols, shape (nq, nq) or (N, nq, nq).");
    m.def(
        "gravity",
        [](py::handle q, const Params& p) {
            Call call;
            const Argument& aq = call.add(q, "q", nq);
            auto out = call.output({nq});
            for (py::ssize_t k = 0; k < call.count(); ++k) model::gravity(p, aq.at(k), out_at(out, k, nq));
            return out;
        },
        py::arg("q"), p_default, "G(q) = dU/dq, shape (nq,) or (N, nq).");
    m.def(
        "forward_dynamics",
        [](py::handle q, py::handle dq, py::handle u, const Params& p) {
            Call call;
            const Argument& aq = call.add(q, "q", nq);
            const Argument& adq = call.add(dq, "dq", nq);
            const Argument& au = call.add(u, "u", nu, true);
            auto out = call.output({nq});
            for (py::ssize_t k = 0; k < call.count(); ++k) model::forward_dynamics(p, aq.at(k), adq.at(k), au.at(k), out_at(out, k, nq));
            return out;
        },
        py::arg("q"), py::arg("dq"), py::arg("u") = py::none(), p_default,
        "ddq solving M ddq + C dq + G = Q(u), shape (nq,) or (N, nq); u=None is zero input.");
    m.def(
        "inverse_dynamics",
        [](py::handle q, py::handle dq, py::handle ddq, const Params& p) {
            Call call;
            const Argument& aq = call.add(q, "q", nq);
            const Argument& adq = call.add(dq, "dq", nq);
            const Argument& addq = call.add(ddq, "ddq", nq);
            auto out = call.output({nq});
            for (py::ssize_t k = 0; k < call.count(); ++k) model::inverse_dynamics(p, aq.at(k), adq.at(k), addq.at(k), out_at(out, k, nq));
            return out;
        },
        py::arg("q"), py::arg("dq"), py::arg("ddq"), p_default,
        "M ddq + C dq + G - Qd: the generalized forces the inputs must supply, shape (nq,) or (N, nq).");
    m.def(
        "dissipative_forces",
        [](py::handle q, py::handle dq, const Params& p) {
            Call call;
            const Argument& aq = call.add(q, "q", nq);
            const Argument& adq = call.add(dq, "dq", nq);
            auto out = call.output({nq});
            for (py::ssize_t k = 0; k < call.count(); ++k) model::dissipative_forces(p, aq.at(k), adq.at(k), out_at(out, k, nq));
            return out;
        },
        py::arg("q"), py::arg("dq"), p_default,
        "Qd(q, dq): damping, smoothed Coulomb friction and -dR/ddq, shape (nq,) or (N, nq); Qd . dq <= 0.");
    m.def(
        "kinetic_energy",
        [](py::handle q, py::handle dq, const Params& p) {
            Call call;
            const Argument& aq = call.add(q, "q", nq);
            const Argument& adq = call.add(dq, "dq", nq);
            auto out = call.output({});
            for (py::ssize_t k = 0; k < call.count(); ++k) *out_at(out, k, 1) = model::kinetic_energy(p, aq.at(k), adq.at(k));
            return scalar_result(call, out);
        },
        py::arg("q"), py::arg("dq"), p_default, "K(q, dq): a float, or shape (N,).");
    m.def(
        "potential_energy",
        [](py::handle q, const Params& p) {
            Call call;
            const Argument& aq = call.add(q, "q", nq);
            auto out = call.output({});
            for (py::ssize_t k = 0; k < call.count(); ++k) *out_at(out, k, 1) = model::potential_energy(p, aq.at(k));
            return scalar_result(call, out);
        },
        py::arg("q"), p_default, "U(q): a float, or shape (N,).");
    m.def(
        "rhs",
        [](py::handle x, py::handle u, const Params& p) {
            Call call;
            const Argument& ax = call.add(x, "x", nx);
            const Argument& au = call.add(u, "u", nu, true);
            auto out = call.output({nx});
            for (py::ssize_t k = 0; k < call.count(); ++k) model::rhs(p, ax.at(k), au.at(k), out_at(out, k, nx));
            return out;
        },
        py::arg("x"), py::arg("u") = py::none(), p_default, "dx/dt = [dq; ddq] at x = [q; dq], shape (nx,) or (N, nx).");
    m.def(
        "rhs_jacobian",
        [](py::handle x, py::handle u, const Params& p) {
            Call call;
            const Argument& ax = call.add(x, "x", nx);
            const Argument& au = call.add(u, "u", nu, true);
            auto a = call.output({nx, nx});
            auto b = call.output({nx, nu});
            for (py::ssize_t k = 0; k < call.count(); ++k)
                model::rhs_jacobian(p, ax.at(k), au.at(k), out_at(a, k, nx * nx), out_at(b, k, nx * nu));
            return py::make_tuple(a, b);
        },
        py::arg("x"), py::arg("u") = py::none(), p_default,
        "(A, B) = (d rhs/dx, d rhs/du): shapes (nx, nx), (nx, nu), or with a leading N.");
}
