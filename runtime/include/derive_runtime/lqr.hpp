// Linear-quadratic regulator design: the continuous-time algebraic Riccati equation (CARE)
// solved by the matrix sign function and refined by Newton–Kleinman iterations.
#pragma once

#include <string>
#include <vector>

namespace derive_runtime {

/// A small dense matrix, column-major (entry (i, j) at [i + j·rows]): the generated layout.
struct DenseMatrix {
    int rows = 0, cols = 0;
    std::vector<double> a;
    DenseMatrix() = default;
    DenseMatrix(int r, int c) : rows(r), cols(c), a(static_cast<std::size_t>(r) * static_cast<std::size_t>(c), 0.0) {}
    DenseMatrix(int r, int c, const double* column_major) : DenseMatrix(r, c) {
        for (std::size_t k = 0; k < a.size(); ++k) a[k] = column_major[k];
    }
    static DenseMatrix identity(int n);
    static DenseMatrix diagonal(const std::vector<double>& d);
    double& operator()(int i, int j) { return a[static_cast<std::size_t>(i + j * rows)]; }
    double operator()(int i, int j) const { return a[static_cast<std::size_t>(i + j * rows)]; }
};

DenseMatrix operator*(const DenseMatrix& x, const DenseMatrix& y);
DenseMatrix operator+(const DenseMatrix& x, const DenseMatrix& y);
DenseMatrix operator-(const DenseMatrix& x, const DenseMatrix& y);
DenseMatrix transpose(const DenseMatrix& x);
/// X with A X = B (Gaussian elimination with partial pivoting);
/// throws std::runtime_error if A is singular to working precision.
DenseMatrix solve(const DenseMatrix& A, const DenseMatrix& B);
/// Largest absolute column sum.
double norm1(const DenseMatrix& x);

struct CareSolution {
    DenseMatrix X;          // the stabilizing solution, symmetric positive semi-definite
    double residual = 0;    // ‖AᵀX + XA − XBR⁻¹BᵀX + Q‖₁ / (‖Q‖₁ + ‖AᵀX‖₁·2 + ‖XGX‖₁)
    int sign_iterations = 0, newton_iterations = 0;
};

/// The stabilizing solution of AᵀX + XA − X B R⁻¹ Bᵀ X + Q = 0 (A n×n, B n×m, Q n×n symmetric
/// positive semi-definite, R m×m symmetric positive definite), for (A, B) stabilizable and
/// (A, Q) detectable. Method: the sign function of the Hamiltonian [A, −BR⁻¹Bᵀ; −Q, −Aᵀ] by
/// Newton's iteration with determinant scaling (Roberts 1980; Byers 1987), X from its stable
/// invariant subspace (Gardiner and Laub 1986), then Newton–Kleinman steps (Kleinman 1968) to
/// full precision. Throws std::runtime_error when there is no stabilizing solution (the
/// Hamiltonian has eigenvalues on the imaginary axis, or the iterations do not converge).
CareSolution solve_care(const DenseMatrix& A, const DenseMatrix& B, const DenseMatrix& Q, const DenseMatrix& R);

struct Lqr {
    DenseMatrix K;  // u = −K x, K = R⁻¹ Bᵀ X (m × n)
    CareSolution care;
    /// The closed loop A − BK is stable: its Lyapunov equation has a positive-definite solution.
    bool stable = false;
};
Lqr lqr(const DenseMatrix& A, const DenseMatrix& B, const DenseMatrix& Q, const DenseMatrix& R);

/// True if every eigenvalue of M has a negative real part (Lyapunov's test: MᵀP + PM = −I has
/// a symmetric positive-definite solution P).
bool is_hurwitz(const DenseMatrix& M);

}  // namespace derive_runtime
