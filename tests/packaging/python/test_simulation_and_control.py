"""SciPy on the generated dynamics: the paper's experiment with solve_ivp, and LQR at the upright position."""
import csv
import os
import subprocess

import numpy as np
import pytest
from scipy.integrate import solve_ivp
from scipy.linalg import solve_continuous_are

import furuta_paper as fp


def paper_torque(t):
    """Section 7: tau = 0 until 0.2 s, 0.5 N m after."""
    return np.array([0.5 if t >= 0.2 else 0.0])


def test_solve_ivp_on_rhs_reproduces_the_paper_experiment(tmp_path):
    """The experiment of examples/paper_experiment (upright at rest, the torque step at 0.2 s, 5 s),
    integrated by SciPy through the module, against the C++ runtime's run of the same model.
    Both integrate to rtol 1e-10 in two pieces split at the step (no step crosses it). Over the
    first second the pendulum is slow and the two agree to 1e-6 (relative to 1 + |x|: the
    tolerances' error, ~1e-8, with margin); later the fast oscillation amplifies any difference,
    so after that the check is the physics of Fig. 12: it falls and swings around -3pi/2."""
    t_eval = np.round(np.arange(0, 501) * 0.01, 10)
    x = np.zeros(4)
    pieces = []
    for t0, t1 in [(0.0, 0.2), (0.2, 5.0)]:
        ts = t_eval[(t_eval >= t0) & (t_eval <= t1)]
        u = paper_torque(t0)
        sol = solve_ivp(lambda t, y: fp.rhs(y, u), (t0, t1), x, method="DOP853", t_eval=ts, rtol=1e-10, atol=1e-12)
        assert sol.success
        pieces.append(sol.y.T if t0 == 0 else sol.y.T[1:])
        x = sol.y[:, -1]
    ours = np.vstack(pieces)
    assert ours.shape == (501, 4)
    assert np.max(np.abs(ours[:20])) == 0.0  # at rest upright until the torque starts

    program = os.environ.get("PAPER_EXPERIMENT")
    if program:
        out = tmp_path / "run.csv"
        subprocess.run([program, "--rtol", "1e-10", "--atol", "1e-12", "--out", str(out)], check=True, capture_output=True)
        with open(out) as f:
            rows = list(csv.DictReader(f))
        ref = np.array([[float(r[k]) for k in ("theta0", "theta1", "dtheta0", "dtheta1")] for r in rows])
        assert ref.shape == ours.shape
        first_second = slice(0, 101)
        err = np.max(np.abs(ours[first_second] - ref[first_second]) / (1 + np.abs(ref[first_second])))
        assert err < 1e-6, err
    theta1 = ours[:, 1]
    assert theta1[100] < -1.0  # fallen within the first second (Fig. 12)
    assert -3 * np.pi / 2 == pytest.approx(np.mean(theta1[-100:]), abs=0.5)  # swings around -3pi/2, outward


def lqr(A, B, Q, R):
    P = solve_continuous_are(A, B, Q, R)
    return np.linalg.solve(R, B.T @ P)


def test_lqr_from_rhs_jacobian_stabilizes_the_upright_pendulum():
    A, B = fp.rhs_jacobian(np.zeros(4), np.zeros(1))
    assert np.max(np.linalg.eigvals(A).real) > 1  # upright is unstable (sqrt of ~g/l scale)
    K = lqr(A, B, np.diag([1.0, 10.0, 1.0, 1.0]), np.array([[1.0]]))
    closed = np.linalg.eigvals(A - B @ K)
    assert np.max(closed.real) < -0.1, closed
    # And the nonlinear pendulum: released 0.1 rad off upright under u = -K x, it comes back.
    sol = solve_ivp(lambda t, x: fp.rhs(x, -K @ x), (0, 10), [0.0, 0.1, 0.0, 0.0], rtol=1e-8, atol=1e-10)
    assert sol.success
    assert np.max(np.abs(sol.y[:, -1])) < 1e-3, sol.y[:, -1]
