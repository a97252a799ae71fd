#!/bin/sh
# Reruns in.roll_onset with Debian's liggghts 3.8.0: the sphere starts at its static overlap under m g,
# z0 = R - delta, spinning at w0 = v0 / (R - delta/2) (the contact-point lever). Writes out.txt, log.lammps.
set -e
cd "$(dirname "$0")"
eval "$(python3 -c '
import math
R, rho, E, nu, g, v0 = 1.25e-3, 2500.0, 5e6, 0.2, 1.625, 0.05
m = 4 / 3 * math.pi * R**3 * rho
kw = 4 / 3 * E / (2 * (1 - nu**2)) * math.sqrt(R)
d = (m * g / kw) ** (2 / 3)
print("z0=%r w0=%r" % (R - d, v0 / (R - d / 2)))')"
liggghts -in in.roll_onset -var z0 "$z0" -var w0 "$w0" -log log.lammps -screen none
