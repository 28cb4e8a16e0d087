// World poses of a kinematic tree, multiplied out symbolically (small trees only).
#include "tree.hpp"

#include "diagnostics.hpp"
#include "mechanics.hpp"

namespace derive {

using GiNaC::ex;
using GiNaC::matrix;

namespace {

std::size_t terms(const ex& e) { return GiNaC::is_a<GiNaC::add>(e) ? e.nops() : 1; }

}  // namespace

matrix axis_rotation(const std::array<ex, 3>& a, const ex& c, const ex& s, const ex& vc) {
    return matrix{{c + vc * a[0] * a[0], vc * a[0] * a[1] - s * a[2], vc * a[0] * a[2] + s * a[1]},
                  {vc * a[1] * a[0] + s * a[2], c + vc * a[1] * a[1], vc * a[1] * a[2] - s * a[0]},
                  {vc * a[2] * a[0] - s * a[1], vc * a[2] * a[1] + s * a[0], c + vc * a[2] * a[2]}};
}

JointTransform joint_transform(const Model& model, const Body& b) {
    JointTransform t;
    matrix R0 = elementary_rotation('z', b.origin_rpy[2]).mul(elementary_rotation('y', b.origin_rpy[1])).mul(elementary_rotation('x', b.origin_rpy[0]));
    t.R = R0;
    t.r = b.origin_xyz;
    const Joint& j = b.joint;
    if (j.type == Joint::Type::revolute) {
        ex q = model.coordinates[j.coordinate].q, c = GiNaC::cos(q);
        t.R = R0.mul(axis_rotation(j.axis, c, GiNaC::sin(q), 1 - c));
    } else if (j.type == Joint::Type::prismatic) {
        ex q = model.coordinates[j.coordinate].q;
        for (unsigned i = 0; i < 3; ++i) t.r[i] += (R0(i, 0) * j.axis[0] + R0(i, 1) * j.axis[1] + R0(i, 2) * j.axis[2]) * q;
    }
    for (unsigned i = 0; i < 3; ++i) {
        t.r[i] = GiNaC::expand(t.r[i]);
        for (unsigned k = 0; k < 3; ++k) t.R(i, k) = GiNaC::expand(t.R(i, k));
    }
    return t;
}

Model world_form(const Model& tree, std::size_t max_terms) {
    Model m = tree;
    std::map<std::string, std::size_t> index;
    std::vector<matrix> R(m.bodies.size());
    std::vector<std::array<ex, 3>> o(m.bodies.size());
    for (std::size_t i = 0; i < m.bodies.size(); ++i) {
        Body& b = m.bodies[i];
        index[b.name] = i;
        JointTransform t = joint_transform(tree, b);
        if (b.parent == "world") {
            R[i] = t.R;
            o[i] = t.r;
        } else {
            std::size_t l = index.at(b.parent);
            R[i] = GiNaC::ex_to<matrix>(GiNaC::expand(R[l].mul(t.R)));
            for (unsigned k = 0; k < 3; ++k)
                o[i][k] = GiNaC::expand(o[l][k] + R[l](k, 0) * t.r[0] + R[l](k, 1) * t.r[1] + R[l](k, 2) * t.r[2]);
        }
        std::size_t largest = 0;
        for (unsigned k = 0; k < 9; ++k) largest = std::max(largest, terms(R[i](k / 3, k % 3)));
        for (unsigned k = 0; k < 3; ++k) largest = std::max(largest, terms(o[i][k]));
        if (largest > max_terms)
            throw InputError(b.pos, "the Lagrangian (symbolic) formulation of this tree expands body '" + b.name + "''s world pose to " +
                                        std::to_string(largest) + " terms (limit " + std::to_string(max_terms) +
                                        "): use derive generate (recursive formulation), or raise --max-terms");
        b.world_rotation = R[i];
        for (unsigned k = 0; k < 3; ++k)
            b.position[k] = GiNaC::expand(o[i][k] + R[i](k, 0) * b.com[0] + R[i](k, 1) * b.com[1] + R[i](k, 2) * b.com[2]);
    }
    return m;
}

}  // namespace derive
