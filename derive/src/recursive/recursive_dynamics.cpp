// Featherstone's recursions over a kinematic tree, in body coordinates, built as programs.
// Notation (Featherstone, Rigid Body Dynamics Algorithms, 2008): motion vectors [ω; v] (v of
// the frame's origin), force vectors [n; f], λ(i) the parent, S_i the joint's motion
// subspace, X_i the transform from λ(i) to i given by E (i from λ rotation) and r (i's
// origin in λ coordinates).
#include "recursive/recursive_dynamics.hpp"

#include "model/generalized_forces.hpp"
#include "mechanics/mechanics.hpp"
#include "mechanics/kinematics.hpp"
#include "mechanics/tree.hpp"

#include <array>

namespace derive {
namespace {

using GiNaC::ex;
using Vec3 = std::array<ex, 3>;
using Mat3 = std::array<ex, 9>;  // row-major

struct Motion {
    Vec3 w{0, 0, 0}, v{0, 0, 0};
};
struct Force {
    Vec3 n{0, 0, 0}, f{0, 0, 0};
};
/// Spatial inertia about a frame's origin: mass, first moment h = m c, rotational inertia.
struct Inertia {
    ex m = 0;
    Vec3 h{0, 0, 0};
    Mat3 I{0, 0, 0, 0, 0, 0, 0, 0, 0};
};

class Recursion {
public:
    Recursion(const Model& model, Program& program) : model_(model), p_(program), n_(static_cast<unsigned>(model.nq())) {
        std::map<std::string, int> index;
        for (std::size_t i = 0; i < model.bodies.size(); ++i) index[model.bodies[i].name] = static_cast<int>(i);
        for (const Body& b : model.bodies) parent_.push_back(b.parent == "world" ? -1 : index.at(b.parent));
        joint_transforms();
        inertias();
    }

    // --- small vector algebra, every result bound in the program ---
    Vec3 let(const Vec3& a) { return {p_.let(a[0]), p_.let(a[1]), p_.let(a[2])}; }
    Vec3 add(const Vec3& a, const Vec3& b) { return let({a[0] + b[0], a[1] + b[1], a[2] + b[2]}); }
    Vec3 sub(const Vec3& a, const Vec3& b) { return let({a[0] - b[0], a[1] - b[1], a[2] - b[2]}); }
    Vec3 scale(const ex& s, const Vec3& a) { return let({s * a[0], s * a[1], s * a[2]}); }
    Vec3 cross(const Vec3& a, const Vec3& b) {
        return let({a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]});
    }
    ex dot(const Vec3& a, const Vec3& b) { return p_.let(a[0] * b[0] + a[1] * b[1] + a[2] * b[2]); }
    Vec3 mul(const Mat3& R, const Vec3& a) {
        Vec3 r;
        for (int i = 0; i < 3; ++i) r[i] = p_.let(R[3 * i] * a[0] + R[3 * i + 1] * a[1] + R[3 * i + 2] * a[2]);
        return r;
    }
    Vec3 mul_t(const Mat3& R, const Vec3& a) {  // Rᵀ a
        Vec3 r;
        for (int i = 0; i < 3; ++i) r[i] = p_.let(R[i] * a[0] + R[3 + i] * a[1] + R[6 + i] * a[2]);
        return r;
    }
    Mat3 mul(const Mat3& A, const Mat3& B) {
        Mat3 C;
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) C[3 * i + j] = p_.let(A[3 * i] * B[j] + A[3 * i + 1] * B[3 + j] + A[3 * i + 2] * B[6 + j]);
        return C;
    }

