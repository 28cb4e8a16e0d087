// An independent numeric reading of an imported model file (tree form): Newton–Euler in
// world axes, straight from the file's bodies, for checking the importer against MuJoCo
// before and apart from the code derive generates.
#pragma once

#include <toml++/toml.h>

#include <Eigen/Dense>

#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace urdf_reference {

struct Body {
    std::string name;
    int parent = -1;   // index into Tree::bodies, -1 for the world
    char type = 'f';   // 'r' revolute, 'p' prismatic, 'f' fixed
    int coordinate = -1;
    Eigen::Vector3d axis = Eigen::Vector3d::UnitZ(), xyz = Eigen::Vector3d::Zero(), com = Eigen::Vector3d::Zero();
    Eigen::Matrix3d origin = Eigen::Matrix3d::Identity(), inertia = Eigen::Matrix3d::Zero();
    double mass = 0;
};

struct Tree {
    std::vector<std::string> coordinates;
    std::vector<Body> bodies;  // parents first
    Eigen::Vector3d gravity = Eigen::Vector3d::Zero();
};

inline Eigen::Matrix3d rpy_matrix(double r, double p, double y) {
    return (Eigen::AngleAxisd(y, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(p, Eigen::Vector3d::UnitY()) *
            Eigen::AngleAxisd(r, Eigen::Vector3d::UnitX()))
        .toRotationMatrix();
}

/// Reads the model file text. Expressions are what the importer writes: a number, "0",
/// "1", "-1", a parameter name or its negation.
inline Tree read(const std::string& text) {
    toml::table root = toml::parse(text);
    std::map<std::string, double> params;
    for (const auto& [k, v] : *root["parameters"].as_table()) params[std::string(k.str())] = v.as_table()->get("value")->value<double>().value();
    auto eval = [&](const toml::node& n) -> double {
        if (auto d = n.value<double>()) return *d;
        const toml::value<std::string>* str = n.as_string();
        if (!str) throw std::runtime_error("an expression must be a number or a string");
        std::string s = str->get();
        double sign = 1;
        if (!s.empty() && s.front() == '-') {
            sign = -1;
            s = s.substr(1);
        }
        if (s == "0") return 0;
        if (s == "1") return sign;
        auto it = params.find(s);
        if (it == params.end()) throw std::runtime_error("unknown name " + s);
        return sign * it->second;
    };
    auto vec = [&](const toml::node* n) {
        Eigen::Vector3d v = Eigen::Vector3d::Zero();
        if (n)
            for (int i = 0; i < 3; ++i) v(i) = eval(*n->as_array()->get(static_cast<std::size_t>(i)));
        return v;
    };
    Tree t;
    for (const auto& c : *root["coordinates"].as_array()) t.coordinates.push_back(c.as_table()->get("name")->value<std::string>().value());
    t.gravity = vec(root.get("gravity"));
    std::map<std::string, int> index;
    for (const auto& node : *root["bodies"].as_array()) {
        const toml::table& b = *node.as_table();
        Body body;
        body.name = b["name"].value<std::string>().value();
        std::string parent = b["parent"].value_or(std::string("world"));
        body.parent = parent == "world" ? -1 : index.at(parent);  // the importer writes parents first
        const toml::table& j = *b["joint"].as_table();
        std::string type = j["type"].value<std::string>().value();
        body.type = type[0];
        if (body.type != 'f') {
            body.axis = vec(j.get("axis"));
            std::string c = j["coordinate"].value<std::string>().value();
            for (std::size_t i = 0; i < t.coordinates.size(); ++i)
                if (t.coordinates[i] == c) body.coordinate = static_cast<int>(i);
        }
        if (const toml::table* o = b["origin"].as_table()) {
            body.xyz = vec(o->get("xyz"));
            Eigen::Vector3d rpy = vec(o->get("rpy"));
            body.origin = rpy_matrix(rpy(0), rpy(1), rpy(2));
        }
        if (const toml::node* m = b.get("mass")) {
            body.mass = eval(*m);
            body.com = vec(b.get("com"));
            if (const toml::array* rows = b["inertia"].as_array())
                for (int r = 0; r < 3; ++r)
                    for (int c = 0; c < 3; ++c)
                        body.inertia(r, c) = eval(*rows->get(static_cast<std::size_t>(r))->as_array()->get(static_cast<std::size_t>(c)));
        }
        index[body.name] = static_cast<int>(t.bodies.size());
        t.bodies.push_back(body);
    }
    return t;
}

/// Inverse dynamics Q = M(q) ddq + C(q, dq) dq + G(q), by Newton–Euler in world axes;
/// `with_gravity` false leaves G out.
inline Eigen::VectorXd inverse_dynamics(const Tree& t, const Eigen::VectorXd& q, const Eigen::VectorXd& dq, const Eigen::VectorXd& ddq,
                                        bool with_gravity) {
    std::size_t n = t.bodies.size();
    std::vector<Eigen::Matrix3d> R(n);
    std::vector<Eigen::Vector3d> p(n), w(n), dw(n), a(n), z(n), F(n), N(n), c(n);
    Eigen::Vector3d a0 = with_gravity ? Eigen::Vector3d(-t.gravity) : Eigen::Vector3d::Zero();  // the base accelerates up
    for (std::size_t b = 0; b < n; ++b) {
        const Body& B = t.bodies[b];
        Eigen::Matrix3d Rp = B.parent < 0 ? Eigen::Matrix3d::Identity() : R[static_cast<std::size_t>(B.parent)];
        Eigen::Vector3d pp = B.parent < 0 ? Eigen::Vector3d::Zero() : p[static_cast<std::size_t>(B.parent)];
        Eigen::Vector3d wp = B.parent < 0 ? Eigen::Vector3d::Zero() : w[static_cast<std::size_t>(B.parent)];
        Eigen::Vector3d dwp = B.parent < 0 ? Eigen::Vector3d::Zero() : dw[static_cast<std::size_t>(B.parent)];
        Eigen::Vector3d ap = B.parent < 0 ? a0 : a[static_cast<std::size_t>(B.parent)];
        Eigen::Matrix3d Rj = Rp * B.origin;
        z[b] = Rj * B.axis.normalized();
        double qi = B.coordinate >= 0 ? q(B.coordinate) : 0, dqi = B.coordinate >= 0 ? dq(B.coordinate) : 0,
               ddqi = B.coordinate >= 0 ? ddq(B.coordinate) : 0;
        Eigen::Vector3d r = Rp * B.xyz;
        R[b] = Rj;
        w[b] = wp;
        dw[b] = dwp;
        if (B.type == 'r') {
            R[b] = Rj * Eigen::AngleAxisd(qi, B.axis.normalized()).toRotationMatrix();
            w[b] = wp + z[b] * dqi;
            dw[b] = dwp + wp.cross(z[b] * dqi) + z[b] * ddqi;
        }
        if (B.type == 'p') r += z[b] * qi;
        p[b] = pp + r;
        a[b] = ap + dwp.cross(r) + wp.cross(wp.cross(r));
        if (B.type == 'p') a[b] += 2 * wp.cross(z[b] * dqi) + z[b] * ddqi;
        c[b] = R[b] * B.com;  // centre of mass relative to the body origin, world axes
        Eigen::Vector3d ac = a[b] + dw[b].cross(c[b]) + w[b].cross(w[b].cross(c[b]));
        Eigen::Matrix3d I = R[b] * B.inertia * R[b].transpose();
        F[b] = B.mass * ac;
        N[b] = I * dw[b] + w[b].cross(I * w[b]) + c[b].cross(F[b]);  // about the body origin
    }
    Eigen::VectorXd Q = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(t.coordinates.size()));
    for (std::size_t k = n; k-- > 0;) {
        const Body& B = t.bodies[k];
        if (B.coordinate >= 0) Q(B.coordinate) = B.type == 'r' ? z[k].dot(N[k]) : z[k].dot(F[k]);
        if (B.parent >= 0) {
            auto P = static_cast<std::size_t>(B.parent);
            F[P] += F[k];
            N[P] += N[k] + (p[k] - p[P]).cross(F[k]);
        }
    }
    return Q;
}

inline Eigen::MatrixXd mass_matrix(const Tree& t, const Eigen::VectorXd& q) {
    auto nq = static_cast<Eigen::Index>(t.coordinates.size());
    Eigen::MatrixXd M(nq, nq);
    Eigen::VectorXd zero = Eigen::VectorXd::Zero(nq);
    for (Eigen::Index i = 0; i < nq; ++i) M.col(i) = inverse_dynamics(t, q, zero, Eigen::VectorXd::Unit(nq, i), false);
    return M;
}

inline Eigen::VectorXd bias(const Tree& t, const Eigen::VectorXd& q, const Eigen::VectorXd& dq) {
    return inverse_dynamics(t, q, dq, Eigen::VectorXd::Zero(q.size()), true);
}

}  // namespace urdf_reference
