// Spatial algebra over a program: motion and force vectors, rigid-body inertias and the
// transforms between a body and its parent, every product bound in the program as it is built.
// Notation (Featherstone, Rigid Body Dynamics Algorithms, 2008): motion vectors [ω; v] (v of
// the frame's origin), force vectors [n; f], X the transform from the parent λ to the body
// given by E (body from parent rotation) and r (the body's origin in λ's coordinates).
#pragma once

#include <ginac/ginac.h>

#include <array>

#include "recursive/program.hpp"

namespace derive {

using Vec3 = std::array<GiNaC::ex, 3>;
using Mat3 = std::array<GiNaC::ex, 9>;   // row-major
using Vec6 = std::array<GiNaC::ex, 6>;   // [top; bottom]
using Mat6 = std::array<GiNaC::ex, 36>;  // row-major

struct Motion {
    Vec3 w{0, 0, 0}, v{0, 0, 0};
};
struct Force {
    Vec3 n{0, 0, 0}, f{0, 0, 0};
};
/// Spatial inertia about a frame's origin: mass, first moment h = m c, rotational inertia.
struct Inertia {
    GiNaC::ex m = 0;
    Vec3 h{0, 0, 0};
    Mat3 I{0, 0, 0, 0, 0, 0, 0, 0, 0};
};
/// X from λ to a body: E rotates λ's coordinates into the body's, r is the body's origin in λ.
struct Transform {
    Mat3 E;
    Vec3 r;
};

/// The products of the recursions; each result entry is an atom of the program (see Program::let).
class Spatial {
public:
    explicit Spatial(Program& program) : p_(program) {}
    Program& program() { return p_; }

    // 3-vectors and 3×3 matrices
    Vec3 let(const Vec3& a);
    Vec3 add(const Vec3& a, const Vec3& b);
    Vec3 sub(const Vec3& a, const Vec3& b);
    Vec3 scale(const GiNaC::ex& s, const Vec3& a);
    Vec3 cross(const Vec3& a, const Vec3& b);
    GiNaC::ex dot(const Vec3& a, const Vec3& b);
    Vec3 mul(const Mat3& R, const Vec3& a);
    Vec3 mul_t(const Mat3& R, const Vec3& a);  // Rᵀ a
    Mat3 mul(const Mat3& A, const Mat3& B);
    static Mat3 transpose(const Mat3& A);

    // motion and force vectors
    /// X a: a motion vector from λ's coordinates into the body's.
    Motion to_child(const Transform& X, const Motion& a);
    /// Xᵀ f: a force from the body's coordinates into λ's.
    Force to_parent(const Transform& X, const Force& f);
    Motion add(const Motion& a, const Motion& b) { return {add(a.w, b.w), add(a.v, b.v)}; }
    Force add(const Force& a, const Force& b) { return {add(a.n, b.n), add(a.f, b.f)}; }
    /// a ×ₘ b (Featherstone's crm).
    Motion cross_motion(const Motion& a, const Motion& b);
    /// a ×_f f (Featherstone's crf).
    Force cross_force(const Motion& a, const Force& f);
    /// The power a · f.
    GiNaC::ex dot(const Motion& a, const Force& f);

    // inertias
    /// I a: the momentum of a body of inertia I moving with a.
    Force times(const Inertia& I, const Motion& a);
    Inertia sum(const Inertia& a, const Inertia& b);
    /// Xᵀ I X: a body's inertia (about its origin, in its axes) about λ's origin, in λ's axes.
    Inertia in_parent(const Transform& X, const Inertia& I);

    // 6×6 forms (the articulated-body algorithm)
    /// The 6×6 matrix of a rigid-body inertia: [I  [h]×; −[h]×  m 1].
    static Mat6 rigid(const Inertia& I);
    Vec6 mul6(const Mat6& A, const Vec6& x);
    /// Xᵀ A X: a 6×6 articulated inertia from the body's coordinates into λ's (A symmetric).
    Mat6 congruence(const Transform& X, const Mat6& A);
    static Vec6 join(const Vec3& a, const Vec3& b) { return {a[0], a[1], a[2], b[0], b[1], b[2]}; }
    static Vec3 top(const Vec6& x) { return {x[0], x[1], x[2]}; }
    static Vec3 bottom(const Vec6& x) { return {x[3], x[4], x[5]}; }

private:
    Program& p_;
};

}  // namespace derive
