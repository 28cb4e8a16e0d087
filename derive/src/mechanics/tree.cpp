// World poses of a kinematic tree, multiplied out symbolically (small trees only).
#include "mechanics/tree.hpp"

#include "base/diagnostics.hpp"
#include "mechanics/kinematics.hpp"

namespace derive {

using GiNaC::ex;
using GiNaC::matrix;

namespace {

std::size_t terms(const ex& e) { return GiNaC::is_a<GiNaC::add>(e) ? e.nops() : 1; }

}  // namespace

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
