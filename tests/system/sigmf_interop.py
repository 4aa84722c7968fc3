#!/usr/bin/env python3
"""SigMF interoperability of semta, both ways, with the reference
`sigmf` Python package:

1. A recording written here with sigmf + numpy (an LFM echo at a known range
   and Doppler cell, with the semta: keys) is processed by `semta process`
   and detected in that cell in every frame.
2. The recordings `semta run --set simulation.save_sigmf=true` writes pass
   sigmf's own validation (SigMFFile.validate against the SigMF schema) and
   read back through sigmf with the sample count and channels semta wrote:
   cf32_le from the float chain, ci16_le ADC codes from the fixed-point one.

Usage: sigmf_interop.py SEMTA_BINARY. Exit 77 (ctest SKIP) only when the
sigmf package is not installed (scripts/requirements.txt lists it).
"""
import csv
import json
import math
import pathlib
import subprocess
import sys
import tempfile

try:
    import numpy as np
    import sigmf
    from sigmf import SigMFFile
except ImportError as e:  # pragma: no cover
    print(f"SKIP: {e}: pip install -r scripts/requirements.txt installs sigmf and numpy")
    sys.exit(77)

C = 299792458.0
SEMTA = sys.argv[1]

# The radar: one element (sum channel only; its beamwidth that of one
# half-wavelength element), 5 MHz sampling, 10 kHz PRF.
F_C, F_S, BW, T_P, PRF, N_P, CPI_PER_FRAME, FRAMES = 10e9, 5e6, 2.5e6, 10e-6, 10e3, 32, 4, 3
N_S = int(math.floor(F_S / PRF))
PULSE = int(math.ceil(T_P * F_S - 1e-9))  # t_p f_s = 50 up to rounding, as scenario/radar_grid.cpp takes it
RANGE_BIN = 100  # the echo's delay in samples: range bin 100
DOPPLER_OFFSET = 5  # cycles per CPI: Doppler bin n_p/2 + 5 after fftshift
RANGE_BIN_M = C / (2 * F_S)
WAVELENGTH = C / F_C
VELOCITY_BIN = WAVELENGTH * PRF / (2 * N_P)
EXPECTED_RANGE_M = RANGE_BIN * RANGE_BIN_M
EXPECTED_VELOCITY = -DOPPLER_OFFSET * VELOCITY_BIN  # semta: v = -(d - n_p/2) dv, range rate (receding > 0)


def write_python_recording(base: pathlib.Path):
    rng = np.random.default_rng(17)
    n = np.arange(PULSE)
    t = n / F_S - 0.5 * T_P
    pulse = np.exp(1j * math.pi * (BW / T_P) * t * t)  # semta's transmit pulse (dsp/waveform.cpp)
    cpis = []
    for f in range(FRAMES):
        for c in range(CPI_PER_FRAME):
            cube = np.zeros((N_P, N_S), dtype=np.complex128)
            for p in range(N_P):
                pulse_index = (f * CPI_PER_FRAME + c) * N_P + p
                cube[p, RANGE_BIN:RANGE_BIN + PULSE] = pulse * np.exp(2j * math.pi * DOPPLER_OFFSET * pulse_index / N_P)
            cube += 0.05 * (rng.standard_normal(cube.shape) + 1j * rng.standard_normal(cube.shape))
            cpis.append(cube.astype(np.complex64))
    data = np.concatenate([c.reshape(-1) for c in cpis])
    data.tofile(str(base) + ".sigmf-data")
    cpi_s = N_P / PRF
    meta = SigMFFile(
        data_file=str(base) + ".sigmf-data",
        global_info={
            "core:datatype": "cf32_le",
            "core:sample_rate": F_S,
            "core:num_channels": 1,
            "core:description": "LFM echo at range bin 100, Doppler +5 cycles per CPI (semta interop test)",
            "core:extensions": [{"name": "semta", "version": "1.0.0", "optional": False}],
            "semta:signal": "beams",
            "semta:unit": {"index": 0, "x_m": -4000.0, "y_m": 0.0, "z_m": 0.0, "boresight_rad": 0.0},
            "semta:samples_per_pri": N_S,
            "semta:pulse_samples": PULSE,
            "semta:scene": {
                "radar": {"bw": BW, "t_p": T_P, "prf": PRF, "n_p": N_P, "n_ant": 1, "beamwidth": 124.7, "cpi_per_frame": CPI_PER_FRAME,
                          "int_type": "binary", "det_m": 3, "Pfa": 1e-6},
                "multi": {"num_receivers": 1, "simulation_time": FRAMES * CPI_PER_FRAME * cpi_s},
            },
        },
    )
    for f in range(FRAMES):
        for c in range(CPI_PER_FRAME):
            k = f * CPI_PER_FRAME + c
            meta.add_capture(k * N_P * N_S, metadata={
                "core:frequency": F_C,
                "semta:frame": f, "semta:cpi": c, "semta:time_s": f * CPI_PER_FRAME * cpi_s,
                "semta:cpi_start_s": k * cpi_s, "semta:steer_angle_rad": 0.0, "semta:integration": "binary"})
    meta.validate()
    meta.tofile(str(base) + ".sigmf-meta")