    // --- spatial algebra ---
    /// X a: a motion vector from λ's coordinates into i's.
    Motion to_child(unsigned i, const Motion& a) {
        const Mat3& E = E_[i];
        return {mul(E, a.w), mul(E, sub(a.v, cross(r_[i], a.w)))};
    }
    /// Xᵀ f: a force from i's coordinates into λ's.
    Force to_parent(unsigned i, const Force& f) {
        Vec3 f0 = mul_t(E_[i], f.f);
        return {add(mul_t(E_[i], f.n), cross(r_[i], f0)), f0};
    }
    Motion cross_motion(const Motion& a, const Motion& b) { return {cross(a.w, b.w), add(cross(a.w, b.v), cross(a.v, b.w))}; }
    Force cross_force(const Motion& a, const Force& f) { return {add(cross(a.w, f.n), cross(a.v, f.f)), cross(a.w, f.f)}; }
    Force times(const Inertia& I, const Motion& a) {
        Vec3 Iw = mul(I.I, a.w);
        return {add(Iw, cross(I.h, a.v)), sub(scale(I.m, a.v), cross(I.h, a.w))};
    }
    ex dot(const Motion& a, const Force& f) { return p_.let(dot(a.w, f.n) + dot(a.v, f.f)); }
    /// S_i ẋ for joint i (zero for a fixed joint).
    Motion joint_motion(unsigned i, const ex& rate) {
        const Joint& j = model_.bodies[i].joint;
        if (j.type == Joint::Type::revolute) return {scale(rate, j.axis), {0, 0, 0}};
        if (j.type == Joint::Type::prismatic) return {{0, 0, 0}, scale(rate, j.axis)};
        return {};
    }
    bool moves(unsigned i) const { return model_.bodies[i].joint.type != Joint::Type::fixed; }
    unsigned coordinate(unsigned i) const { return static_cast<unsigned>(model_.bodies[i].joint.coordinate); }
    std::size_t nbodies() const { return model_.bodies.size(); }

    /// Body velocities for the joint rates `rates` (by coordinate).
    std::vector<Motion> velocities(const std::vector<ex>& rates) {
        std::vector<Motion> v(nbodies());
        for (unsigned i = 0; i < nbodies(); ++i) {
            Motion from_parent = parent_[i] < 0 ? Motion{} : to_child(i, v[static_cast<unsigned>(parent_[i])]);
            Motion s = moves(i) ? joint_motion(i, rates[coordinate(i)]) : Motion{};
            v[i] = {add(from_parent.w, s.w), add(from_parent.v, s.v)};
        }
        return v;
    }

    /// RNEA: the generalized forces that produce `accel` at velocities `rates`, with the base
    /// accelerating against gravity (when `with_gravity`), plus the explicit potential's gradient.
    std::vector<ex> rnea(const std::vector<ex>& rates, const std::vector<ex>& accel, bool with_gravity) {
        std::vector<Motion> v = velocities(rates), a(nbodies());
        Motion base;
        if (with_gravity && model_.has_gravity) base.v = let({-model_.gravity[0], -model_.gravity[1], -model_.gravity[2]});
        std::vector<Force> f(nbodies());
        for (unsigned i = 0; i < nbodies(); ++i) {
            Motion from_parent = to_child(i, parent_[i] < 0 ? base : a[static_cast<unsigned>(parent_[i])]);
            if (moves(i)) {
                Motion sa = joint_motion(i, accel[coordinate(i)]);
                Motion c = cross_motion(v[i], joint_motion(i, rates[coordinate(i)]));
                from_parent = {add(add(from_parent.w, sa.w), c.w), add(add(from_parent.v, sa.v), c.v)};
            }
            a[i] = from_parent;
            Force fa = times(inertia_[i], a[i]), fb = cross_force(v[i], times(inertia_[i], v[i]));
            f[i] = {add(fa.n, fb.n), add(fa.f, fb.f)};
        }
        std::vector<ex> tau(n_, ex(0));
        for (unsigned i = static_cast<unsigned>(nbodies()); i-- > 0;) {
            if (moves(i)) tau[coordinate(i)] = dot(joint_motion(i, 1), f[i]);
            if (parent_[i] >= 0) {
                unsigned l = static_cast<unsigned>(parent_[i]);
                Force up = to_parent(i, f[i]);
                f[l] = {add(f[l].n, up.n), add(f[l].f, up.f)};
            }
        }
        if (with_gravity)
            for (unsigned k = 0; k < n_; ++k) tau[k] = p_.let(tau[k] + potential_gradient(k));
        return tau;
    }

    /// CRBA: M column by column from the composite inertias.
    std::vector<std::vector<ex>> crba() {
        std::vector<Inertia> Ic = inertia_;
        for (unsigned i = static_cast<unsigned>(nbodies()); i-- > 0;)
            if (parent_[i] >= 0) {
                unsigned l = static_cast<unsigned>(parent_[i]);
                Ic[l] = sum(Ic[l], inertia_in_parent(i, Ic[i]));
            }
        std::vector<std::vector<ex>> M(n_, std::vector<ex>(n_, ex(0)));
        for (unsigned i = 0; i < nbodies(); ++i) {
            if (!moves(i)) continue;
            Force F = times(Ic[i], joint_motion(i, 1));
            unsigned ci = coordinate(i);
            M[ci][ci] = dot(joint_motion(i, 1), F);
            for (int j = static_cast<int>(i); parent_[static_cast<unsigned>(j)] >= 0;) {
                F = to_parent(static_cast<unsigned>(j), F);
                j = parent_[static_cast<unsigned>(j)];
                if (!moves(static_cast<unsigned>(j))) continue;
                unsigned cj = coordinate(static_cast<unsigned>(j));
                M[ci][cj] = M[cj][ci] = dot(joint_motion(static_cast<unsigned>(j), 1), F);
            }
        }
        return M;
    }

