#!/usr/bin/env python3
"""Measurement error curves from the Cramer-Rao bounds (CRB).

The seed's CalculateVariance uses "empirical curves from Monte Carlo tests" to
set the error variance of each measurement. Until a calibration campaign
exists, semta uses the CRB of each coordinate instead. This script writes them
as a dimensionless table (standard deviation in units of the resolution of the
coordinate, versus SNR in dB) so that one file serves every radar; the
radar-dependent factors are applied in C++ (host/sim/variance_model.cpp).

Bounds (complex baseband, white noise, one target, SNR = peak power of the
power-cube cell over the mean noise power of that cube, i.e. the integrated
SNR after pulse compression, coherent integration over the CPI and
beamforming; only the in-phase part of the noise moves the peak, hence the
8 pi^2 rather than 4 pi^2):

  delay    var(tau) = 1 / (8 pi^2 B_rms^2 SNR)          B_rms: rms bandwidth (Hz)
  Doppler  var(f_D) = 1 / (8 pi^2 T_rms^2 SNR)          T_rms: rms duration of the pulse train (s)
  angle    var(u)   = 6 / (SNR k^2 d^2 (N^2 - 1))       u = sin(angle), k = 2 pi / lambda, ULA of N elements at d
(Skolnik, Introduction to Radar Systems, 3rd ed., sec. 6.3, with SNR = E/N0 of
the complex envelope; Richards, Fundamentals of Radar Signal Processing, 2nd
ed., ch. 7; Rife & Boorstyn, IEEE Trans. Inf. Theory 20(5), 1974, for the
discrete-time tone; Van Trees, Optimum Array Processing, 2002, sec. 8.4, for
the array.)

Flat spectrum of width B (LFM): B_rms^2 = B^2 / 12; with the range resolution
dR = c / (2 B):
  std(R) / dR = sqrt(12 / (8 pi^2 SNR)).
Uniform train of N pulses at PRI T: T_rms^2 = T^2 (N^2 - 1) / 12; with the
Doppler resolution 1 / (N T):
  std(f_D) / (1 / (N T)) = sqrt(12 / (8 pi^2 SNR)) * sqrt(N^2 / (N^2 - 1)).
ULA, sine-space resolution lambda / (N d):
  std(u) / (lambda / (N d)) = sqrt(12 / (8 pi^2 SNR)) * sqrt(N^2 / (N^2 - 1)).
The table holds the N -> infinity form of all three; the C++ model multiplies
the Doppler and angle variances by N^2 / (N^2 - 1) for the radar's n_p and
n_ant. The three columns are equal for these bounds; they are kept apart
because calibrated curves will differ.

Floor: real centroid errors never reach zero (sampling of the peak between
bins, residual bias), so the standard deviation is held at or above FLOOR
resolutions; the floor is a modelling choice, not a bound.

Windows: a receive window is not part of the signal, so the bounds do not
change; the window's SNR loss is already in the measured SNR the model is
called with. What a window changes is how close an estimator on the windowed
output comes to the bound. For the zero of the derivative of the windowed
output (mismatched filter W(x) over a flat spectrum, or weights W(x) over a
uniform pulse train), at the same output SNR, the variance grows by
  F(W) = [ (int W)^2 int x^2 W^2 ] / [ int W^2 (int x^2 W)^2 ] / 12,   x in [-1/2, 1/2],
which this script computes numerically and writes in the header for the
windows of the scene schema that numpy provides or that have a closed form
(Taylor); the C++ model does not apply it: the calibration campaign measures
the centroid on windowed data directly.
"""

import argparse
import math

import numpy as np

FLOOR = 0.01  # standard deviation floor, resolutions
SNR_DB = np.arange(-20.0, 80.0 + 0.5, 1.0)


def crb_std_per_resolution(snr_db):
    """sqrt(12 / (8 pi^2 SNR)): the flat-spectrum / long-train / long-array bound."""
    snr = 10.0 ** (snr_db / 10.0)
    return np.sqrt(12.0 / (8.0 * math.pi**2 * snr))


