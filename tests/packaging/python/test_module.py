"""The Python modules of the generated models: API, values equal to the C++ header's, batches, errors."""
import os
import subprocess

import numpy as np
import pytest


def states(m, n, seed=1):
    rng = np.random.default_rng(seed)
    return rng.uniform(-3, 3, (n, m.nx)), rng.uniform(-1, 1, (n, m.nu))


def test_attributes_and_names_follow_the_model_file(model):
    f = model.model_file
    assert model.nq == len(f["coordinates"]) and model.nx == 2 * model.nq
    assert model.coordinate_names == tuple(c["name"] for c in f["coordinates"])
    assert model.input_names == tuple(sorted(i["name"] for i in f.get("inputs", [])))
    assert model.nu == len(model.input_names)
    assert model.parameter_names == tuple(sorted(f["parameters"]))
    assert model.np == len(model.parameter_names)


def test_params_defaults_are_the_model_files_values(model):
    p = model.Params()
    for name, spec in model.model_file["parameters"].items():
        assert getattr(p, name) == spec["value"]
    assert p.to_dict() == {n: s["value"] for n, s in model.model_file["parameters"].items()}
    name = model.parameter_names[0]
    q = model.Params(**{name: 2.5})
    assert getattr(q, name) == 2.5
    assert getattr(model.Params(), name) == model.model_file["parameters"][name]["value"]  # a copy, not shared state
    setattr(p, name, 3.0)
    assert getattr(p, name) == 3.0
    assert name + "=3.0" in repr(p)


def test_values_equal_the_cpp_headers(model):
    """Against a C++ program compiled from the same header: the same code, so the same numbers.
    Tolerance 4 ulp-scale relative (1e-15 * (1 + |value|)): the module and the program are compiled
    separately (LTO, different inlining), and without -ffast-math the results may still differ in
    the last bit where the compiler contracts differently; they do not differ beyond that."""
    program = os.environ.get(f"DERIVE_REFERENCE_{model.__name__}")
    if not program:
        pytest.skip("reference program not given (run from CTest)")
    x, u = states(model, 50)
    text = "\n".join(" ".join(f"{v:.17g}" for v in np.concatenate([xi, ui])) for xi, ui in zip(x, u))
    out = subprocess.run([program], input=text, capture_output=True, text=True, check=True).stdout
    ref = np.array([[float(v) for v in line.split()] for line in out.splitlines()])
    nq, nu, nx = model.nq, model.nu, model.nx
    q, dq = x[:, :nq], x[:, nq:]
    ddq = model.forward_dynamics(q, dq, u)
    A, B = model.rhs_jacobian(x, u)
    ours = np.hstack([
        model.mass_matrix(q).transpose(0, 2, 1).reshape(len(x), -1),  # column-major, as the header
        model.coriolis_matrix(q, dq).transpose(0, 2, 1).reshape(len(x), -1),
        model.gravity(q), ddq, model.inverse_dynamics(q, dq, ddq), model.dissipative_forces(q, dq),
        model.kinetic_energy(q, dq)[:, None], model.potential_energy(q)[:, None],
        model.rhs(x, u), A.transpose(0, 2, 1).reshape(len(x), -1), B.transpose(0, 2, 1).reshape(len(x), -1)])
    assert ours.shape == ref.shape == (50, 2 * nq * nq + 4 * nq + 2 + nx + nx * nx + nx * nu)
    np.testing.assert_allclose(ours, ref, rtol=1e-15, atol=1e-15)


def hand_mass_matrix(p, theta1):
    """The paper's M of eq. (35) (its I_o is I0), written out by hand."""
    s, c = np.sin(theta1), np.cos(theta1)
    return np.array([[p.I0 + p.m1 * p.L0**2 + p.m1 * p.l1**2 * s**2, p.m1 * p.L0 * p.l1 * c],
                     [p.m1 * p.L0 * p.l1 * c, p.I1 + p.m1 * p.l1**2]])


def test_mass_matrix_is_the_papers(furuta):
    p = furuta.Params(m1=0.31)
    for theta1 in [0.0, 0.4, -2.0, 3.0]:
        np.testing.assert_allclose(furuta.mass_matrix([0.7, theta1], p), hand_mass_matrix(p, theta1), rtol=1e-14)
    # Coriolis: entry [i, j] as printed, not transposed (C[0, 1] carries -m1 L0 l1 sin(theta1) dtheta1).
    C = furuta.coriolis_matrix([0.0, 0.5], [0.0, 2.0])
    p = furuta.Params()
    assert C[0, 1] == pytest.approx(-p.m1 * p.L0 * p.l1 * np.sin(0.5) * 2.0, rel=1e-14)
    assert C[1, 0] == pytest.approx(0.0, abs=1e-15)