    /// Generalized momentum p = M q̇, from the composite momenta (O(n)).
    std::vector<ex> momentum(const std::vector<ex>& rates) {
        std::vector<Motion> v = velocities(rates);
        std::vector<Force> h(nbodies());
        for (unsigned i = 0; i < nbodies(); ++i) h[i] = times(inertia_[i], v[i]);
        std::vector<ex> p(n_, ex(0));
        for (unsigned i = static_cast<unsigned>(nbodies()); i-- > 0;) {
            if (moves(i)) p[coordinate(i)] = dot(joint_motion(i, 1), h[i]);
            if (parent_[i] >= 0) {
                unsigned l = static_cast<unsigned>(parent_[i]);
                Force up = to_parent(i, h[i]);
                h[l] = {add(h[l].n, up.n), add(h[l].f, up.f)};
            }
        }
        return p;
    }

    ex kinetic_energy(const std::vector<ex>& rates) {
        std::vector<Motion> v = velocities(rates);
        ex K = 0;
        for (unsigned i = 0; i < nbodies(); ++i) K += dot(v[i], times(inertia_[i], v[i]));
        return p_.let(K / 2);
    }

    /// U = −Σ m g·c (world positions of the centres of mass) + the explicit potential.
    ex potential_energy() {
        ex U = model_.potential;
        if (!model_.has_gravity) return p_.let(U);
        std::vector<Mat3> R(nbodies());  // world from body
        std::vector<Vec3> o(nbodies());  // body origin in world coordinates
        for (unsigned i = 0; i < nbodies(); ++i) {
            Mat3 Rt = transpose(E_[i]);  // parent from body
            if (parent_[i] < 0) {
                R[i] = Rt;
                o[i] = r_[i];
            } else {
                unsigned l = static_cast<unsigned>(parent_[i]);
                R[i] = mul(R[l], Rt);
                o[i] = add(o[l], mul(R[l], r_[i]));
            }
            const Inertia& I = inertia_[i];
            if (I.m.is_zero()) continue;
            Vec3 first_moment = add(scale(I.m, o[i]), mul(R[i], I.h));  // m (o + R c)
            U -= dot(let(model_.gravity), first_moment);
        }
        return p_.let(U);
    }

    /// M = Lᵀ D L along the tree (Featherstone's LTDL: from the leaves up, so a branched tree
    /// makes no fill-in). L is unit lower triangular in coordinate order of the bodies.
    struct Factor {
        std::vector<std::vector<ex>> L;  // L[k][i], i < k
        std::vector<ex> inv_d;
        std::vector<unsigned> order;     // coordinates in tree order (parents first)
    };
    Factor ltdl(std::vector<std::vector<ex>> M) {
        Factor F;
        for (unsigned b = 0; b < nbodies(); ++b)
            if (moves(b)) F.order.push_back(coordinate(b));
        const std::size_t n = F.order.size();
        // Work in tree order: position k ↔ coordinate order[k]; ancestors have smaller positions.
        std::vector<std::vector<ex>> A(n, std::vector<ex>(n));
        for (std::size_t i = 0; i < n; ++i)
            for (std::size_t j = 0; j < n; ++j) A[i][j] = M[F.order[i]][F.order[j]];
        F.inv_d.assign(n, 0);
        for (std::size_t k = n; k-- > 0;) {
            ex inv = p_.let(1 / A[k][k]);
            F.inv_d[k] = inv;
            // Nearest ancestors first: row k's entries left of i are still those of M.
            for (std::size_t i = k; i-- > 0;) {
                if (A[k][i].is_zero()) continue;
                ex a = p_.let(A[k][i] * inv);
                for (std::size_t j = 0; j <= i; ++j)
                    if (!A[k][j].is_zero()) A[i][j] = p_.let(A[i][j] - A[k][j] * a);
                A[k][i] = a;
            }
        }
        F.L = A;
        return F;
    }
    /// x = M⁻¹ b from the factor (b and x by coordinate).
    std::vector<ex> solve(const Factor& F, const std::vector<ex>& b) {
        const std::size_t n = F.order.size();
        std::vector<ex> y(n);
        for (std::size_t k = 0; k < n; ++k) y[k] = b[F.order[k]];
        for (std::size_t k = n; k-- > 0;)
            for (std::size_t i = 0; i < k; ++i)
                if (!F.L[k][i].is_zero() && !y[k].is_zero()) y[i] = p_.let(y[i] - F.L[k][i] * y[k]);
        for (std::size_t k = 0; k < n; ++k) y[k] = p_.let(y[k] * F.inv_d[k]);
        for (std::size_t k = 0; k < n; ++k)
            for (std::size_t i = 0; i < k; ++i)
                if (!F.L[k][i].is_zero() && !y[i].is_zero()) y[k] = p_.let(y[k] - F.L[k][i] * y[i]);
        std::vector<ex> x(n_, ex(0));
        for (std::size_t k = 0; k < n; ++k) x[F.order[k]] = y[k];
        return x;
    }

