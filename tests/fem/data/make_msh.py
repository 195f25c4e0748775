#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
# Writes the small Gmsh MSH 4.1 files used by test_gmsh.cpp, in Gmsh's own node order
# (Gmsh reference manual, "Node ordering"): 20-node hexahedron edges 0-1, 0-3, 0-4, 1-2, 1-5,
# 2-3, 2-6, 3-7, 4-5, 4-7, 5-6, 6-7; 10-node tetrahedron edges 0-1, 1-2, 2-0, 3-0, 3-2, 3-1;
# 8-node quadrangle and 6-node triangle: corners, then edges in order around the face.
import itertools

HEX_EDGES = [(0, 1), (0, 3), (0, 4), (1, 2), (1, 5), (2, 3), (2, 6), (3, 7), (4, 5), (4, 7), (5, 6), (6, 7)]
TET_EDGES = [(0, 1), (1, 2), (2, 0), (3, 0), (3, 2), (3, 1)]


class Msh:
    def __init__(self):
        self.nodes = {}  # coordinate tuple -> tag
        self.blocks = []  # (dim, entity, type, [node tag lists])

    def node(self, p):
        p = tuple(round(c, 12) for c in p)
        if p not in self.nodes:
            self.nodes[p] = len(self.nodes) + 1
        return self.nodes[p]

    def mid(self, a, b):
        return self.node(tuple((x + y) / 2 for x, y in zip(a, b)))

    def write(self, path, names, entities):
        with open(path, "w") as f:
            f.write("$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$PhysicalNames\n%d\n" % len(names))
            for dim, tag, name in names:
                f.write('%d %d "%s"\n' % (dim, tag, name))
            f.write("$EndPhysicalNames\n$Entities\n0 0 %d %d\n" % (
                sum(1 for e in entities if e[0] == 2), sum(1 for e in entities if e[0] == 3)))
            for dim, tag, phys in entities:
                f.write("%d 0 0 0 1 1 1 1 %d 0\n" % (tag, phys))
            f.write("$EndEntities\n$Nodes\n1 %d 1 %d\n3 1 0 %d\n" % ((len(self.nodes),) * 3))
            for p, t in sorted(self.nodes.items(), key=lambda kv: kv[1]):
                f.write("%d\n" % t)
            for p, t in sorted(self.nodes.items(), key=lambda kv: kv[1]):
                f.write("%.12g %.12g %.12g\n" % p)
            total = sum(len(b[3]) for b in self.blocks)
            f.write("$EndNodes\n$Elements\n%d %d 1 %d\n" % (len(self.blocks), total, total))
            tag = 1
            for dim, entity, etype, elems in self.blocks:
                f.write("%d %d %d %d\n" % (dim, entity, etype, len(elems)))
                for e in elems:
                    f.write("%d %s\n" % (tag, " ".join(map(str, e))))
                    tag += 1
            f.write("$EndElements\n")


def bar_hex20(path):
    # 0.1 x 0.02 x 0.02 m bar, two 20-node hexahedra along x.
    m = Msh()
    hexes, fixed, loaded = [], [], []
    for i in range(2):
        x0, x1 = 0.05 * i, 0.05 * (i + 1)
        c = [(x0, 0, 0), (x1, 0, 0), (x1, 0.02, 0), (x0, 0.02, 0),
             (x0, 0, 0.02), (x1, 0, 0.02), (x1, 0.02, 0.02), (x0, 0.02, 0.02)]
        hexes.append([m.node(p) for p in c] + [m.mid(c[a], c[b]) for a, b in HEX_EDGES])
        def quad8(q):
            return [m.node(c[k]) for k in q] + [m.mid(c[q[k]], c[q[(k + 1) % 4]]) for k in range(4)]
        if i == 0:
            fixed.append(quad8([0, 3, 7, 4]))
        if i == 1:
            loaded.append(quad8([1, 2, 6, 5]))
    m.blocks = [(3, 1, 17, hexes), (2, 1, 16, fixed), (2, 2, 16, loaded)]
    m.write(path, [(2, 1, "fixed"), (2, 2, "loaded"), (3, 3, "body")],
            [(2, 1, 1), (2, 2, 2), (3, 1, 3)])


def det(a, b, c, d):
    u = [b[k] - a[k] for k in range(3)]
    v = [c[k] - a[k] for k in range(3)]
    w = [d[k] - a[k] for k in range(3)]
    return (u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0])
            + u[2] * (v[0] * w[1] - v[1] * w[0]))


def cube_tet10(path):
    # 0.1 m cube split into five 10-node tetrahedra; physical surfaces bottom (z = 0), top.
    s = 0.1
    v = [(x * s, y * s, z * s) for z in (0, 1) for y in (0, 1) for x in (0, 1)]
    tets = [(0, 1, 2, 4), (1, 3, 2, 7), (1, 4, 5, 7), (2, 4, 7, 6), (1, 2, 4, 7)]
    m = Msh()
    elems, bottom, top = [], [], []
    for t in tets:
        t = list(t)
        if det(*(v[k] for k in t)) < 0:
            t[1], t[2] = t[2], t[1]
        c = [v[k] for k in t]
        elems.append([m.node(p) for p in c] + [m.mid(c[a], c[b]) for a, b in TET_EDGES])
        for tri in itertools.combinations(range(4), 3):
            zs = [c[k][2] for k in tri]
            if all(z == 0 for z in zs) or all(z == s for z in zs):
                tri6 = [m.node(c[k]) for k in tri] + [m.mid(c[tri[k]], c[tri[(k + 1) % 3]]) for k in range(3)]
                (bottom if zs[0] == 0 else top).append(tri6)
    m.blocks = [(3, 1, 11, elems), (2, 1, 9, bottom), (2, 2, 9, top)]
    m.write(path, [(2, 1, "bottom"), (2, 2, "top"), (3, 3, "body")],
            [(2, 1, 1), (2, 2, 2), (3, 1, 3)])


if __name__ == "__main__":
    bar_hex20("bar_hex20.msh")
    cube_tet10("cube_tet10.msh")
