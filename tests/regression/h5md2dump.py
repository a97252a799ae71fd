#!/usr/bin/python3
"""tools/h5md2dump against sid's own dump writer, at 1 and 2 ranks: the converted last snapshot equals the
run's final.dump byte for byte (header, every column, %.17g), multi-file output is in step order, --each
writes beside the inputs, `sid run` takes the converted dump as [run] initial and keeps every column, and
bad input (not HDF5, truncated, not H5MD, marked incomplete, *.tmp, no position) exits 2 naming the file and
writes nothing.
usage: h5md2dump.py SID TOOL BED WORKDIR"""
import os
import shutil
import subprocess
import sys

import h5py
import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
from sidtest import ENV  # noqa: E402

SID, TOOL, BED, WORK = sys.argv[1], os.path.abspath(sys.argv[2]), os.path.abspath(sys.argv[3]), sys.argv[4]
os.makedirs(WORK, exist_ok=True)
failures = []
COLUMNS = "id type x y z vx vy vz fx fy fz omegax omegay omegaz radius".split()


def check(cond, what):
    print(("ok   " if cond else "FAIL ") + what)
    if not cond:
        failures.append(what)


def note(r):
    return f" ({r.stderr.strip()[-300:]})" if r.stderr.strip() else ""


def tool(*args):
    return subprocess.run(["/usr/bin/python3", TOOL, *args], capture_output=True, text=True)


def frames(path):
    """Every frame of a text dump: (header lines up to ITEM: ATOMS, {column: array})."""
    lines = open(path).read().split("\n")
    out, i = [], 0
    while i < len(lines) and lines[i].startswith("ITEM: TIMESTEP"):
        n = int(lines[i + 3])
        head = lines[i:i + 9]
        cols = head[8].split()[2:]
        rows = np.array([[float(v) for v in l.split()] for l in lines[i + 9:i + 9 + n]])
        out.append((head, {c: rows[:, k] for k, c in enumerate(cols)}))
        i += 9 + n
    return out


# A two-species bed: the shared 526-grain bed with every even id made type 2 (denser), so type = species + 1
# is exercised; the run sets a piston strip in motion so velocities, forces and spins are all non-trivial.
bed = os.path.join(WORK, "bed2.data")
with open(BED) as f, open(bed, "w") as g:
    section = None
    for line in f:
        s = line.split()
        if line.strip().endswith("atom types"):
            line = "2 atom types\n"
        elif s and s[0] in ("Atoms", "Velocities"):
            section = s[0]
        elif section == "Atoms" and len(s) >= 7 and int(s[0]) % 2 == 0:
            s[1], s[3] = "2", "3000"
            line = " ".join(s) + "\n"
        g.write(line)
species = """[[species]]
name = "base"
[[species]]
name = "dense"
density = 3000
"""
cfg = os.path.join(WORK, "snap.toml")
with open(cfg, "w") as f:
    f.write(species + f"""[run]
initial = "{bed}"
steps = 200
snapshot_every = 100
[[set]]
region = [-1, 0.0025, -1, 1, -1, 1]
velocity = [1.0, 0, 0]
""")