def test_a_batch_equals_one_call_per_state_and_1d_arguments_broadcast(model):
    x, u = states(model, 7)
    q, dq = x[:, :model.nq], x[:, model.nq:]
    batch = model.forward_dynamics(q, dq, u)
    assert batch.shape == (7, model.nq)
    for k in range(7):
        np.testing.assert_array_equal(batch[k], model.forward_dynamics(q[k], dq[k], u[k]))
        assert model.kinetic_energy(q[k], dq[k]) == model.kinetic_energy(q, dq)[k]
    np.testing.assert_array_equal(model.forward_dynamics(q, dq, u[0]), model.forward_dynamics(q, dq, np.tile(u[0], (7, 1))))
    A, B = model.rhs_jacobian(x, u)
    assert A.shape == (7, model.nx, model.nx) and B.shape == (7, model.nx, model.nu)
    assert model.mass_matrix(q[:0]).shape == (0, model.nq, model.nq)
    assert isinstance(model.potential_energy(q[0]), float)
    np.testing.assert_array_equal(model.rhs(x[0]), model.rhs(x[0], np.zeros(model.nu)))  # u=None: zero input


def test_lists_ints_and_float32_are_accepted(furuta):
    np.testing.assert_allclose(furuta.gravity([0, 1]), furuta.gravity(np.array([0.0, 1.0], dtype=np.float32)))
    np.testing.assert_array_equal(furuta.gravity(np.array([0.0, 1.0])[::1]), furuta.gravity([0.0, 1.0]))
    strided = np.zeros((3, 4))[:, ::2]  # not contiguous
    assert furuta.mass_matrix(strided).shape == (3, 2, 2)


@pytest.mark.parametrize("call, message", [
    (lambda m: m.mass_matrix([1.0, 2.0, 3.0]), r"q must have shape \(2,\) or \(N, 2\), got \(3,\)"),
    (lambda m: m.mass_matrix(np.zeros((2, 2, 2))), r"q must have shape \(2,\) or \(N, 2\), got \(2, 2, 2\)"),
    (lambda m: m.mass_matrix(1.0), r"q must have shape \(2,\) or \(N, 2\), got \(\)"),
    (lambda m: m.rhs(np.zeros(3), [0.0]), r"x must have shape \(4,\) or \(N, 4\), got \(3,\)"),
    (lambda m: m.forward_dynamics([0, 0], [0, 0], [0.0, 1.0]), r"u must have shape \(1,\) or \(N, 1\), got \(2,\)"),
    (lambda m: m.forward_dynamics(np.zeros((3, 2)), np.zeros((4, 2))), r"dq has 4 states but q has 3"),
    (lambda m: m.gravity([0.0, np.nan]), r"q contains NaN or Inf"),
    (lambda m: m.rhs([0, 0, np.inf, 0]), r"x contains NaN or Inf"),
    (lambda m: m.Params(m1=float("nan")), r"parameter m1 must be finite"),
    (lambda m: m.mass_matrix([[0.0, 1.0], [2.0]]), r"q must have shape \(2,\) or \(N, 2\): .*inhomogeneous"),
    (lambda m: m.rhs_jacobian(np.zeros((5, 4)), np.zeros((6, 1))), r"u has 6 states but x has 5"),
])
def test_bad_values_raise_value_error_with_the_expected_shape(furuta, call, message):
    with pytest.raises(ValueError, match=message):
        call(furuta)


@pytest.mark.parametrize("call, message", [
    (lambda m: m.mass_matrix("ab"), r"q must have shape \(2,\) or \(N, 2\) and real numbers, got a string"),
    (lambda m: m.mass_matrix(["a", "b"]), r"q must have shape .* and real numbers, got dtype <U1"),
    (lambda m: m.mass_matrix([1j, 0]), r"q must have shape .* and real numbers, got dtype complex128"),
    (lambda m: m.mass_matrix([None, 0]), r"got dtype object"),
    (lambda m: m.mass_matrix([0, 0], p={"m1": 1}), r"incompatible function arguments"),
    (lambda m: m.mass_matrix(), r"incompatible function arguments"),
    (lambda m: m.Params(mass=1.0), r"unknown parameter 'mass'"),
    (lambda m: m.Params(m1="heavy"), r"parameter m1 must be a number, got str"),
    (lambda m: m.forward_dynamics([0, 0], [0, 0], None) if m.nu == 0 else m.forward_dynamics([0, 0], None, [0.0]),
     r"dq must have shape \(2,\) or \(N, 2\), got None"),
])
def test_bad_types_raise_type_error(furuta, call, message):
    with pytest.raises(TypeError, match=message):
        call(furuta)


def test_setting_a_parameter_to_nan_or_a_string_is_refused(furuta):
    p = furuta.Params()
    with pytest.raises(ValueError, match="parameter g must be finite"):
        p.g = float("inf")
    with pytest.raises(TypeError):
        p.g = "strong"
    assert p.g == 9.81
