// The CARE by the matrix sign function and Newton–Kleinman refinement; small dense algebra.
#include "derive_runtime/lqr.hpp"

#include <cmath>
#include <stdexcept>

namespace derive_runtime {

DenseMatrix DenseMatrix::identity(int n) {
    DenseMatrix I(n, n);
    for (int i = 0; i < n; ++i) I(i, i) = 1;
    return I;
}

DenseMatrix DenseMatrix::diagonal(const std::vector<double>& d) {
    const int n = static_cast<int>(d.size());
    DenseMatrix D(n, n);
    for (int i = 0; i < n; ++i) D(i, i) = d[static_cast<std::size_t>(i)];
    return D;
}

DenseMatrix operator*(const DenseMatrix& x, const DenseMatrix& y) {
    if (x.cols != y.rows) throw std::invalid_argument("matrix product of incompatible sizes");
    DenseMatrix z(x.rows, y.cols);
    for (int j = 0; j < y.cols; ++j)
        for (int k = 0; k < x.cols; ++k) {
            const double ykj = y(k, j);
            for (int i = 0; i < x.rows; ++i) z(i, j) += x(i, k) * ykj;
        }
    return z;
}

DenseMatrix operator+(const DenseMatrix& x, const DenseMatrix& y) {
    DenseMatrix z = x;
    for (std::size_t k = 0; k < z.a.size(); ++k) z.a[k] += y.a[k];
    return z;
}

DenseMatrix operator-(const DenseMatrix& x, const DenseMatrix& y) {
    DenseMatrix z = x;
    for (std::size_t k = 0; k < z.a.size(); ++k) z.a[k] -= y.a[k];
    return z;
}

DenseMatrix transpose(const DenseMatrix& x) {
    DenseMatrix t(x.cols, x.rows);
    for (int i = 0; i < x.rows; ++i)
        for (int j = 0; j < x.cols; ++j) t(j, i) = x(i, j);
    return t;
}

double norm1(const DenseMatrix& x) {
    double best = 0;
    for (int j = 0; j < x.cols; ++j) {
        double s = 0;
        for (int i = 0; i < x.rows; ++i) s += std::fabs(x(i, j));
        best = std::max(best, s);
    }
    return best;
}

namespace {

// LU with partial pivoting of a square matrix, in place; returns false if singular.
bool lu(DenseMatrix& A, std::vector<int>& pivot, double& log_abs_det) {
    const int n = A.rows;
    pivot.assign(static_cast<std::size_t>(n), 0);
    log_abs_det = 0;
    const double scale = std::max(norm1(A), 1e-300);
    for (int k = 0; k < n; ++k) {
        int p = k;
        for (int i = k + 1; i < n; ++i)
            if (std::fabs(A(i, k)) > std::fabs(A(p, k))) p = i;
        pivot[static_cast<std::size_t>(k)] = p;
        if (!(std::fabs(A(p, k)) > 1e-14 * scale)) return false;
        if (p != k)
            for (int j = 0; j < n; ++j) std::swap(A(k, j), A(p, j));
        log_abs_det += std::log(std::fabs(A(k, k)));
        for (int i = k + 1; i < n; ++i) {
            A(i, k) /= A(k, k);
            const double l = A(i, k);
            for (int j = k + 1; j < n; ++j) A(i, j) -= l * A(k, j);
        }
    }
    return true;
}

DenseMatrix lu_solve(const DenseMatrix& LU, const std::vector<int>& pivot, DenseMatrix B) {
    const int n = LU.rows;
    for (int c = 0; c < B.cols; ++c) {
        for (int k = 0; k < n; ++k) std::swap(B(k, c), B(pivot[static_cast<std::size_t>(k)], c));
        for (int i = 1; i < n; ++i)
            for (int k = 0; k < i; ++k) B(i, c) -= LU(i, k) * B(k, c);
        for (int i = n - 1; i >= 0; --i) {
            for (int k = i + 1; k < n; ++k) B(i, c) -= LU(i, k) * B(k, c);
            B(i, c) /= LU(i, i);
        }
    }
    return B;
}

// X with Mᵀ X + X M = −C, through the Kronecker form (I ⊗ Mᵀ + Mᵀ ⊗ I) vec X = −vec C (n ≤ ~20).
DenseMatrix lyapunov(const DenseMatrix& M, const DenseMatrix& C) {
    const int n = M.rows, n2 = n * n;
    DenseMatrix K(n2, n2), rhs(n2, 1);
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            const int row = i + j * n;  // equation for entry (i, j)
            rhs(row, 0) = -C(i, j);
            for (int k = 0; k < n; ++k) {
                K(row, k + j * n) += M(k, i);  // (Mᵀ X)_ij = Σ_k M_ki X_kj
                K(row, i + k * n) += M(k, j);  // (X M)_ij = Σ_k X_ik M_kj
            }
        }
    DenseMatrix v = solve(K, rhs);
    DenseMatrix X(n, n);
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) X(i, j) = 0.5 * (v(i + j * n, 0) + v(j + i * n, 0));  // symmetric part
    return X;
}

bool cholesky_ok(const DenseMatrix& P) {
    const int n = P.rows;
    DenseMatrix L(n, n);
    for (int j = 0; j < n; ++j) {
        double d = P(j, j);
        for (int k = 0; k < j; ++k) d -= L(j, k) * L(j, k);
        if (!(d > 0)) return false;
        L(j, j) = std::sqrt(d);
        for (int i = j + 1; i < n; ++i) {
            double s = P(i, j);
            for (int k = 0; k < j; ++k) s -= L(i, k) * L(j, k);
            L(i, j) = s / L(j, j);
        }
    }
    return true;
}

