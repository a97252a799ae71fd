"""The lunar cold spot (LCS) reference curve of the paper's dilation figures: the percent bulk density change
between cold-spot and background regolith against depth, each an H-parameter profile
rho(z) = rho_d - (rho_d - rho_s) exp(-z / H) (the Diviner regolith model of Bandfield et al. 2014 and Hayne et
al. 2017: rho_s = 1100 kg/m^3 at the surface, rho_d = 1800 kg/m^3 at depth). The paper does not print its H
values; H = 0.06 m (background) and 0.11 m (cold spot) reproduce what its Fig. 1 text says (a peak change of
about -10 % near 5 cm and about -5 % averaged over the 40 cm LCS depth: here -9.6 % at 6.7 cm, -5.0 %). The
paper plots it against z / R with R = 250 um (an average lunar surface grain)."""
import numpy as np

RHO_S, RHO_D = 1100.0, 1800.0  # kg/m^3
H_BACKGROUND, H_COLD_SPOT = 0.06, 0.11  # m
LUNAR_GRAIN_RADIUS = 250e-6  # m
LCS_DEPTH = 0.40  # m


def density(z, h):
    return RHO_D - (RHO_D - RHO_S) * np.exp(-np.asarray(z) / h)


def percent_change(z):
    """%drho of the cold spot against the background at depth z (m): negative = dilated."""
    return 100.0 * (density(z, H_COLD_SPOT) - density(z, H_BACKGROUND)) / density(z, H_BACKGROUND)


def curve_over_R(max_over_R, n=200):
    """(z / R, %drho) with z = (z / R) x 250 um, over 0 .. max_over_R (and at most the 40 cm LCS depth)."""
    zr = np.linspace(0.0, min(max_over_R, LCS_DEPTH / LUNAR_GRAIN_RADIUS), n)
    return zr, percent_change(zr * LUNAR_GRAIN_RADIUS)
