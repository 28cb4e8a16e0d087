// Rotations and joint transforms: the kinematics both formulations build on.
#include "mechanics/kinematics.hpp"

namespace derive {

using GiNaC::ex;
using GiNaC::matrix;

matrix elementary_rotation(char axis, const ex& angle) {
    ex c = GiNaC::cos(angle), s = GiNaC::sin(angle);
    switch (axis) {
        case 'x': return matrix{{1, 0, 0}, {0, c, -s}, {0, s, c}};
        case 'y': return matrix{{c, 0, s}, {0, 1, 0}, {-s, 0, c}};
        default: return matrix{{c, -s, 0}, {s, c, 0}, {0, 0, 1}};
    }
}

matrix rotation_matrix(const std::vector<ElementaryRotation>& factors) {
    matrix R = GiNaC::ex_to<matrix>(GiNaC::unit_matrix(3));
    for (const auto& f : factors) R = R.mul(elementary_rotation(f.axis, f.angle));
    return R;
}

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

}  // namespace derive