double care_residual(const DenseMatrix& A, const DenseMatrix& G, const DenseMatrix& Q, const DenseMatrix& X) {
    DenseMatrix AtX = transpose(A) * X, XGX = X * G * X;
    DenseMatrix r = AtX + transpose(AtX) - XGX + Q;
    return norm1(r) / std::max(norm1(Q) + 2 * norm1(AtX) + norm1(XGX), 1e-300);
}

}  // namespace

DenseMatrix solve(const DenseMatrix& A, const DenseMatrix& B) {
    if (A.rows != A.cols || A.rows != B.rows) throw std::invalid_argument("solve: incompatible sizes");
    DenseMatrix LU = A;
    std::vector<int> pivot;
    double log_det;
    if (!lu(LU, pivot, log_det)) throw std::runtime_error("solve: the matrix is singular to working precision");
    return lu_solve(LU, pivot, B);
}

bool is_hurwitz(const DenseMatrix& M) {
    try {
        return cholesky_ok(lyapunov(M, DenseMatrix::identity(M.rows)));
    } catch (const std::runtime_error&) {
        return false;  // singular Lyapunov operator: eigenvalues λi + λj = 0, not stable
    }
}

CareSolution solve_care(const DenseMatrix& A, const DenseMatrix& B, const DenseMatrix& Q, const DenseMatrix& R) {
    const int n = A.rows, m = B.cols;
    if (A.cols != n || B.rows != n || Q.rows != n || Q.cols != n || R.rows != m || R.cols != m)
        throw std::invalid_argument("solve_care: A must be n×n, B n×m, Q n×n and R m×m");
    const DenseMatrix G = B * solve(R, transpose(B));
    // The Hamiltonian H = [A, −G; −Q, −Aᵀ]: its stable invariant subspace is the span of [I; X].
    DenseMatrix Z(2 * n, 2 * n);
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
            Z(i, j) = A(i, j);
            Z(i, j + n) = -G(i, j);
            Z(i + n, j) = -Q(i, j);
            Z(i + n, j + n) = -A(j, i);
        }
    CareSolution out;
    const DenseMatrix I2 = DenseMatrix::identity(2 * n);
    for (;;) {
        if (++out.sign_iterations > 100) throw std::runtime_error("solve_care: the sign iteration did not converge (no stabilizing solution?)");
        DenseMatrix LU = Z;
        std::vector<int> pivot;
        double log_det;
        if (!lu(LU, pivot, log_det))
            throw std::runtime_error("solve_care: the Hamiltonian has an eigenvalue on the imaginary axis: no stabilizing solution");
        DenseMatrix inv = lu_solve(LU, pivot, I2);
        // Determinant scaling |det Z|^(−1/2n) brings the eigenvalues near the unit circle, so the
        // iteration converges in ~10 steps instead of ~log2 of their spread.
        const double c = std::exp(-log_det / (2.0 * n));
        DenseMatrix next(2 * n, 2 * n);
        for (std::size_t k = 0; k < next.a.size(); ++k) next.a[k] = 0.5 * (c * Z.a[k] + inv.a[k] / c);
        const double change = norm1(next - Z), size = norm1(Z);
        Z = next;
        if (change <= 1e-10 * size) break;
    }
    // [W12; W22 + I] X = −[W11 + I; W21], least squares through the normal equations (the
    // Newton–Kleinman steps below restore the precision the squared condition number costs).
    DenseMatrix M(2 * n, n), N(2 * n, n);
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
            M(i, j) = Z(i, j + n);
            M(i + n, j) = Z(i + n, j + n) + (i == j ? 1 : 0);
            N(i, j) = -(Z(i, j) + (i == j ? 1 : 0));
            N(i + n, j) = -Z(i + n, j);
        }
    const DenseMatrix Mt = transpose(M);
    DenseMatrix X = solve(Mt * M, Mt * N);
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < i; ++j) X(i, j) = X(j, i) = 0.5 * (X(i, j) + X(j, i));
    // Newton–Kleinman: with K = R⁻¹BᵀX, X ← the solution of (A − BK)ᵀX + X(A − BK) = −(Q + KᵀRK).
    // Each step is Newton's method on the Riccati equation: quadratic convergence from a
    // stabilizing start, which the sign function's X is.
    double residual = care_residual(A, G, Q, X);
    for (int k = 0; k < 20 && residual > 1e-15; ++k) {
        const DenseMatrix K = solve(R, transpose(B) * X);
        const DenseMatrix Ak = A - B * K;
        DenseMatrix next = lyapunov(Ak, Q + transpose(K) * R * K);
        const double r = care_residual(A, G, Q, next);
        ++out.newton_iterations;
        if (!(r < residual)) break;  // at the rounding floor
        X = next;
        residual = r;
    }
    out.X = X;
    out.residual = residual;
    if (!(residual < 1e-8)) throw std::runtime_error("solve_care: no accurate stabilizing solution (residual " + std::to_string(residual) + ")");
    return out;
}

Lqr lqr(const DenseMatrix& A, const DenseMatrix& B, const DenseMatrix& Q, const DenseMatrix& R) {
    Lqr out;
    out.care = solve_care(A, B, Q, R);
    out.K = solve(R, transpose(B) * out.care.X);
    out.stable = is_hurwitz(A - B * out.K);
    return out;
}

}  // namespace derive_runtime
