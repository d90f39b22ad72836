#!/usr/bin/python3
"""Writes case4-low-frequency.spectrum: the case 4 JONSWAP sea plus an assumed low-frequency band.

The paper's tank sea (Fig. 10a) has energy below 0.4 Hz that a JONSWAP spectrum of Tp = 1.34 s does not
(S_J(0.26 Hz) / S_J(fp) = 2e-37); its Fig. 10d shows the pitch resonance (0.26 Hz) excited by it. The paper
gives neither the measured record nor the level, so the band here is ASSUMED:

    S(f) = S_J(f) + r S_J(fp) w(f),   w = 1 for 0.05 <= f <= 0.40 Hz, linear to 0 at 0.03 and 0.45 Hz,

with r = 1e-3 (30 dB below the peak), S_J the JONSWAP of MODEL Eq. 7 (Hs 0.06 m, Tp 1.34 s, gamma 3.3,
sigma 0.07 / 0.09) scaled so that the table's own m0 (trapezoidal, exact for the linear interpolation that
floatdyn applies between rows) is Hs^2 / 16. The response to the band is linear in r: the pitch PSD at
resonance over the wave PSD there is the model's |H_pitch(0.26 Hz)|^2 whatever r is.

Usage: case4-low-frequency-spectrum.py [--ratio R] [OUTPUT]   (defaults: 1e-3, case4-low-frequency.spectrum)
"""
import os
import sys

import numpy as np

HS, TP, GAMMA = 0.06, 1.34, 3.3  # m, s, - (case4-jonswap.yaml)
BAND = (0.03, 0.05, 0.40, 0.45)  # Hz: zero, full, full, zero
DF, F_END = 0.0025, 3.0          # Hz: table spacing and last row


def jonswap_shape(f):
    """S_J / (beta Hs^2 Tp^-4) of MODEL Eq. 7; 0 at f = 0."""
    f = np.asarray(f, dtype=float)
    out = np.zeros_like(f)
    p = f > 0
    sigma = np.where(f[p] <= 1 / TP, 0.07, 0.09)
    peak = GAMMA ** np.exp(-((TP * f[p] - 1) ** 2) / (2 * sigma ** 2))
    out[p] = f[p] ** -5 * np.exp(-1.25 * (TP * f[p]) ** -4) * peak
    return out


def band_weight(f):
    return np.interp(f, BAND, (0.0, 1.0, 1.0, 0.0), left=0.0, right=0.0)


def table(ratio):
    f = np.round(np.arange(0.0, F_END + DF / 2, DF), 10)
    shape = jonswap_shape(f)
    m0_shape = np.sum((shape[1:] + shape[:-1]) / 2 * np.diff(f))
    s_j = shape * (HS ** 2 / 16) / m0_shape
    s_peak = float(s_j[np.argmax(s_j)])
    return f, s_j + ratio * s_peak * band_weight(f), s_peak


def main(argv):
    ratio, output = 1e-3, os.path.join(os.path.dirname(os.path.abspath(__file__)), "case4-low-frequency.spectrum")
    args = list(argv)
    if args[:1] == ["--ratio"]:
        ratio, args = float(args[1]), args[2:]
    if args:
        output = args[0]
    f, s, s_peak = table(ratio)
    with open(output, "w") as out:
        out.write("# Case 4 sea with an ASSUMED low-frequency band (written by case4-low-frequency-spectrum.py;\n"
                  "# edit that script, not this file). JONSWAP Hs 0.06 m, Tp 1.34 s, gamma 3.3, table m0 = Hs^2/16,\n"
                  f"# plus {ratio:g} x S_J(fp) = {ratio * s_peak:.6e} m^2/Hz over 0.05-0.40 Hz (linear to 0 at 0.03\n"
                  "# and 0.45 Hz). Columns: f (Hz), S (m^2/Hz).\n")
        for fi, si in zip(f, s):
            out.write(f"{fi:.4f} {si:.6e}\n")


if __name__ == "__main__":
    main(sys.argv[1:])
