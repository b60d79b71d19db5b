# Peer timing for bench/tessellation_bench.cpp (issue 4): Yade's TesselationWrapper on the same HCP packing
# as BM_Bagi / BM_Satake (the generator hcp(ni, nr, nk) below is the benchmark's, line for line).
# Not a test (not in ctest). Run with Yade's own interpreter, one thread:
#   N=100000 yade -n -x -j1 bench/yade_peer.py
# TesselationWrapper tessellates an open (non-periodic) packing; the spheres are the benchmark's box
# without its periodic images, so Yade does slightly less work than grainproof (no images).
# Timed: triangulate (CGAL regular triangulation), computeVolumes (power-cell volumes), setState(0),
# an affine displacement, setState(1), computeDeformations (Catalano's Delaunay-based strain per sphere).
import math
import os
import time


def hcp(ni, nr, nk):
    l, s3, s23 = 2 * 1.07e-3 - 1e-6, math.sqrt(3.0), math.sqrt(2.0 / 3.0)
    pos = []
    for k in range(2 * nk):
        for j in range(2 * nr):
            for i in range(ni):
                s = k % 2
                pos.append((l * (i + 0.5 * (j % 2) + 0.5 * s), l * (j * s3 / 2 + s * s3 / 6), l * k * s23))
    return pos


def hcp_of_size(n):
    if n <= 10000:
        return hcp(22, 11, 10)
    if n <= 100000:
        return hcp(46, 23, 23)
    return hcp(100, 50, 50)


n = int(os.environ.get("N", "10000"))
pos = hcp_of_size(n)
t0 = time.perf_counter()
O.bodies.append([utils.sphere(p, 1.07e-3) for p in pos])
t_build = time.perf_counter() - t0

E = ((1e-5, 2e-6, 0), (0, 0, -3e-6), (4e-6, 0, 0))  # the benchmark's gradient()
clock = lambda: (time.process_time(), time.perf_counter())
c0, w0 = clock()
TW = TesselationWrapper()
TW.triangulate()
TW.computeVolumes()
TW.setState(0)
c1, w1 = clock()
for b in O.bodies:  # not timed: Python loop
    x = b.state.pos
    b.state.pos = x + Vector3(*[sum(E[a][k] * x[k] for k in range(3)) for a in range(3)])
c2, w2 = clock()
TW.setState(1)
TW.computeDeformations()
c3, w3 = clock()
cpu, wall = (c1 - c0) + (c3 - c2), (w1 - w0) + (w3 - w2)
print("yade_peer N=%d build_s=%.3f tw_cpu_s=%.3f tw_wall_s=%.3f (tessellate+volumes %.3f, strain %.3f) spheres_per_s=%.4g"
      % (len(pos), t_build, cpu, wall, w1 - w0, w3 - w2, len(pos) / wall))