for np_ in (1, 2):
    out = os.path.join(WORK, f"np{np_}")
    shutil.rmtree(out, ignore_errors=True)
    subprocess.run(["mpirun", "-np", str(np_), "--oversubscribe", SID, "run", cfg, "-o", out, "-q", "--overwrite"], env=ENV,
                   check=True)
    snaps = os.path.join(out, "snapshots")
    s100, s200 = os.path.join(snaps, "step_000000100.h5"), os.path.join(snaps, "step_000000200.h5")
    final = os.path.join(out, "final.dump")
    last = os.path.join(out, "last.dump")
    r = tool(s200, "-o", last)
    check(r.returncode == 0 and os.path.exists(last), f"np={np_}: converts the last snapshot" + note(r))
    (head, col), = frames(last)
    (fhead, fcol), = frames(final)
    check(head == fhead, f"np={np_}: header (TIMESTEP, NUMBER OF ATOMS, BOX BOUNDS, ATOMS line) equals final.dump")
    check(head[1] == "200" and head[3] == "526", f"np={np_}: step 200, 526 atoms")
    check(head[4] == "ITEM: BOX BOUNDS ff pp ff", f"np={np_}: boundary flags ff pp ff (periodic y)")
    check(head[8].split()[2:] == COLUMNS, f"np={np_}: columns {' '.join(COLUMNS)}")
    check(list(col["id"]) == sorted(col["id"]), f"np={np_}: rows sorted by id")
    with h5py.File(s200, "r") as h:
        ids = h["particles/all/id"][()]
        check(np_ == 1 or list(ids) != sorted(ids), f"np={np_}: snapshot rows are in rank order (sorting matters)")
        spc = dict(zip(ids.tolist(), h["particles/all/species"][()].tolist()))
    check(all(int(t) == spc[int(i)] + 1 for i, t in zip(col["id"], col["type"])) and set(col["type"]) == {1, 2},
          f"np={np_}: type = species + 1, both species present")
    for c in COLUMNS:
        check(np.array_equal(col[c], fcol[c]), f"np={np_}: column {c} equals final.dump bit for bit")
    check(open(last).read() == open(final).read(), f"np={np_}: the whole file equals final.dump byte for byte")
    # Several inputs: one frame each, in step order whatever the command-line order.
    traj = os.path.join(out, "traj.dump")
    r = tool(s200, s100, "-o", traj)
    fr = frames(traj) if r.returncode == 0 else []
    check([f[0][1] for f in fr] == ["100", "200"], f"np={np_}: two inputs give frames at steps 100, 200")
    check(open(traj).read().endswith(open(final).read()), f"np={np_}: the last frame is final.dump")
    # --each: one dump beside every input.
    r = tool(s100, s200, "--each")
    check(r.returncode == 0 and open(s200[:-3] + ".dump").read() == open(final).read()
          and frames(s100[:-3] + ".dump")[0][0][1] == "100", f"np={np_}: --each writes SNAP.dump beside SNAP.h5")
    # The converted dump as [run] initial: zero steps keep every state column (forces are recomputed with
    # empty contact history, as for read_data, so they are not compared).
    rcfg = os.path.join(out, "again.toml")
    with open(rcfg, "w") as f:
        f.write(species + f'[run]\ninitial = "{last}"\nsteps = 0\n')
    again = os.path.join(out, "again")
    r = subprocess.run(["mpirun", "-np", str(np_), "--oversubscribe", SID, "run", rcfg, "-o", again, "-q", "--overwrite"],
                       env=ENV, capture_output=True, text=True)
    check(r.returncode == 0, f"np={np_}: sid run takes the converted dump as [run] initial" + note(r))
    if r.returncode == 0:
        (ahead, acol), = frames(os.path.join(again, "final.dump"))
        check(ahead[4:8] == head[4:8], f"np={np_}: the box comes back bit for bit")
        same = [c for c in COLUMNS if c[0] != "f"]
        check(all(np.array_equal(acol[c], col[c]) for c in same), f"np={np_}: {' '.join(same)} come back bit for bit")

# Bad input: exit 2, a message naming the file, no output written.
bad = os.path.join(WORK, "bad")
shutil.rmtree(bad, ignore_errors=True)
os.makedirs(bad)
good = os.path.join(WORK, "np1", "snapshots", "step_000000200.h5")
cases = {}
p = os.path.join(bad, "text.h5")
open(p, "w").write("ITEM: TIMESTEP\n0\n")
cases["a text file"] = p
p = os.path.join(bad, "truncated.h5")
data = open(good, "rb").read()
open(p, "wb").write(data[:len(data) // 2])
cases["a truncated snapshot"] = p
p = os.path.join(bad, "signature.h5")
open(p, "wb").write(b"\0" * 8 + data[8:])
cases["a snapshot with a damaged superblock"] = p
p = os.path.join(bad, "plain.h5")
with h5py.File(p, "w") as h:
    h["particles/all/position/value"] = np.zeros((1, 2, 3))
cases["HDF5 without /h5md"] = p
p = os.path.join(bad, "incomplete.h5")
shutil.copy(good, p)
with h5py.File(p, "a") as h:
    h.attrs["complete"] = np.int32(0)
cases["H5MD marked complete = 0"] = p
p = os.path.join(bad, "step_000000200.h5.tmp")
shutil.copy(good, p)
cases["an unfinished *.tmp snapshot"] = p
p = os.path.join(bad, "noposition.h5")
shutil.copy(good, p)
with h5py.File(p, "a") as h:
    del h["particles/all/position"]
cases["H5MD without position"] = p
p = os.path.join(bad, "short.h5")
shutil.copy(good, p)
with h5py.File(p, "a") as h:
    del h["particles/all/radius"]
    h["particles/all/radius"] = np.ones(3)
cases["a radius of the wrong length"] = p
for what, path in cases.items():
    dump = os.path.join(bad, "out.dump")
    r = tool(path, "-o", dump)
    check(r.returncode == 2 and path in r.stderr and not os.path.exists(dump) and not os.path.exists(dump + ".tmp"),
          f"{what}: exit 2 naming the file, nothing written" + note(r))
dump = os.path.join(bad, "out.dump")
r = tool(good, cases["a truncated snapshot"], "-o", dump)
check(r.returncode == 2 and not os.path.exists(dump), "one bad input among good ones: exit 2, nothing written")
ok = os.path.join(bad, "ok.h5")
shutil.copy(good, ok)
with h5py.File(ok, "a") as h:
    h.attrs["complete"] = np.int32(1)
r = tool(ok, "-o", dump)
check(r.returncode == 0 and open(dump).read() == open(os.path.join(WORK, "np1", "final.dump")).read(),
      "H5MD marked complete = 1 converts")
print("FAILED: " + "; ".join(failures) if failures else "all passed")
sys.exit(1 if failures else 0)
