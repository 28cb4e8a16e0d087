#!/usr/bin/env python3
"""Writes the tree-form model file of an n-link chain: the scaling benchmark's and tests' models.

    make_chain.py planar|spatial N [OUT.toml]

planar: parallel hinges (all about y), links along x, gravity -z.
spatial: hinge axes z, y, z, y, ...; links along x; full inertia tensors (products of inertia
nonzero), so that no entry vanishes by symmetry. Every number is a parameter with its unit and
differs from link to link.
"""
import sys


def chain(kind, n):
    out = [f'# {n}-link {kind} chain, written by bench/make_chain.py {kind} {n}.',
           f'name = "chain_{kind}_{n}"',
           f'description = "{n}-link {kind} chain of rigid links (hinges), gravity along -z."',
           'coordinates = [' + ', '.join(f'{{ name = "q{i}", unit = "rad" }}' for i in range(1, n + 1)) + ']',
           'gravity = ["0", "0", "-g"]', '', '[parameters]',
           'g = { value = 9.81, unit = "m/s^2" }']
    for i in range(1, n + 1):
        L, m = 0.3 + 0.01 * i, 1.0 + 0.1 * i
        out.append(f'L{i} = {{ value = {L:.4f}, unit = "m", description = "length of link {i}" }}')
        out.append(f'l{i} = {{ value = {L / 2 + 0.005 * i:.4f}, unit = "m", description = "centre of mass of link {i} along it" }}')
        out.append(f'm{i} = {{ value = {m:.4f}, unit = "kg" }}')
        # A slender link along x: small Ixx, Iyy = Izz about m L^2 / 12, with products of inertia.
        Iyy = m * L * L / 12
        vals = {"xx": 0.1 * Iyy + 0.0001 * i, "yy": Iyy, "zz": Iyy * 1.05}
        for k, v in vals.items():
            out.append(f'I{k}{i} = {{ value = {v:.6g}, unit = "kg*m^2" }}')
        if kind == 'spatial':
            for k, v in {'xy': 0.0002 + 1e-5 * i, 'xz': -0.0001 - 1e-5 * i, 'yz': 0.00015}.items():
                out.append(f'I{k}{i} = {{ value = {v:.6g}, unit = "kg*m^2" }}')
    out.append('')
    for i in range(1, n + 1):
        out += ['[[inputs]]', f'name = "tau{i}"', f'coordinate = "q{i}"', 'unit = "N*m"', '']
    for i in range(1, n + 1):
        axis = '["0", "1", "0"]' if kind == 'planar' or i % 2 == 0 else '["0", "0", "1"]'
        parent = 'world' if i == 1 else f'link{i - 1}'
        origin = '["0", "0", "0"]' if i == 1 else f'["L{i - 1}", "0", "0"]'
        if kind == 'spatial':
            inertia = f'[["Ixx{i}", "Ixy{i}", "Ixz{i}"], ["Ixy{i}", "Iyy{i}", "Iyz{i}"], ["Ixz{i}", "Iyz{i}", "Izz{i}"]]'
        else:
            inertia = f'[["Ixx{i}", "0", "0"], ["0", "Iyy{i}", "0"], ["0", "0", "Izz{i}"]]'
        out += ['[[bodies]]', f'name = "link{i}"', f'parent = "{parent}"',
                f'joint = {{ type = "revolute", axis = {axis}, coordinate = "q{i}" }}',
                f'origin = {{ xyz = {origin} }}', f'mass = "m{i}"', f'com = ["l{i}", "0", "0"]', f'inertia = {inertia}', '']
    return '\n'.join(out)


if __name__ == '__main__':
    text = chain(sys.argv[1], int(sys.argv[2]))
    if len(sys.argv) > 3:
        open(sys.argv[3], 'w').write(text)
    else:
        print(text)
