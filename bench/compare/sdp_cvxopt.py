#!/usr/bin/env python3
"""cvxopt's side of bench/compare: solves the SDP that foid_compare_probe exported.

foid's program is the primal  min <C, X>  s.t.  <A_i, X> = b_i,  X >= 0  (blocks; LP blocks are
vectors >= 0). cvxopt.solvers.sdp solves  min c'x  s.t.  G_l x + s_l = h_l,  mat(G_s x) + S = h_s,
s_l >= 0, S >= 0, i.e. foid's dual  max b'y  s.t.  C - sum_i y_i A_i >= 0  with  x = y, c = -b,
G = A, h = C. cvxopt's optimum  -c'x* = b'y*  is then foid's optimum <C, X*> (no duality gap),
and cvxopt's multiplier z of the cone constraint is foid's X*.

Usage: sdp_cvxopt.py SDP.json   -> prints one JSON line {optimum, status, iterations, cpu_s, wall_s}
Times are per solve (building cvxopt's matrices from the file excluded), the mean over repeats
until 0.3 s of CPU (time.process_time, all threads) have passed.
"""
import json
import sys
import time

from cvxopt import matrix, solvers, spmatrix

solvers.options["show_progress"] = False
# Tight enough for 1e-6 relative agreement with foid (its backends stop at a 1e-9 relative gap).
solvers.options["abstol"] = 1e-10
solvers.options["reltol"] = 1e-9
solvers.options["feastol"] = 1e-9
solvers.options["maxiters"] = 200


def load(path):
    with open(path) as stream:
        sdp = json.load(stream)
    sizes, diagonal = sdp["block_sizes"], sdp["diagonal_blocks"]
    constraints, rhs = sdp["constraints"], sdp["rhs"]
    count = len(rhs)
    # Rows of G per block: LP blocks stacked into G_l, each SDP block vec'ed column-major.
    lp_offset, lp_rows = {}, 0
    for block, size in enumerate(sizes):
        if diagonal[block]:
            lp_offset[block] = lp_rows
            lp_rows += size

    def cone_entries(entries):
        """{block: {(i, j): value}} with both triangles of each off-diagonal entry."""
        out = {}
        for block, row, column, value in entries:
            cells = out.setdefault(block, {})
            cells[(row, column)] = cells.get((row, column), 0.0) + value
            if row != column:
                cells[(column, row)] = cells.get((column, row), 0.0) + value
        return out

    gl_v, gl_i, gl_j = [], [], []
    gs = {b: ([], [], []) for b, size in enumerate(sizes) if not diagonal[b]}
    for index, entries in enumerate(constraints):
        for block, cells in cone_entries(entries).items():
            for (row, column), value in cells.items():
                if diagonal[block]:
                    gl_v.append(value); gl_i.append(lp_offset[block] + row); gl_j.append(index)
                else:
                    v, i, j = gs[block]
                    v.append(value); i.append(column * sizes[block] + row); j.append(index)
    hl = [0.0] * lp_rows
    hs = {b: matrix(0.0, (sizes[b], sizes[b])) for b in gs}
    for block, cells in cone_entries(sdp["objective"]).items():
        for (row, column), value in cells.items():
            if diagonal[block]:
                hl[lp_offset[block] + row] += value
            else:
                hs[block][row, column] += value
    c = matrix([-value for value in rhs])
    Gl = spmatrix(gl_v, gl_i, gl_j, (lp_rows, count)) if lp_rows else None
    Gs = [spmatrix(*gs[b], (sizes[b] ** 2, count)) for b in sorted(gs)]
    hs_list = [hs[b] for b in sorted(gs)]
    return c, Gl, (matrix(hl) if lp_rows else None), Gs, hs_list


def main():
    c, Gl, hl, Gs, hs = load(sys.argv[1])
    kwargs = {"Gs": Gs, "hs": hs}
    if Gl is not None:
        kwargs.update(Gl=Gl, hl=hl)
    cpu0, wall0, repeats = time.process_time(), time.perf_counter(), 0
    while True:
        solution = solvers.sdp(c, **kwargs)
        repeats += 1
        if time.process_time() - cpu0 >= 0.3:
            break
    cpu, wall = time.process_time() - cpu0, time.perf_counter() - wall0
    print(json.dumps({"optimum": -solution["primal objective"], "status": solution["status"],
                      "iterations": solution["iterations"], "cpu_s": cpu / repeats,
                      "wall_s": wall / repeats, "repeats": repeats}))


if __name__ == "__main__":
    main()
