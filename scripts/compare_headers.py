#!/usr/bin/env python3
"""Compares the numbers of two sets of generated C++ headers, function by function.

    scripts/compare_headers.py BEFORE_DIR AFTER_DIR [--recursive-only] [--tolerance 1e-14]

For every <name>.hpp present in both folders, one small program includes the BEFORE header in
namespace `before` and the AFTER header in namespace `after`, and evaluates every public
function of the BEFORE header (the signatures taking Params<T>) in both, at 8 seeded states and
parameter sets (each parameter its default times a factor in [0.5, 1.5]); where AFTER also has
prepare(), the overloads taking Prepared<T> are evaluated too and compared with BEFORE. The
error of an output array is max |after − before| / max |before| over the array (relative to
the array's scale: entries that cancel to nearly zero make entrywise ratios meaningless).
Where it exceeds the tolerance, both are also compared with BEFORE evaluated in long double
(T = long double): the change passes if AFTER's largest error against that is at most twice
BEFORE's own (rounding differences amplified by ill-conditioned solves of long chains).
Prints one line a header with the largest error of each function, and exits 1 if any error
exceeds the tolerance or a header does not compile. Used to show that a change of the code
generator changed the text of the recursive headers but not their results.
"""
import argparse
import os
import re
import subprocess
import sys
import tempfile

SIGNATURE = re.compile(r"^DERIVE_HOST_DEVICE inline (void|T) (\w+)\(const Params<T>& p((?:, (?:const T\*|T\*) \w+)*)\) noexcept")

PROGRAM = r"""
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>
namespace before {
#include "%(before)s"
}
namespace after {
#include "%(after)s"
}
namespace B = before::%(name)s;
namespace A = after::%(name)s;
template <class X, class Y>
static double worst_of(const std::vector<X>& a, const std::vector<Y>& b) {
    double scale = 0, err = 0;
    for (std::size_t i = 0; i < a.size(); ++i) {
        scale = std::fmax(scale, std::fabs(double(a[i])));
        err = std::fmax(err, std::fabs(double(a[i] - b[i])));
    }
    if (std::isnan(err)) return INFINITY;
    return scale > 0 ? err / scale : err;
}
int main() {
    constexpr int cap = 4 * (B::nx + 1) * (B::nx + B::nu + 1);
    static_assert(B::nq == A::nq && B::nu == A::nu && B::np == A::np, "layouts differ");
    std::mt19937 rng(20251218);
    std::uniform_real_distribution<double> angle(-3.1, 3.1), rate(-2.0, 2.0), factor(0.5, 1.5);
%(declare)s
    bool bad = false;
    for (int trial = 0; trial < 8; ++trial) {
        B::Params<double> pb;
        A::Params<double> pa;
        B::Params<long double> pl;
        for (int i = 0; i < B::np; ++i) {
            double f = factor(rng);
            *B::parameter(pb, i) *= f;
            *A::parameter(pa, i) *= f;
            *B::parameter(pl, i) = *B::parameter(pb, i);
        }
%(prepare)s
        std::vector<double> in_q(cap), in_dq(cap), in_ddq(cap), in_u(cap), in_x(cap);
        for (int i = 0; i < cap; ++i) {
            in_q[i] = angle(rng);
            in_dq[i] = rate(rng);
            in_ddq[i] = rate(rng);
            in_u[i] = rate(rng);
        }
        for (int i = 0; i < B::nq; ++i) {
            in_x[i] = in_q[i];
            in_x[B::nq + i] = in_dq[i];
        }
        std::vector<long double> lin_q(in_q.begin(), in_q.end()), lin_dq(in_dq.begin(), in_dq.end()),
            lin_ddq(in_ddq.begin(), in_ddq.end()), lin_u(in_u.begin(), in_u.end()), lin_x(in_x.begin(), in_x.end());
%(calls)s
    }
%(report)s
    return bad ? 1 : 0;
}
"""


def functions(header):
    out = []
    in_detail = False
    with open(header) as f:
        for line in f:
            if line.startswith("namespace detail"):
                in_detail = True
            elif line.startswith("}  // namespace detail"):
                in_detail = False
            m = SIGNATURE.match(line)
            if m and not in_detail:
                args = [a.split()[-1] for a in m.group(3).split(", ") if a]
                kinds = ["out" if a.startswith("T*") else "in" for a in m.group(3).split(", ")[1:]]
                out.append((m.group(2), m.group(1) == "T", list(zip(args, kinds))))
    return out


