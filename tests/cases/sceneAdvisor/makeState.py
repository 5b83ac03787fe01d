#!/usr/bin/python3
"""Write a ccdmDEM particle state (version 1, dem::World::writeState in
src/dem/src/StateIO.cpp) with known velocity fluctuations, for the scene
advisor's test (./run, case 6). The solver's demCloud reads it with
dem::World::readState, which refuses a file without the contact-history
counts and the end marker.

usage: makeState.py FILE A B W [plug]

1600 glass spheres of d = 5 mm (2750 kg/m3) on a 40 x 40 lattice in the
x-y plane of the tutorial's 5 mm slab (z = 2.5 mm), spacing d, from the
bottom. Particle i of row j: v = ((-1)^i A, (-1)^(i+j) B, 0),
omega = (0, 0, (-1)^i W). Every row sums to zero, so the mean of each 2 d
layer is zero and the fluctuations are exactly: variance A^2 in x, B^2 in
y, none in z (2 moving directions); rms spin W. Neighbours move against
each other: they close at 2A (in x) and 2B (in y).

plug: a calm plug instead, the lattice in lasting contact (spacing
0.9999 d) moving as a whole with a smooth lateral pattern, v = (A sin t_i,
B cos t_i, 0), t_i = 2 pi (i + 1/2)/40: every row again sums to zero
(variances A^2/2 and B^2/2 exactly), but neighbours close only at
A (sin t_i - sin t_i+1) <= 2 A sin(pi/40) = 0.157 A.
"""
import math
import struct
import sys

path, A, B, W = sys.argv[1], float(sys.argv[2]), float(sys.argv[3]), float(sys.argv[4])
plug = len(sys.argv) > 5 and sys.argv[5] == "plug"
d, rho = 5e-3, 2750.0
n = 1600
s = 0.9999*d if plug else d
x, v, om = [], [], []
for j in range(40):
    for i in range(40):
        x += [d/2 + i*s, d/2 + j*s, d/2]
        if plug:
            t = 2*math.pi*(i + 0.5)/40
            v += [A*math.sin(t), B*math.cos(t), 0.0]
        else:
            v += [(-1)**i*A, (-1)**(i + j)*B, 0.0]
        om += [0.0, 0.0, (-1)**i*W]
zero3 = [0.0]*(3*n)
r = d/2
m = rho*math.pi/6*d**3
with open(path, "wb") as f:
    f.write(b"ccdmDEM\n")
    f.write(struct.pack("<II", 1, 0x01020304))
    # particles, materials (glass, wall), walls (the domain box's 6 planes)
    f.write(struct.pack("<qqq", n, 2, 6))
    f.write(struct.pack("<dqqq", 0.0, 0, 0, n))   # time, steps, flags, next id
    for arr in (x, v, om, zero3, zero3, x):       # x, v, omega, force, torque, x0
        f.write(struct.pack("<%dd" % (3*n), *arr))
    for val in (r, m, 0.4*m*r*r, 0.0):            # radius, mass, inertia, extraMass
        f.write(struct.pack("<%dd" % n, *([val]*n)))
    f.write(struct.pack("<%di" % n, *([0]*n)))    # material: glass
    f.write(struct.pack("<%dq" % n, *range(n)))   # id
    f.write(struct.pack("<qq", 0, 0))             # contact histories: none (pairs, walls)
    f.write(b"ccdmDEM\n")                         # end marker
