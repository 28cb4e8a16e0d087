// Coordinate singularities, numerically: M at a candidate value against M at generic states.
#include "checks/singularities.hpp"

#include <cmath>
#include <random>

#include "base/diagnostics.hpp"
#include "checks/numeric_checks.hpp"

namespace derive {
namespace {

/// The eigenvalues' extremes of a symmetric matrix: smallest magnitude and largest; zero
/// when it is not finite.
struct Spectrum {
    double smallest = 0, largest = 0;
};

Spectrum spectrum(const Eigen::MatrixXd& M) {
    if (!M.allFinite()) return {};
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(M, Eigen::EigenvaluesOnly);
    const Eigen::VectorXd& l = eig.eigenvalues();
    return {l.cwiseAbs().minCoeff(), l.cwiseAbs().maxCoeff()};
}

}  // namespace

MassMatrixAt symbolic_mass_matrix(const Model& model, const GiNaC::matrix& M) {
    GiNaC::exmap values = model.parameter_values();
    GiNaC::matrix at_parameters = GiNaC::ex_to<GiNaC::matrix>(M.subs(values));
    return [&model, at_parameters](const Eigen::VectorXd& q) {
        GiNaC::exmap at;
        for (std::size_t i = 0; i < model.nq(); ++i) at[model.coordinates[i].q] = q[static_cast<long>(i)];
        const unsigned n = at_parameters.rows();
        Eigen::MatrixXd A(n, n);
        for (unsigned i = 0; i < n; ++i)
            for (unsigned j = 0; j < n; ++j) {
                GiNaC::ex v = GiNaC::evalf(at_parameters(i, j).subs(at));
                A(i, j) = GiNaC::is_a<GiNaC::numeric>(v) ? GiNaC::ex_to<GiNaC::numeric>(v).to_double() : NAN;
            }
        return A;
    };
}

MassMatrixAt recursive_mass_matrix(const Model& model) {
    auto f = std::make_shared<RecursiveFunction>(model, DynamicsFunction::mass_matrix);
    return [f, n = static_cast<long>(model.nq()), nu = static_cast<long>(model.inputs.size())](const Eigen::VectorXd& q) {
        Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
        std::vector<double> v = (*f)(q, zero, zero, Eigen::VectorXd::Zero(nu));
        return Eigen::MatrixXd(Eigen::Map<const Eigen::MatrixXd>(v.data(), n, n));
    };
}

std::vector<CoordinateSingularity> coordinate_singularities(const Model& model, const MassMatrixAt& mass_matrix) {
    const struct {
        double value;
        const char* text;
    } candidates[] = {{0, "0"}, {M_PI / 2, "pi/2"}, {M_PI, "pi"}, {-M_PI / 2, "-pi/2"}};
    // A few states suffice: a singularity that holds at 4 unrelated states of the others holds
    // identically in practice (det M has the factor); a coincidence would need all 4 to hit it.
    constexpr int samples = 4;
    const long n = static_cast<long>(model.nq());
    std::mt19937_64 rng(20261215);
    std::uniform_real_distribution<double> angle(-M_PI, M_PI);
    std::vector<Eigen::VectorXd> states;
    std::vector<Spectrum> generic;
    for (int s = 0; s < samples; ++s) {
        Eigen::VectorXd q(n);
        for (long i = 0; i < n; ++i) q[i] = angle(rng);
        states.push_back(q);
        generic.push_back(spectrum(mass_matrix(q)));
    }
    std::vector<CoordinateSingularity> found;
    for (long i = 0; i < n; ++i)
        for (const auto& c : candidates) {
            bool singular = true;
            for (int s = 0; s < samples && singular; ++s) {
                Eigen::VectorXd q = states[static_cast<std::size_t>(s)];
                q[i] = c.value;
                // Singular: the smallest eigenvalue at the rounding level of the candidate
                // (sin(pi) is 1.2e-16, not 0) relative to the largest at the unmodified state,
                // and far below the smallest there, so that a model whose inertias span many
                // decades is not flagged everywhere. Relative to the unmodified state's scale,
                // not to the candidate's own: a 1 × 1 M has λmin/λmax = 1 wherever it is not 0.
                const Spectrum& g = generic[static_cast<std::size_t>(s)];
                double r = spectrum(mass_matrix(q)).smallest / g.largest;
                singular = g.largest > 0 && r <= 1e-12 && r <= 1e-8 * (g.smallest / g.largest);
            }
            if (singular) found.push_back({static_cast<std::size_t>(i), c.text});
        }
    return found;
}

std::vector<Diagnostic> singularity_warnings(const Model& model, const MassMatrixAt& mass_matrix) {
    std::vector<Diagnostic> out;
    for (const auto& s : coordinate_singularities(model, mass_matrix)) {
        const Coordinate& c = model.coordinates[s.coordinate];
        out.push_back({c.pos, Diagnostic::Severity::warning,
                       "the mass matrix is singular at " + c.name + " = " + s.value +
                           " whatever the other coordinates: forward_dynamics divides by zero there (inf or nan); "
                           "keep the motion away from it or choose coordinates without this singularity"});
    }
    return out;
}

}  // namespace derive
