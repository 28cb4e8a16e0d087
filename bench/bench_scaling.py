#!/usr/bin/python3
"""The scaling benchmark of the recursive formulation: n-link chains in tree form,
planar (parallel hinges) and spatial (axes z, y, z, ..., full inertia tensors), at
n = 2, 3, 4, 6, 8, 12, 20, 30. For each: `derive generate` as a whole process (wall time, peak
memory), g++ -O2 on the header, and forward_dynamics and rhs_jacobian against MuJoCo's
pipeline (kinematics, comPos, crb, factorM, comVel, rne, solveM) and its forward-difference
Jacobian on the same bodies, timed side by side in one process. Prints a table with ratios.

    bench_scaling.py DERIVE_BINARY [--sizes 2,3,...] [--kinds planar,spatial] [--urdf FILE ...] [--keep DIR]

--urdf adds real robots (e.g. DART's KR5 and WAM): their header straight from the URDF, and
MuJoCo loading the same file with its geometry stripped and its inertias kept as written.
"""
import argparse, json, math, os, re, resource, shutil, subprocess, sys, tempfile, time, tomllib

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import make_chain  # noqa: E402


def run_measured(cmd):
    """Wall seconds and peak resident MB of one child process."""
    start = time.perf_counter()
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    out = proc.stdout.read()
    _, status, usage = os.wait4(proc.pid, 0)
    wall = time.perf_counter() - start
    if os.waitstatus_to_exitcode(status) != 0:
        sys.exit(f"failed: {' '.join(cmd)}\n{out}")
    return wall, usage.ru_maxrss / 1024, out


def quaternion(R):
    w = math.sqrt(max(0.0, 1 + R[0, 0] + R[1, 1] + R[2, 2])) / 2
    x = math.copysign(math.sqrt(max(0.0, 1 + R[0, 0] - R[1, 1] - R[2, 2])) / 2, R[2, 1] - R[1, 2])
    y = math.copysign(math.sqrt(max(0.0, 1 - R[0, 0] + R[1, 1] - R[2, 2])) / 2, R[0, 2] - R[2, 0])
    z = math.copysign(math.sqrt(max(0.0, 1 - R[0, 0] - R[1, 1] + R[2, 2])) / 2, R[1, 0] - R[0, 1])
    return w, x, y, z


def mjcf(kind, n, model_file):
    """The same chain in MuJoCo, from the model file's bodies, hinges and inertias; inertias in
    principal axes (MuJoCo's own diagonalization stops at ~1e-7)."""
    p = {k: v["value"] for k, v in tomllib.load(open(model_file, "rb"))["parameters"].items()}
    out = ['<mujoco><compiler angle="radian" inertiafromgeom="false" balanceinertia="false" boundmass="0" boundinertia="0"/>',
           f'<option gravity="0 0 {-p["g"]!r}"><flag contact="disable"/></option><worldbody>']
    for i in range(1, n + 1):
        axis = "0 1 0" if kind == "planar" or i % 2 == 0 else "0 0 1"
        g = lambda k: p.get(f"I{k}{i}", 0.0)
        J = np.array([[g("xx"), g("xy"), g("xz")], [g("xy"), g("yy"), g("yz")], [g("xz"), g("yz"), g("zz")]])
        w, V = np.linalg.eigh(J)
        if np.linalg.det(V) < 0:
            V[:, 2] = -V[:, 2]
        q = quaternion(V)
        out.append(f'<body pos="{p[f"L{i-1}"] if i > 1 else 0.0!r} 0 0"><joint type="hinge" axis="{axis}"/>'
                   f'<inertial pos="{p[f"l{i}"]!r} 0 0" mass="{p[f"m{i}"]!r}" diaginertia="{w[0]!r} {w[1]!r} {w[2]!r}" '
                   f'quat="{q[0]!r} {q[1]!r} {q[2]!r} {q[3]!r}"/>')
    out.append("</body>" * n + "</worldbody></mujoco>")
    return "".join(out)


def mujoco_urdf(path, out):
    """The URDF for MuJoCo: visuals and collisions (meshes) removed; the compiler told to keep
    the file's inertias and links."""
    import xml.etree.ElementTree as ET
    tree = ET.parse(path)
    root = tree.getroot()
    for link in root.findall("link"):
        for tag in ("visual", "collision"):
            for e in link.findall(tag):
                link.remove(e)
    m = ET.SubElement(root, "mujoco")
    ET.SubElement(m, "compiler", inertiafromgeom="false", balanceinertia="false", boundmass="0", boundinertia="0",
                  fusestatic="false", discardvisual="true")
    tree.write(out)


