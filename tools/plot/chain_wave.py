#!/usr/bin/python3
"""Plots the solitary wave of the chain demo from sid's trajectory.dump and checks it against theory:
peak contact force vs Pal et al. (2014) F_p = 0.719 (m^3 E*^2 R* v0^6)^(1/5) and wave speed vs Nesterenko's
long-wave soliton V_s = 0.6802 (4 E^2 F_m / (a^2 rho^3 (1-nu^2)^2))^(1/6).
usage: chain_wave.py RUN_DIR OUT.png [v0]"""
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

run, png = sys.argv[1], sys.argv[2]
v0 = float(sys.argv[3]) if len(sys.argv) > 3 else 1.0
E, nu, rho, R = 5e6, 0.2, 2500.0, 1.25e-3
dt = 1e-8

steps, frames = [], []
with open(f"{run}/trajectory.dump") as f:
    while True:
        line = f.readline()
        if not line:
            break
        if line.startswith("ITEM: TIMESTEP"):
            steps.append(int(f.readline()))
        elif line.startswith("ITEM: NUMBER OF ATOMS"):
            n = int(f.readline())
        elif line.startswith("ITEM: ATOMS"):
            rows = [list(map(float, f.readline().split())) for _ in range(n)]
            frames.append(np.array(rows))
t = np.array(steps) * dt
x = np.array([fr[np.argsort(fr[:, 0]), 2] for fr in frames])  # (frames, particles)
vx = np.array([fr[np.argsort(fr[:, 0]), 5] for fr in frames])
E_eff = E / (2 * (1 - nu**2))
k = 4.0 / 3.0 * E_eff * np.sqrt(R / 2)
delta = np.clip(2 * R - np.diff(x, axis=1), 0, None)
F = k * delta**1.5  # contact force between k and k+1
m = 4.0 / 3.0 * np.pi * R**3 * rho
F_p = 0.719 * (m**3 * E_eff**2 * (R / 2) * v0**6) ** 0.2
peaks = F.max(axis=0)
t_peak = t[F.argmax(axis=0)]
steady = slice(9, 20)  # contacts 10..20, past the launch transient
a = 2 * R
Vs_fit = np.polyfit(t_peak[steady], np.arange(F.shape[1])[steady] * a, 1)[0]
F_m = peaks[steady].mean()
Vs_theory = 0.6802 * (4 * E**2 * F_m / (a**2 * rho**3 * (1 - nu**2) ** 2)) ** (1 / 6)

fig, ax = plt.subplots(1, 2, figsize=(11, 4.2))
im = ax[0].imshow(F.T / F_p, aspect="auto", origin="lower", extent=[t[0] * 1e3, t[-1] * 1e3, 0.5, F.shape[1] + 0.5],
                  cmap="magma")
ax[0].set_xlabel("time (ms)")
ax[0].set_ylabel("contact number")
ax[0].set_title("contact force / F_p (Pal et al. 2014)")
fig.colorbar(im, ax=ax[0])
ax[1].plot(np.arange(1, F.shape[1] + 1), peaks / F_p, "o-", label="sid peak force / F_p")
ax[1].axhline(1.0, color="k", lw=0.8, ls="--", label="F_p (1-D theory)")
ax[1].set_xlabel("contact number")
ax[1].set_ylabel("peak force / F_p")
ax[1].set_title(f"wave speed {Vs_fit:.2f} m/s (Nesterenko {Vs_theory:.2f} m/s)")
ax[1].legend()
fig.tight_layout()
fig.savefig(png, dpi=120)
print(f"steady peak force F_m/F_p = {F_m / F_p:.4f} (LIGGGHTS 0.9982), max particle speed v_m/v0 = "
      f"{vx[:, 9:25].max() / v0:.3f} (particles 10-25, past the launch transient; LIGGGHTS 0.682)")
print(f"wave speed {Vs_fit:.3f} m/s; Nesterenko long-wave {Vs_theory:.3f} m/s; LIGGGHTS 14.953 m/s")
print(f"plot: {png}")
