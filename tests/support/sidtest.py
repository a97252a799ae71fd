"""Shared pieces of the scripted tests: the environment for Open MPI as root, the paper's base-material run
config and piston-impact selection in sid's TOML, a full-precision dump reader and the force comparison used
against LIGGGHTS."""
import os
import subprocess
import sys

import numpy as np

ENV = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")


def base_config(bed, steps, domain="", run="", interaction=""):
    """The paper's base material (the authors' decks: e = 0.55), walls xlo xhi zlo, lunar g, dt 1e-6, skin R/2.
    `interaction` adds [interaction] keys (e.g. 'history = "liggghts"\n')."""
    return f"""[domain]
{domain}walls = ["xlo", "xhi", "zlo"]
gravity = 1.625
[[species]]
name = "base"
[interaction]
restitution = 0.55
{interaction}[run]
initial = "{bed}"
timestep = 1e-6
steps = {steps}
skin = 0.000625
{run}"""


def gas_config(size=(0.03, 0.03, 0.03), count=60, seed=7, fill_height=0.015, run="", generate=None,
               species='[[species]]\nname = "base"\n'):
    """A box of base grains with walls xlo xhi zlo, periodic in y, e = 0.8: `count` grains placed at random
    (non-overlapping) below `fill_height`, or the [generate] keys in `generate` (pattern line included)."""
    L, W, H = size
    gen = generate if generate is not None else f'pattern = "random"\ncount = {count}\nseed = {seed}\n'
    return (f'[domain]\nlength = {L}\nwidth = {W}\nheight = {H}\nwalls = ["xlo", "xhi", "zlo"]\n{species}'
            f'[interaction]\nrestitution = 0.8\n[generate]\n{gen}region = [0.0, {L}, 0.0, {W}, 0.0, {fill_height}]\n'
            f'[run]\n{run}')


def impact_sets(velocity):
    """The authors' in.shock selection: floor raft (centre z < 2 mm) frozen, piston strip x < 2R launched."""
    return f"""[[set]]
region = [-1, 1, -1, 1, -1, 0.002]
frozen = true
[[set]]
region = [-1, 0.0025, -1, 1, -1, 1]
velocity = [{velocity[0]}, {velocity[1]}, {velocity[2]}]
"""


def read_dump(path):
    """First frame of a LIGGGHTS-style text dump as an array sorted by id (columns as in the file)."""
    lines = open(path).read().split("\n")
    i = [k for k, l in enumerate(lines) if l.startswith("ITEM: ATOMS")][0]
    a = np.array([[float(x) for x in l.split()] for l in lines[i + 1:] if l.strip()])
    return a[np.argsort(a[:, 0])]


def max_relative_force_difference(a, b):
    """Largest per-particle |F_a - F_b| / |F_a| (columns fx fy fz = 8..10); frozen particles dump F = 0, so
    the scale has a floor of 1e-3 of the largest force."""
    F, G = a[:, 8:11], b[:, 8:11]
    scale = np.maximum(np.linalg.norm(F, axis=1), 1e-3 * np.abs(F).max())
    return (np.linalg.norm(F - G, axis=1) / scale).max()


LIGGGHTS_MODEL = "model hertz tangential history cohesion sjkr rolling_friction epsd"


def liggghts_channel_preamble(data_file, skin):
    """The start of a LIGGGHTS 3.8.0 deck for a channel bed as sid runs it: SI units, granular atoms, fixed x,
    periodic y, open top (fm), newton off, the bed read from `data_file`, bin neighbor lists with `skin`."""
    return f"""units si
atom_style granular
atom_modify map array
boundary f p fm
newton off
communicate single vel yes
soft_particles yes
read_data {data_file}
neighbor {skin!r} bin
neigh_modify delay 0
"""


class Checks:
    """Named pass / fail lines of a scripted test: `check(name, good, detail)`, then `check.finish()` prints PASS
    or FAIL and exits 0 or 1."""

    def __init__(self):
        self.ok = True

    def __call__(self, name, good, detail=""):
        print(f"{'ok' if good else 'FAIL'}: {name} {detail}", flush=True)
        self.ok &= bool(good)

    def finish(self):
        print("PASS" if self.ok else "FAIL")
        sys.exit(0 if self.ok else 1)


def sid_runner(binary):
    """`sid(*args, ranks=1, check_rc=True)`: runs the binary (under mpirun with ranks > 1) with ENV; a failing
    command ends the test with its output, unless check_rc is off."""

    def sid(*args, ranks=1, check_rc=True):
        cmd = ([binary] if ranks == 1 else ["mpirun", "--oversubscribe", "-np", str(ranks), binary]) + list(args)
        p = subprocess.run(cmd, env=ENV, capture_output=True, text=True)
        if check_rc and p.returncode != 0:
            sys.exit(f"FAIL: {' '.join(cmd)} -> {p.returncode}\n{p.stdout[-2000:]}\n{p.stderr[-2000:]}")
        return p

    return sid