def measure(derive, model, mjcf_file, work, kind):
    """One row: generate (wall, peak memory), compile the driver against the header, run it."""
    gen_s, gen_mb, stats = run_measured([derive, "generate", model, "-o", work, "--stats"])
    header = open(os.path.join(work, newest_header(work))).read()
    name = re.search(r"^namespace (\w+) \{", header, re.M).group(1)
    n = int(re.search(r"constexpr int nq = (\d+);", header).group(1))
    exe = os.path.join(work, name)
    compile_s, _, _ = run_measured(["g++", "-O2", "-std=c++17", f"-DMODEL={name}", f"-I{work}",
                                    os.path.join(HERE, "scaling_driver.cpp"), "-lmujoco", "-o", exe])
    t = json.loads(subprocess.run([exe, mjcf_file], capture_output=True, text=True, check=True).stdout)
    return dict(kind=kind, n=n, formulation=re.search(r"formulation: (\w+)", stats).group(1), generate_s=gen_s,
                generate_mb=gen_mb, compile_s=compile_s, fd_ops=ops(stats, "forward_dynamics"),
                jac_ops=ops(stats, "rhs_jacobian"), **t)


def newest_header(folder):
    return max((f for f in os.listdir(folder) if f.endswith(".hpp")), key=lambda f: os.path.getmtime(os.path.join(folder, f)))


def ops(stats, function):
    m = re.search(rf"^{function} .*\((\d+) in all\)\s*$", stats, re.M)
    return int(m.group(1)) if m else 0


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("derive")
    ap.add_argument("--sizes", default="2,3,4,6,8,12,20,30")
    ap.add_argument("--kinds", default="planar,spatial")
    ap.add_argument("--urdf", nargs="*", default=[])
    ap.add_argument("--keep")
    a = ap.parse_args()
    work = a.keep or tempfile.mkdtemp(prefix="derive-scaling-")
    os.makedirs(work, exist_ok=True)
    rows = []
    for kind in a.kinds.split(","):
        for n in map(int, a.sizes.split(",")):
            name = f"chain_{kind}_{n}"
            model = os.path.join(work, name + ".toml")
            open(model, "w").write(make_chain.chain(kind, n))
            xml = os.path.join(work, name + ".xml")
            open(xml, "w").write(mjcf(kind, n, model))
            row = measure(a.derive, model, xml, work, kind)
            rows.append(row)
            print(json.dumps(row), file=sys.stderr, flush=True)
    for urdf in a.urdf:
        out = os.path.join(work, "urdf-" + str(len(rows)))
        os.makedirs(out, exist_ok=True)
        xml = os.path.join(out, "robot.mujoco.urdf")
        mujoco_urdf(urdf, xml)
        row = measure(a.derive, urdf, xml, out, os.path.basename(urdf))
        rows.append(row)
        print(json.dumps(row), file=sys.stderr, flush=True)
    print("| chain | n | formulation | generate s | peak MB | compile s | FD ns | MuJoCo ns | FD / MuJoCo | Jacobian ns "
          "| MuJoCo FD Jacobian ns | Jacobian / MuJoCo | FD ops | Jacobian ops | max rel. diff ddq |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    for r in rows:
        print(f"| {r['kind']} | {r['n']} | {r['formulation']} | {r['generate_s']:.2f} | {r['generate_mb']:.0f} | {r['compile_s']:.1f} "
              f"| {r['fd_ns']:.0f} | {r['mujoco_ns']:.0f} | {r['fd_ns'] / r['mujoco_ns']:.2f} | {r['jacobian_ns']:.0f} "
              f"| {r['mujoco_fd_jacobian_ns']:.0f} | {r['jacobian_ns'] / r['mujoco_fd_jacobian_ns']:.3f} | {r['fd_ops']} | {r['jac_ops']} "
              f"| {r['max_rel_diff_ddq']:.1e} |")
    for kind in a.kinds.split(","):
        big = [r for r in rows if r["kind"] == kind and r["n"] >= 6 and r["fd_ops"] > 0]  # chains only
        if len(big) >= 2:
            x = np.log([r["n"] for r in big])
            for what in ("fd_ops", "jac_ops"):
                slope = np.polyfit(x, np.log([r[what] for r in big]), 1)[0]
                print(f"{kind}: {what} grows as n^{slope:.2f} (least squares over n >= 6)")
    if not a.keep:
        shutil.rmtree(work)


if __name__ == "__main__":
    main()