    // --- articulated-body algorithm (Featherstone 2008, Table 7.1), 6×6 in body coordinates ---
    using Vec6 = std::array<ex, 6>;
    using Mat6 = std::array<ex, 36>;  // row-major, acting on [ω; v], giving [n; f]

    Mat6 rigid(const Inertia& I) {
        Mat6 A;
        A.fill(0);
        const Vec3& h = I.h;
        Mat3 H = {0, -h[2], h[1], h[2], 0, -h[0], -h[1], h[0], 0};  // [h]×
        for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 3; ++c) {
                A[6 * r + c] = I.I[3 * r + c];
                A[6 * r + c + 3] = H[3 * r + c];
                A[6 * (r + 3) + c] = -H[3 * r + c];
            }
        for (int r = 0; r < 3; ++r) A[6 * (r + 3) + r + 3] = I.m;
        return A;
    }
    Vec6 mul6(const Mat6& A, const Vec6& x) {
        Vec6 y;
        for (int r = 0; r < 6; ++r) {
            ex e = 0;
            for (int c = 0; c < 6; ++c) e += A[6 * r + c] * x[c];
            y[r] = p_.let(e);
        }
        return y;
    }
    /// Xᵀ A X for the transform X of body i: A from i's coordinates into λ's.
    Mat6 congruence(unsigned i, const Mat6& A) {
        const Mat3& E = E_[i];
        const Vec3& r = r_[i];
        Mat3 Rx = {0, -r[2], r[1], r[2], 0, -r[0], -r[1], r[0], 0};
        Mat3 F = mul(E, Rx);
        Mat6 X;
        X.fill(0);
        for (int a = 0; a < 3; ++a)
            for (int b = 0; b < 3; ++b) {
                X[6 * a + b] = E[3 * a + b];
                X[6 * (a + 3) + b + 3] = E[3 * a + b];
                X[6 * (a + 3) + b] = p_.let(-F[3 * a + b]);
            }
        Mat6 AX, out;
        for (int a = 0; a < 6; ++a)
            for (int b = 0; b < 6; ++b) {
                ex e = 0;
                for (int k = 0; k < 6; ++k) e += A[6 * a + k] * X[6 * k + b];
                AX[6 * a + b] = p_.let(e);
            }
        for (int a = 0; a < 6; ++a)
            for (int b = a; b < 6; ++b) {  // symmetric: the upper triangle, mirrored
                ex e = 0;
                for (int k = 0; k < 6; ++k) e += X[6 * k + a] * AX[6 * k + b];
                out[6 * a + b] = out[6 * b + a] = p_.let(e);
            }
        return out;
    }
    static Vec6 join(const Vec3& a, const Vec3& b) { return {a[0], a[1], a[2], b[0], b[1], b[2]}; }
    static Vec3 top(const Vec6& x) { return {x[0], x[1], x[2]}; }
    static Vec3 bottom(const Vec6& x) { return {x[3], x[4], x[5]}; }

    /// ddq for the generalized forces `tau` (by coordinate) at velocities `rates`, gravity on.
    std::vector<ex> aba(const std::vector<ex>& rates, std::vector<ex> tau) {
        for (unsigned k = 0; k < n_; ++k) tau[k] = p_.let(tau[k] - potential_gradient(k));
        const std::size_t N = nbodies();
        std::vector<Motion> v = velocities(rates), c(N);
        std::vector<Mat6> IA(N);
        std::vector<Vec6> pA(N), U(N);
        std::vector<ex> Dinv(N), u(N);
        for (unsigned i = 0; i < N; ++i) {
            c[i] = moves(i) ? cross_motion(v[i], joint_motion(i, rates[coordinate(i)])) : Motion{};
            IA[i] = rigid(inertia_[i]);
            Force b = cross_force(v[i], times(inertia_[i], v[i]));
            pA[i] = join(b.n, b.f);
        }
        for (unsigned i = static_cast<unsigned>(N); i-- > 0;) {
            Mat6 Ia = IA[i];
            Vec6 pa = pA[i];
            Vec6 ci = join(c[i].w, c[i].v);
            if (moves(i)) {
                Motion s = joint_motion(i, 1);
                Vec6 S = join(s.w, s.v);
                U[i] = mul6(IA[i], S);
                ex D = 0, sp = 0;
                for (int k = 0; k < 6; ++k) {
                    D += S[k] * U[i][k];
                    sp += S[k] * pA[i][k];
                }
                Dinv[i] = p_.let(1 / p_.let(D));
                u[i] = p_.let(tau[coordinate(i)] - sp);
                for (int a = 0; a < 6; ++a)
                    for (int b = a; b < 6; ++b) Ia[6 * a + b] = Ia[6 * b + a] = p_.let(IA[i][6 * a + b] - U[i][a] * U[i][b] * Dinv[i]);
                ex ud = p_.let(u[i] * Dinv[i]);
                Vec6 Ic = mul6(Ia, ci);
                for (int k = 0; k < 6; ++k) pa[k] = p_.let(pA[i][k] + Ic[k] + U[i][k] * ud);
            } else {
                Vec6 Ic = mul6(Ia, ci);
                for (int k = 0; k < 6; ++k) pa[k] = p_.let(pA[i][k] + Ic[k]);
            }
            if (parent_[i] >= 0) {
                unsigned l = static_cast<unsigned>(parent_[i]);
                Mat6 up = congruence(i, Ia);
                for (int k = 0; k < 36; ++k) IA[l][k] = p_.let(IA[l][k] + up[k]);
                Force f = to_parent(i, {top(pa), bottom(pa)});
                for (int k = 0; k < 3; ++k) {
                    pA[l][k] = p_.let(pA[l][k] + f.n[k]);
                    pA[l][k + 3] = p_.let(pA[l][k + 3] + f.f[k]);
                }
            }
        }
        Motion base;
        if (model_.has_gravity) base.v = let({-model_.gravity[0], -model_.gravity[1], -model_.gravity[2]});
        std::vector<Motion> a(N);
        std::vector<ex> ddq(n_, ex(0));
        for (unsigned i = 0; i < N; ++i) {
            Motion ap = to_child(i, parent_[i] < 0 ? base : a[static_cast<unsigned>(parent_[i])]);
            ap = {add(ap.w, c[i].w), add(ap.v, c[i].v)};
            if (moves(i)) {
                ex Ua = 0;
                Vec6 A6 = join(ap.w, ap.v);
                for (int k = 0; k < 6; ++k) Ua += U[i][k] * A6[k];
                ex qdd = p_.let((u[i] - p_.let(Ua)) * Dinv[i]);
                ddq[coordinate(i)] = qdd;
                Motion s = joint_motion(i, qdd);
                ap = {add(ap.w, s.w), add(ap.v, s.v)};
            }
            a[i] = ap;
        }
        return ddq;
    }

