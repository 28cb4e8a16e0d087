// Spatial algebra over a program: the products of motion, force and inertia in body coordinates.
#include "recursive/spatial.hpp"

namespace derive {

using GiNaC::ex;

Vec3 Spatial::let(const Vec3& a) { return {p_.let(a[0]), p_.let(a[1]), p_.let(a[2])}; }
Vec3 Spatial::add(const Vec3& a, const Vec3& b) { return let({a[0] + b[0], a[1] + b[1], a[2] + b[2]}); }
Vec3 Spatial::sub(const Vec3& a, const Vec3& b) { return let({a[0] - b[0], a[1] - b[1], a[2] - b[2]}); }
Vec3 Spatial::scale(const ex& s, const Vec3& a) { return let({s * a[0], s * a[1], s * a[2]}); }

Vec3 Spatial::cross(const Vec3& a, const Vec3& b) {
    return let({a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]});
}

ex Spatial::dot(const Vec3& a, const Vec3& b) { return p_.let(a[0] * b[0] + a[1] * b[1] + a[2] * b[2]); }

Vec3 Spatial::mul(const Mat3& R, const Vec3& a) {
    Vec3 r;
    for (int i = 0; i < 3; ++i) r[i] = p_.let(R[3 * i] * a[0] + R[3 * i + 1] * a[1] + R[3 * i + 2] * a[2]);
    return r;
}

Vec3 Spatial::mul_t(const Mat3& R, const Vec3& a) {
    Vec3 r;
    for (int i = 0; i < 3; ++i) r[i] = p_.let(R[i] * a[0] + R[3 + i] * a[1] + R[6 + i] * a[2]);
    return r;
}

Mat3 Spatial::mul(const Mat3& A, const Mat3& B) {
    Mat3 C;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) C[3 * i + j] = p_.let(A[3 * i] * B[j] + A[3 * i + 1] * B[3 + j] + A[3 * i + 2] * B[6 + j]);
    return C;
}

Mat3 Spatial::transpose(const Mat3& A) { return {A[0], A[3], A[6], A[1], A[4], A[7], A[2], A[5], A[8]}; }

Motion Spatial::to_child(const Transform& X, const Motion& a) { return {mul(X.E, a.w), mul(X.E, sub(a.v, cross(X.r, a.w)))}; }

Force Spatial::to_parent(const Transform& X, const Force& f) {
    Vec3 f0 = mul_t(X.E, f.f);
    return {add(mul_t(X.E, f.n), cross(X.r, f0)), f0};
}

Motion Spatial::cross_motion(const Motion& a, const Motion& b) { return {cross(a.w, b.w), add(cross(a.w, b.v), cross(a.v, b.w))}; }

Force Spatial::cross_force(const Motion& a, const Force& f) { return {add(cross(a.w, f.n), cross(a.v, f.f)), cross(a.w, f.f)}; }

ex Spatial::dot(const Motion& a, const Force& f) { return p_.let(dot(a.w, f.n) + dot(a.v, f.f)); }

Force Spatial::times(const Inertia& I, const Motion& a) {
    Vec3 Iw = mul(I.I, a.w);
    return {add(Iw, cross(I.h, a.v)), sub(scale(I.m, a.v), cross(I.h, a.w))};
}

Inertia Spatial::sum(const Inertia& a, const Inertia& b) {
    Inertia s;
    s.m = p_.let(a.m + b.m);
    s.h = add(a.h, b.h);
    for (int k = 0; k < 9; ++k) s.I[k] = p_.let(a.I[k] + b.I[k]);
    return s;
}

// With R = Eᵀ and h' = R h: I' = R I Rᵀ + 2 (r·h') 1 − (h' rᵀ + r h'ᵀ) + m (|r|² 1 − r rᵀ).
Inertia Spatial::in_parent(const Transform& X, const Inertia& I) {
    const Vec3& r = X.r;
    Mat3 R = transpose(X.E);
    Inertia out;
    out.m = I.m;
    Vec3 h = mul(R, I.h);
    out.h = add(h, scale(I.m, r));
    Mat3 RIRt = mul(mul(R, I.I), X.E);
    ex rh = dot(r, h), r2 = dot(r, r);
    for (unsigned a = 0; a < 3; ++a)
        for (unsigned b = 0; b < 3; ++b) {
            ex e = RIRt[3 * a + b] - h[a] * r[b] - r[a] * h[b] - I.m * r[a] * r[b];
            if (a == b) e += 2 * rh + I.m * r2;
            out.I[3 * a + b] = p_.let(e);
        }
    return out;
}

Mat6 Spatial::rigid(const Inertia& I) {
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

Vec6 Spatial::mul6(const Mat6& A, const Vec6& x) {
    Vec6 y;
    for (int r = 0; r < 6; ++r) {
        ex e = 0;
        for (int c = 0; c < 6; ++c) e += A[6 * r + c] * x[c];
        y[r] = p_.let(e);
    }
    return y;
}

Mat6 Spatial::congruence(const Transform& X, const Mat6& A) {
    const Mat3& E = X.E;
    const Vec3& r = X.r;
    Mat3 Rx = {0, -r[2], r[1], r[2], 0, -r[0], -r[1], r[0], 0};
    Mat3 F = mul(E, Rx);
    Mat6 T;  // X itself: [E 0; −E [r]× E]
    T.fill(0);
    for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) {
            T[6 * a + b] = E[3 * a + b];
            T[6 * (a + 3) + b + 3] = E[3 * a + b];
            T[6 * (a + 3) + b] = p_.let(-F[3 * a + b]);
        }
    Mat6 AX, out;
    for (int a = 0; a < 6; ++a)
        for (int b = 0; b < 6; ++b) {
            ex e = 0;
            for (int k = 0; k < 6; ++k) e += A[6 * a + k] * T[6 * k + b];
            AX[6 * a + b] = p_.let(e);
        }
    for (int a = 0; a < 6; ++a)
        for (int b = a; b < 6; ++b) {  // symmetric: the upper triangle, mirrored
            ex e = 0;
            for (int k = 0; k < 6; ++k) e += T[6 * k + a] * AX[6 * k + b];
            out[6 * a + b] = out[6 * b + a] = p_.let(e);
        }
    return out;
}

}  // namespace derive