def check_python_recording(work: pathlib.Path):
    base = work / "python_echo"
    write_python_recording(base)
    out = work / "processed"
    r = subprocess.run([SEMTA, "process", str(base) + ".sigmf-meta", "--out", str(out)], capture_output=True, text=True)
    assert r.returncode == 0, f"semta process failed ({r.returncode}): {r.stderr}"
    run_dirs = list(out.iterdir())
    assert len(run_dirs) == 1, run_dirs
    rows = list(csv.DictReader(open(run_dirs[0] / "detections.csv")))
    frames = {int(row["frame"]) for row in rows}
    assert frames == set(range(FRAMES)), f"detections in frames {sorted(frames)}, expected every frame: {rows}"
    for f in range(FRAMES):
        best = min((row for row in rows if int(row["frame"]) == f),
                   key=lambda row: abs(float(row["range_m"]) - EXPECTED_RANGE_M))
        dr = float(best["range_m"]) - EXPECTED_RANGE_M
        dv = float(best["radial_velocity_mps"]) - EXPECTED_VELOCITY
        # Half a cell: the centroid of a point echo centred on a cell stays inside it.
        assert abs(dr) < 0.5 * RANGE_BIN_M, f"frame {f}: range {best['range_m']} m, expected {EXPECTED_RANGE_M} m"
        assert abs(dv) < 0.5 * VELOCITY_BIN, f"frame {f}: velocity {best['radial_velocity_mps']}, expected {EXPECTED_VELOCITY}"
    print(f"python-written recording: detected in every frame at {EXPECTED_RANGE_M:.1f} m, {EXPECTED_VELOCITY:.2f} m/s")


def check_semta_recordings(work: pathlib.Path):
    out = work / "run"
    r = subprocess.run([SEMTA, "run", "--out", str(out), "--set", "multi.simulation_time=0.1",
                        "--set", "multi.num_receivers=2", "--set", "simulation.save_sigmf=true",
                        "--set", "simulation.timestampfile=false"], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    metas = sorted((out / "semta").glob("*.sigmf-meta"))
    assert len(metas) == 2, metas
    for m in metas:
        handle = sigmf.fromfile(str(m))
        handle.validate()  # raises on any schema violation
        g = json.load(open(m))["global"]
        n_s, n_p, cpis = g["semta:samples_per_pri"], g["semta:pulses_per_cpi"], len(handle.get_captures())
        assert handle.num_channels == 2, handle.num_channels
        assert handle.sample_count == cpis * n_p * n_s, (handle.sample_count, cpis, n_p, n_s)
        x = handle.read_samples(0, 16)
        assert x.shape == (16, 2) and np.all(np.isfinite(x)), x.shape
        print(f"{m.name}: valid SigMF ({cpis} captures, {handle.sample_count} samples x 2 channels)")


def check_semta_fixed_point_recording(work: pathlib.Path):
    """The fixed-point chain's recording: its ADC codes as ci16_le with the ADC scale, valid
    SigMF, read by sigmf as the integers semta wrote (autoscale off) within the ADC's range."""
    out = work / "run_fxp"
    r = subprocess.run([SEMTA, "run", "--out", str(out), "--set", "multi.simulation_time=0.1",
                        "--set", "multi.num_receivers=1", "--set", "simulation.save_sigmf=true",
                        "--set", "simulation.fixed_point=true", "--set", "simulation.timestampfile=false"],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    metas = sorted((out / "semta").glob("*.sigmf-meta"))
    assert len(metas) == 1, metas
    m = metas[0]
    handle = sigmf.fromfile(str(m), autoscale=False)
    handle.validate()
    g = json.load(open(m))["global"]
    assert g["core:datatype"] == "ci16_le", g["core:datatype"]
    bits, scale = g["semta:adc_bits"], g["semta:adc_scale"]
    assert scale > 0, scale
    n_s, n_p, cpis = g["semta:samples_per_pri"], g["semta:pulses_per_cpi"], len(handle.get_captures())
    assert handle.sample_count == cpis * n_p * n_s, (handle.sample_count, cpis, n_p, n_s)
    x = handle.read_samples(0, n_p * n_s)  # the first CPI, [sample][channel]
    assert x.shape == (n_p * n_s, 2), x.shape
    raw = np.fromfile(str(m).replace(".sigmf-meta", ".sigmf-data"), dtype="<i2", count=2 * 2 * n_p * n_s)
    assert np.array_equal(x.view(np.float32).reshape(-1), raw.astype(np.float32)), "sigmf reads other integers"
    lo, hi = int(raw.min()), int(raw.max())
    assert -2 ** (bits - 1) <= lo and hi <= 2 ** (bits - 1) - 1, (lo, hi, bits)
    assert hi - lo > 16, (lo, hi)  # noise at adc_noise_dbfs spans many codes
    print(f"{m.name}: valid SigMF ci16_le ({cpis} captures, codes {lo}..{hi} of a {bits}-bit ADC, "
          f"{scale:.3g} per code)")


def main():
    with tempfile.TemporaryDirectory(prefix="semta-sigmf-") as d:
        work = pathlib.Path(d)
        check_python_recording(work)
        check_semta_recordings(work)
        check_semta_fixed_point_recording(work)


if __name__ == "__main__":
    main()