def taylor_window(m, nbar=4, sll_db=35.0):
    """Taylor window (Carrara, Goodman & Majewski, Spotlight SAR, 1995, app. D)."""
    a = math.acosh(10.0 ** (sll_db / 20.0)) / math.pi
    sigma2 = nbar**2 / (a**2 + (nbar - 0.5) ** 2)
    ms = np.arange(1, nbar)
    fm = np.empty(nbar - 1)
    for i, mi in enumerate(ms):
        num = np.prod(1.0 - mi**2 / sigma2 / (a**2 + (ms - 0.5) ** 2))
        den = np.prod(1.0 - mi**2 / ms[ms != mi] ** 2)
        fm[i] = (-1) ** (mi + 1) * num / (2.0 * den)
    x = (np.arange(m) - m / 2.0 + 0.5) / m
    return 1.0 + 2.0 * np.sum(fm[:, None] * np.cos(2.0 * math.pi * ms[:, None] * x), axis=0)


def window_variance_factor(w):
    """F(W) of the module docstring, by the midpoint rule on len(w) samples."""
    m = len(w)
    x = (np.arange(m) + 0.5) / m - 0.5
    s_w = np.mean(w)
    s_w2 = np.mean(w**2)
    s_x2w = np.mean(x**2 * w)
    s_x2w2 = np.mean(x**2 * w**2)
    return (s_w**2 * s_x2w2) / (s_w2 * s_x2w**2) / 12.0


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", required=True, help="CSV file to write")
    args = parser.parse_args()

    m = 1 << 16
    windows = {
        "none": np.ones(m),
        "hamming": np.hamming(m),
        "hann": np.hanning(m),
        "blackman": np.blackman(m),
        "taylor (35 dB, nbar 4)": taylor_window(m),
    }
    factors = {name: window_variance_factor(w) for name, w in windows.items()}

    std = np.maximum(crb_std_per_resolution(SNR_DB), FLOOR)
    lines = [
        "# Measurement error curves from the Cramer-Rao bounds; input of semta::detect::ErrorCurves.",
        "# Made by: python3 scripts/make_crb_curves.py --out scenarios/curves/crb_variance.csv",
        "# (the script's docstring has the derivation and references).",
        "# Columns: snr_db = integrated SNR (peak power of the power-cube cell / mean noise power of the cube), dB;",
        "#   range_std_res = std(range) / (c / (2 B)); doppler_std_res = std(f_D) / (1 / CPI);",
        "#   angle_std_res = std(sin(angle)) / (lambda / (N d)).",
        "# Bounds: var(tau) = 1/(8 pi^2 B_rms^2 SNR); var(f_D) = 1/(8 pi^2 T_rms^2 SNR); var(u) = 6/(SNR k^2 d^2 (N^2-1)).",
        "# Flat spectrum B_rms^2 = B^2/12, uniform train T_rms^2 = T^2 (N^2-1)/12: each column is",
        "#   max(sqrt(12 / (8 pi^2 SNR)), %g); the C++ model multiplies the Doppler and angle variances" % FLOOR,
        "#   by N^2/(N^2-1) (n_p pulses, n_ant elements). Beyond the table the end values hold.",
        "# Floor %g resolution: centroid errors never reach zero; a modelling choice, not a bound." % FLOOR,
        "# Windows leave the bounds unchanged (their SNR loss is in the measured SNR); a peak estimator on",
        "#   windowed output has variance x F(W) at equal output SNR (not applied here):",
    ]
    for name, f in factors.items():
        lines.append("#   F(%s) = %.4f" % (name, f))
    lines.append("snr_db,range_std_res,doppler_std_res,angle_std_res")
    for snr_db, s in zip(SNR_DB, std):
        lines.append("%.17g,%.17g,%.17g,%.17g" % (snr_db, s, s, s))
    with open(args.out, "w", encoding="ascii") as out:
        out.write("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
