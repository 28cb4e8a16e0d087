// Reference values for the Python tests: reads states "x[0] .. x[nx-1] u[0] .. u[nu-1]" from
// stdin, one a line, and prints every output of the generated header for each, in the header's
// own layout (matrices column-major), %.17g: M C G ddq Q K U dx A B. Compiled from the same
// header as the module with -DDERIVE_MODEL_HEADER and -DDERIVE_MODEL_NAMESPACE.
#include <cstdio>
#include <iostream>
#include <vector>

#include DERIVE_MODEL_HEADER

namespace model = DERIVE_MODEL_NAMESPACE;

namespace {
void print(const double* v, int n) {
    for (int i = 0; i < n; ++i) std::printf(" %.17g", v[i]);
}
}  // namespace

int main() {
    constexpr int nq = model::nq, nu = model::nu, nx = model::nx;
    model::Params<double> p;
    std::vector<double> x(nx), u(nu + 1), M(nq * nq), C(nq * nq), G(nq), ddq(nq), Q(nq), Qd(nq), dx(nx), A(nx * nx), B(nx * nu + 1);
    while (true) {
        for (double& v : x)
            if (!(std::cin >> v)) return 0;
        for (int i = 0; i < nu; ++i) std::cin >> u[static_cast<std::size_t>(i)];
        const double *q = x.data(), *dq = x.data() + nq;
        model::mass_matrix(p, q, M.data());
        model::coriolis_matrix(p, q, dq, C.data());
        model::gravity(p, q, G.data());
        model::forward_dynamics(p, q, dq, u.data(), ddq.data());
        model::inverse_dynamics(p, q, dq, ddq.data(), Q.data());
        model::dissipative_forces(p, q, dq, Qd.data());
        double K = model::kinetic_energy(p, q, dq), U = model::potential_energy(p, q);
        model::rhs(p, x.data(), u.data(), dx.data());
        model::rhs_jacobian(p, x.data(), u.data(), A.data(), B.data());
        print(M.data(), nq * nq);
        print(C.data(), nq * nq);
        print(G.data(), nq);
        print(ddq.data(), nq);
        print(Q.data(), nq);
        print(Qd.data(), nq);
        print(&K, 1);
        print(&U, 1);
        print(dx.data(), nx);
        print(A.data(), nx * nx);
        print(B.data(), nx * nu);
        std::printf("\n");
    }
}