private:
    ex potential_gradient(unsigned k) {
        if (model_.potential.is_zero()) return 0;
        return model_.potential.diff(model_.coordinates[k].q);
    }

    static Mat3 transpose(const Mat3& A) { return {A[0], A[3], A[6], A[1], A[4], A[7], A[2], A[5], A[8]}; }

    static Mat3 as_mat3(const GiNaC::matrix& m) {
        Mat3 A;
        for (unsigned k = 0; k < 9; ++k) A[k] = m(k / 3, k % 3);
        return A;
    }

    // E_i (i from λ) and r_i for every body: origin · joint motion.
    void joint_transforms() {
        for (unsigned i = 0; i < nbodies(); ++i) {
            const Body& b = model_.bodies[i];
            // URDF: R = Rz(yaw) Ry(pitch) Rx(roll), parent from joint frame.
            Mat3 R0 = mul(mul(as_mat3(elementary_rotation('z', b.origin_rpy[2])), as_mat3(elementary_rotation('y', b.origin_rpy[1]))),
                          as_mat3(elementary_rotation('x', b.origin_rpy[0])));
            Vec3 r = let(b.origin_xyz);
            Mat3 R = R0;
            if (b.joint.type == Joint::Type::revolute) {
                // Rodrigues with sin q, cos q and 1 − cos q as temporaries; zeros of the axis vanish.
                ex q = model_.coordinates[b.joint.coordinate].q;
                ex c = p_.let(GiNaC::cos(q)), s = p_.let(GiNaC::sin(q)), vc = p_.let(1 - c);
                Mat3 Rj = as_mat3(axis_rotation(b.joint.axis, c, s, vc));
                for (auto& x : Rj) x = p_.let(GiNaC::expand(x));
                R = mul(R0, Rj);
            } else if (b.joint.type == Joint::Type::prismatic) {
                ex q = model_.coordinates[b.joint.coordinate].q;
                r = add(r, mul(R0, scale(q, b.joint.axis)));
            }
            E_.push_back(transpose(R));
            r_.push_back(r);
        }
    }

    void inertias() {
        for (const Body& b : model_.bodies) {
            Inertia I;
            if (b.has_mass) {
                I.m = p_.let(b.mass);
                const Vec3& c = b.com;
                I.h = scale(I.m, let(c));
                // About the origin: I_c + m (|c|² 1 − c cᵀ).
                ex c2 = c[0] * c[0] + c[1] * c[1] + c[2] * c[2];
                for (unsigned r = 0; r < 3; ++r)
                    for (unsigned s = 0; s < 3; ++s)
                        I.I[3 * r + s] = p_.let(GiNaC::expand(b.inertia(r, s) + b.mass * ((r == s ? c2 : ex(0)) - c[r] * c[s])));
            }
            inertia_.push_back(I);
        }
    }

    Inertia sum(const Inertia& a, const Inertia& b) {
        Inertia s;
        s.m = p_.let(a.m + b.m);
        s.h = add(a.h, b.h);
        for (int k = 0; k < 9; ++k) s.I[k] = p_.let(a.I[k] + b.I[k]);
        return s;
    }

    // Inertia of body i (about its origin, its axes) in λ's coordinates, about λ's origin:
    // with R = Eᵀ and h' = R h, I' = R I Rᵀ + 2 (r·h') 1 − (h' rᵀ + r h'ᵀ) + m (|r|² 1 − r rᵀ).
    Inertia inertia_in_parent(unsigned i, const Inertia& I) {
        const Vec3& r = r_[i];
        Mat3 R = transpose(E_[i]);
        Inertia out;
        out.m = I.m;
        Vec3 h = mul(R, I.h);
        out.h = add(h, scale(I.m, r));
        Mat3 RIRt = mul(mul(R, I.I), E_[i]);
        ex rh = dot(r, h), r2 = dot(r, r);
        for (unsigned a = 0; a < 3; ++a)
            for (unsigned b = 0; b < 3; ++b) {
                ex e = RIRt[3 * a + b] - h[a] * r[b] - r[a] * h[b] - I.m * r[a] * r[b];
                if (a == b) e += 2 * rh + I.m * r2;
                out.I[3 * a + b] = p_.let(e);
            }
        return out;
    }

    const Model& model_;
    Program& p_;
    unsigned n_;
    std::vector<int> parent_;
    std::vector<Mat3> E_;
    std::vector<Vec3> r_;
    std::vector<Inertia> inertia_;
};

