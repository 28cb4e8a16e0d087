// The `derive equations` report. GiNaC prints the LaTeX; this file only lays it out.
#include "report.hpp"

#include <sstream>

#include "expression_diff.hpp"
#include "printer.hpp"

namespace derive {

using GiNaC::ex;
using GiNaC::matrix;

namespace {

std::string latex_of(const ex& e) { return latex_print(e); }

std::string latex_of(const matrix& m) {
    if (m.rows() == 1 && m.cols() == 1) return latex_of(m(0, 0));
    std::string out = "\\begin{bmatrix}";
    for (unsigned i = 0; i < m.rows(); ++i) {
        for (unsigned j = 0; j < m.cols(); ++j) out += (j ? " & " : " ") + latex_of(m(i, j));
        out += i + 1 < m.rows() ? " \\\\" : " ";
    }
    return out + "\\end{bmatrix}";
}

struct Entry {
    std::string quantity;  // name in named_quantities, for citations
    std::string title, symbol, tex_symbol;
    matrix value;
    matrix rhs;  // for equations: the right side; 0×0 otherwise
};

class Writer {
public:
    Writer(const Paper* paper, ReportFormat format, const TrigCanonical& trig) : paper_(paper), format_(format), trig_(trig) {}

    void heading(const std::string& title) {
        switch (format_) {
            case ReportFormat::text: out_ << "\n" << title << "\n" << std::string(title.size(), '-') << "\n"; break;
            case ReportFormat::markdown: out_ << "\n## " << title << "\n\n"; break;
            case ReportFormat::latex: out_ << "\\section*{" << title << "}\n"; break;
        }
    }

    void entry(const Entry& e) {
        matrix v = trig_.simplest(e.value);
        std::string cite = citation(e.quantity);
        switch (format_) {
            case ReportFormat::text:
                out_ << e.symbol << " = " << format_matrix(v);
                if (e.rhs.rows()) out_ << " = " << format_matrix(e.rhs);
                if (!cite.empty()) out_ << "    [paper " << cite << "]";
                out_ << "\n";
                break;
            case ReportFormat::markdown:
                out_ << e.title << (cite.empty() ? "" : " (paper " + cite + ")") << ":\n\n$$" << e.tex_symbol << " = "
                     << latex_of(v) << (e.rhs.rows() ? " = " + latex_of(e.rhs) : "") << "$$\n\n";
                break;
            case ReportFormat::latex:
                out_ << e.title << (cite.empty() ? "" : " (paper " + cite + ")") << ":\n\\begin{equation*}\n" << e.tex_symbol
                     << " = " << latex_of(v) << (e.rhs.rows() ? " = " + latex_of(e.rhs) : "") << "\n\\end{equation*}\n";
                break;
        }
    }

    std::ostringstream& out() { return out_; }

private:
    std::string citation(const std::string& quantity) const {
        if (!paper_) return "";
        std::string numbers;
        for (const auto& eq : paper_->equations)
            if (eq.quantity == quantity) numbers += (numbers.empty() ? "eq. " : ", ") + eq.number;
        return numbers;
    }

    const Paper* paper_;
    ReportFormat format_;
    const TrigCanonical& trig_;
    std::ostringstream out_;
};

}  // namespace

std::string equations_report(const Model& model, const Mechanics& mech, const Paper* paper, ReportFormat format) {
    TrigCanonical trig = trig_canonical_for(model);
    Writer w(paper, format, trig);
    auto scalar = [](const ex& e) { return matrix{{e}}; };
    if (format == ReportFormat::latex)
        w.out() << "\\documentclass{article}\n\\usepackage{amsmath}\n\\begin{document}\n";
    std::string title = "Equations of motion of " + model.name;
    if (format == ReportFormat::text) w.out() << title << "\n" << std::string(title.size(), '=') << "\n";
    if (format == ReportFormat::markdown) w.out() << "# " << title << "\n";
    if (format == ReportFormat::latex) w.out() << "\\section*{" << title << "}\n";
    if (!model.description.empty()) w.out() << "\n" << model.description << "\n";

    w.heading("Coordinates and parameters");
    std::string q;
    for (const auto& c : model.coordinates) q += (q.empty() ? "" : ", ") + c.name;
    w.out() << (format == ReportFormat::latex ? "" : "q = (") << (format == ReportFormat::latex ? "$q = (" + q + ")$" : q + ")") << "\n";
    for (const auto& p : model.parameters) {
        if (format == ReportFormat::markdown) w.out() << "\n- ";
        if (format == ReportFormat::latex) w.out() << "\n\n";
        w.out() << p.name << " = " << p.value << " " << p.unit << (p.description.empty() ? "" : "  (" + p.description + ")");
        if (format == ReportFormat::text) w.out() << "\n";
    }
    w.out() << "\n";

    w.heading("Bodies");
    for (std::size_t i = 0; i < model.bodies.size(); ++i) {
        const auto& b = mech.bodies[i];
        if (model.bodies[i].has_mass)
            w.entry({"p_" + b.name, "Centre of mass of " + b.name, "p_" + b.name, "p_{\\mathrm{" + b.name + "}}",
                     matrix{{b.position[0]}, {b.position[1]}, {b.position[2]}}, matrix(0, 0)});
        w.entry({"K_" + b.name, "Kinetic energy of " + b.name, "K_" + b.name, "K_{\\mathrm{" + b.name + "}}", scalar(b.K), matrix(0, 0)});
        if (!b.U.is_zero())
            w.entry({"U_" + b.name, "Potential energy of " + b.name, "U_" + b.name, "U_{\\mathrm{" + b.name + "}}", scalar(b.U), matrix(0, 0)});
    }

    w.heading("Energies and Lagrangian");
    w.entry({"K", "Kinetic energy", "K", "K", scalar(mech.K), matrix(0, 0)});
    w.entry({"U", "Potential energy", "U", "U", scalar(mech.U), matrix(0, 0)});
    w.entry({"L", "Lagrangian", "L", "L", scalar(mech.L), matrix(0, 0)});

    w.heading("Equations of motion (Euler-Lagrange)");
    for (unsigned i = 0; i < model.nq(); ++i) {
        const Coordinate& coord = model.coordinates[i];
        const std::string& c = coord.name;
        w.entry({"eom_" + c, "Equation of " + c, "d/dt dL/dd" + c + " - dL/d" + c,
                 "\\frac{d}{dt}\\frac{\\partial L}{\\partial " + latex_print(coord.dq) + "} - \\frac{\\partial L}{\\partial " +
                     latex_print(coord.q) + "}",
                 scalar(mech.euler_lagrange(i, 0)), scalar(mech.Q(i, 0))});
    }

    w.heading("M(q) ddq + C(q, dq) dq + G(q) = Q");
    w.entry({"M", "Mass matrix", "M", "M", mech.M, matrix(0, 0)});
    w.entry({"C", "Coriolis matrix (Christoffel)", "C", "C", mech.C, matrix(0, 0)});
    w.entry({"G", "Gravity vector", "G", "G", mech.G, matrix(0, 0)});
    w.entry({"Q", "Generalized forces", "Q", "Q", mech.Q, matrix(0, 0)});
    if (format == ReportFormat::latex) w.out() << "\\end{document}\n";
    return w.out().str();
}

}  // namespace derive