def program(before, after, tolerance):
    fns = functions(before)
    text = open(after).read()
    prepared = "prepare(const Params<T>& p)" in text
    declare, calls, report = [], [], []
    for name, scalar, args in fns:
        variants = ["after"] + (["prepared"] if prepared else [])
        for v in variants:
            declare.append("    double worst_%s_%s = 0, eb_%s_%s = 0, ea_%s_%s = 0;" % (name, v, name, v, name, v))
        outs = [a for a, k in args if k == "out"]
        ins = [a for a, k in args if k == "in"]
        calls.append("        {")
        for o in outs:
            calls.append("            std::vector<long double> ref_%s(cap, 0.25L);" % o)
        argl = ["pl"] + ["lin_%s.data()" % a for a in ins] + ["ref_%s.data()" % o for o in outs]
        if scalar:
            calls.append("            std::vector<long double> ref_r{B::%s(%s)};" % (name, ", ".join(argl)))
        else:
            calls.append("            B::%s(%s);" % (name, ", ".join(argl)))
        for who in ["before"] + variants:
            for o in outs:
                calls.append("            std::vector<double> %s_%s(cap, 0.25);" % (who, o))
            p = {"before": "pb", "after": "pa", "prepared": "pp"}[who]
            argl = [p] + ["in_%s.data()" % a for a in ins] + ["%s_%s.data()" % (who, o) for o in outs]
            ns = "B" if who == "before" else "A"
            call = "%s::%s(%s)" % (ns, name, ", ".join(argl))
            if scalar:
                calls.append("            std::vector<double> %s_r{%s};" % (who, call))
            else:
                calls.append("            %s;" % call)
        for v in variants:
            vals = (["%s_r" % "%s"] if scalar else ["%%s_%s" % o for o in outs])
            for pattern in vals:
                calls.append("            worst_%s_%s = std::fmax(worst_%s_%s, worst_of(%s, %s));"
                             % (name, v, name, v, pattern % "before", pattern % v))
                calls.append("            eb_%s_%s = std::fmax(eb_%s_%s, worst_of(%s, %s));"
                             % (name, v, name, v, pattern % "before", pattern % "ref"))
                calls.append("            ea_%s_%s = std::fmax(ea_%s_%s, worst_of(%s, %s));"
                             % (name, v, name, v, pattern % v, pattern % "ref"))
        calls.append("        }")
        for v in variants:
            report.append('    std::printf("%%s%%s %%.2e", "%s", "%s", worst_%s_%s);'
                          % (" " + name, "" if v == "after" else "(prepared)", name, v))
            # Beyond the tolerance, a change still passes if its largest error against the long
            # double evaluation of BEFORE is at most twice BEFORE's own: rounding amplified by
            # an ill-conditioned solve (long chains), not a different result.
            report.append('    if (worst_%s_%s > tolerance) {' % (name, v))
            report.append('        std::printf(" [vs long double: before %%.2e, after %%.2e]", eb_%s_%s, ea_%s_%s);' % (name, v, name, v))
            report.append('        if (ea_%s_%s > 2 * eb_%s_%s) bad = true;' % (name, v, name, v))
            report.append('    }')
    prep = "        const auto pp = A::prepare(pa);" if prepared else ""
    return ("static const double tolerance = %r;\n" % tolerance) + PROGRAM % {"name": os.path.basename(before)[:-4], "before": os.path.abspath(before), "after": os.path.abspath(after), "declare": "\n".join(declare),
                      "prepare": prep, "calls": "\n".join(calls), "report": "\n".join(report)}


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("before")
    ap.add_argument("after")
    ap.add_argument("--recursive-only", action="store_true", help="only headers whose formulation is recursive")
    ap.add_argument("--tolerance", type=float, default=1e-14)
    ap.add_argument("--compiler", default=os.environ.get("CXX", "g++"))
    a = ap.parse_args()
    failed = False
    names = sorted(n for n in os.listdir(a.before) if n.endswith(".hpp") and os.path.exists(os.path.join(a.after, n)))
    with tempfile.TemporaryDirectory() as tmp:
        for n in names:
            before, after = os.path.join(a.before, n), os.path.join(a.after, n)
            if a.recursive_only and "Formulation: recursive" not in open(before).read():
                continue
            src, exe = os.path.join(tmp, "compare.cpp"), os.path.join(tmp, "compare")
            with open(src, "w") as f:
                f.write(program(before, after, a.tolerance))
            r = subprocess.run([a.compiler, "-std=c++17", "-O0", "-w", src, "-o", exe], capture_output=True, text=True)
            if r.returncode != 0:
                print("%s: does not compile\n%s" % (n, r.stderr[:2000]))
                failed = True
                continue
            run = subprocess.run([exe], capture_output=True, text=True)
            bad = run.returncode != 0 or "e" not in run.stdout
            failed = failed or bad
            print("%s%s:%s" % ("FAIL " if bad else "", n, run.stdout), flush=True)
    sys.exit(1 if failed else 0)


if __name__ == "__main__":
    main()