std::vector<ex> symbols_of(const Model& m, int which) {  // 0 q, 1 dq, 2 ddq
    std::vector<ex> s;
    for (const auto& c : m.coordinates) s.push_back(which == 0 ? ex(c.q) : which == 1 ? ex(c.dq) : ex(c.ddq));
    return s;
}

/// Q(q, dq, u) = Qu + Qd, each entry bound in the program (small: a few terms a coordinate).
std::vector<ex> program_forces(Program& p, const std::vector<ex>& Q) {
    std::vector<ex> bound;
    for (const ex& e : Q) bound.push_back(p.let(e));
    return bound;
}

}  // namespace

std::vector<GiNaC::symbol> direction_symbols(const Model& model) {
    // One set per model, so that every program of the model names the same symbols.
    static std::map<std::string, std::vector<GiNaC::symbol>> made;
    std::vector<GiNaC::symbol>& s = made[model.name + "/" + std::to_string(model.nq())];
    while (s.size() < 2 * model.nq())
        s.emplace_back(s.size() < model.nq() ? "sq" + std::to_string(s.size()) : "sdq" + std::to_string(s.size() - model.nq()));
    return s;
}

CoordinateTree coordinate_tree(const Model& model) {
    CoordinateTree t;
    std::map<std::string, int> position_of_body;  // position of the body's nearest moving ancestor-or-self
    for (const Body& b : model.bodies) {
        int up = b.parent == "world" ? -1 : position_of_body.at(b.parent);
        if (b.joint.type == Joint::Type::fixed) {
            position_of_body[b.name] = up;
            continue;
        }
        t.order.push_back(static_cast<int>(b.joint.coordinate));
        t.parent.push_back(up);
        position_of_body[b.name] = static_cast<int>(t.order.size()) - 1;
    }
    return t;
}

Program recursive_program(const Model& model, DynamicsFunction function) {
    Program p;
    Recursion rec(model, p);
    const unsigned n = static_cast<unsigned>(model.nq());
    const std::vector<ex> zero(n, ex(0)), q = symbols_of(model, 0), dq = symbols_of(model, 1), ddq = symbols_of(model, 2);
    auto output_matrix = [&](const std::string& name, const std::vector<std::vector<ex>>& A) {
        for (unsigned j = 0; j < A[0].size(); ++j)
            for (unsigned i = 0; i < A.size(); ++i) p.output(name, i + j * static_cast<unsigned>(A.size()), A[i][j]);
    };
    auto output_vector = [&](const std::string& name, const std::vector<ex>& v) {
        for (unsigned i = 0; i < v.size(); ++i) p.output(name, i, v[i]);
    };
    auto bias_rhs = [&]() {  // b = Q(u) − h
        std::vector<ex> h = rec.rnea(dq, zero, true), Q = program_forces(p, generalized_forces(model)), b(n);
        for (unsigned i = 0; i < n; ++i) b[i] = p.let(Q[i] - h[i]);
        return b;
    };
    switch (function) {
        case DynamicsFunction::mass_matrix: output_matrix("M", rec.crba()); break;
        case DynamicsFunction::gravity: output_vector("G", rec.rnea(zero, zero, true)); break;
        case DynamicsFunction::bias: output_vector("h", rec.rnea(dq, zero, true)); break;
        case DynamicsFunction::inverse_dynamics: {
            std::vector<ex> tau = rec.rnea(dq, ddq, true), Qd = program_forces(p, dissipative_forces(model));
            for (unsigned i = 0; i < n; ++i) tau[i] = p.let(tau[i] - Qd[i]);
            output_vector("Q", tau);
            break;
        }
        case DynamicsFunction::dissipative_forces: output_vector("Qd", program_forces(p, dissipative_forces(model))); break;
        case DynamicsFunction::generalized_force: output_vector("Q", program_forces(p, generalized_forces(model))); break;
        case DynamicsFunction::input_map: {
            std::vector<std::vector<ex>> B = input_map(model);
            for (unsigned j = 0; j < B.size(); ++j)
                for (unsigned i = 0; i < n; ++i) p.output("Bu", i + j * n, p.let(B[j][i]));
            break;
        }
        case DynamicsFunction::kinetic_energy: p.output("energy", 0, rec.kinetic_energy(dq)); break;
        case DynamicsFunction::potential_energy: p.output("energy", 0, rec.potential_energy()); break;
        case DynamicsFunction::forward_dynamics: {
            auto F = rec.ltdl(rec.crba());
            output_vector("ddq", rec.solve(F, bias_rhs()));
            break;
        }
        case DynamicsFunction::coriolis_matrix: {
            auto M = rec.crba();
            std::vector<ex> mom = rec.momentum(dq);
            GiNaC::exmap along_dq;
            for (unsigned j = 0; j < n; ++j) along_dq[q[j]] = dq[j];
            const std::size_t base = p.statements().size();
            Program::Tangents t = p.forward_tangents(along_dq, {}, base);
            std::vector<std::vector<ex>> Mdot(n, std::vector<ex>(n)), V(n, std::vector<ex>(n));
            for (unsigned i = 0; i < n; ++i)
                for (unsigned j = 0; j < n; ++j) Mdot[i][j] = p.tangent_of(M[i][j], t);
            for (unsigned j = 0; j < n; ++j) {
                Program::Tangents tj = p.forward_tangents({{q[j], 1}}, {}, base);
                for (unsigned k = 0; k < n; ++k) V[k][j] = p.tangent_of(mom[k], tj);
            }
            std::vector<std::vector<ex>> C(n, std::vector<ex>(n));
            for (unsigned k = 0; k < n; ++k)
                for (unsigned j = 0; j < n; ++j) C[k][j] = p.let((Mdot[k][j] + V[k][j] - V[j][k]) / 2);
            output_matrix("C", C);
            break;
        }
        case DynamicsFunction::forward_dynamics_aba: output_vector("ddq", rec.aba(dq, program_forces(p, generalized_forces(model)))); break;
        case DynamicsFunction::mass_and_bias: {
            output_matrix("M", rec.crba());
            output_vector("h", rec.rnea(dq, zero, true));
            break;
        }
        case DynamicsFunction::inverse_dynamics_tangent: {
            std::vector<ex> tau = rec.rnea(dq, ddq, true), Q = program_forces(p, generalized_forces(model));
            for (unsigned i = 0; i < n; ++i) tau[i] = p.let(tau[i] - Q[i]);
            std::vector<GiNaC::symbol> s = direction_symbols(model);
            GiNaC::exmap seeds;
            for (unsigned j = 0; j < n; ++j) {
                seeds[q[j]] = s[j];
                seeds[dq[j]] = s[n + j];
            }
            const std::size_t base = p.statements().size();
            Program::Tangents t = p.forward_tangents(seeds, {}, base);
            for (unsigned i = 0; i < n; ++i) p.output("dtau", i, p.tangent_of(tau[i], t));
            break;
        }
        case DynamicsFunction::momentum_tangent: {
            std::vector<ex> mom = rec.momentum(dq);
            std::vector<GiNaC::symbol> s = direction_symbols(model);
            GiNaC::exmap seeds;
            for (unsigned j = 0; j < n; ++j) seeds[q[j]] = s[j];
            const std::size_t base = p.statements().size();
            Program::Tangents t = p.forward_tangents(seeds, {}, base);
            for (unsigned k = 0; k < n; ++k) p.output("dp", k, p.tangent_of(mom[k], t));
            break;
        }
        case DynamicsFunction::rhs_jacobian: {
            auto F = rec.ltdl(rec.crba());
            // ddq of its own temporaries, held constant: ∂RNEA/∂q at fixed ddq, not through the solve.
            std::vector<ex> x = rec.solve(F, bias_rhs());
            std::set<ex, GiNaC::ex_is_less> frozen;
            for (ex& xi : x) {
                xi = p.copy(xi);
                frozen.insert(xi);
            }
            // M ddq = Q(q, dq, u) − h: the Jacobian differentiates RNEA − Q.
            std::vector<ex> tau = rec.rnea(dq, x, true), Q = program_forces(p, generalized_forces(model));
            for (unsigned i = 0; i < n; ++i) tau[i] = p.let(tau[i] - Q[i]);
            const unsigned nx = 2 * n, nu = static_cast<unsigned>(model.nu());
            const std::size_t base = p.statements().size();
            std::vector<std::vector<ex>> A(nx, std::vector<ex>(nx, ex(0))), B(nx, std::vector<ex>(nu, ex(0)));
            for (unsigned i = 0; i < n; ++i) A[i][n + i] = 1;
            for (unsigned k = 0; k < nx; ++k) {
                Program::Tangents t = p.forward_tangents({{k < n ? q[k] : dq[k - n], 1}}, frozen, base);
                std::vector<ex> column(n);
                for (unsigned i = 0; i < n; ++i) column[i] = p.let(-p.tangent_of(tau[i], t));
                std::vector<ex> y = rec.solve(F, column);
                for (unsigned i = 0; i < n; ++i) A[n + i][k] = y[i];
            }
            std::vector<std::vector<ex>> Bu = input_map(model);
            for (unsigned j = 0; j < nu; ++j) {
                std::vector<ex> column = program_forces(p, Bu[j]);
                std::vector<ex> y = rec.solve(F, column);
                for (unsigned i = 0; i < n; ++i) B[n + i][j] = y[i];
            }
            output_matrix("A", A);
            if (nu > 0) output_matrix("B", B);
            break;
        }
    }
    return p.pruned();
}

}  // namespace derive
