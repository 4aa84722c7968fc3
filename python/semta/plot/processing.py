"""The signal-processing views of the saved frame: the receive signal, the
correlation spectrum, the range-processed pulses and cube, the range-Doppler
power of one CPI and of the incoherently integrated frame."""
import numpy as np
import matplotlib.pyplot as plt
from matplotlib.lines import Line2D
from matplotlib.patches import Rectangle

from .frame import SavedFrame, edge_ticks, image_extent, rd_figure, shown_pulse
from .readers import LeftOut
from .style import DYNAMIC_RANGE_DB, TRUTH_MARK, color_limits, db10, peak_hold


def view_rx_signal(run):
    fr = SavedFrame(run, ["rx_sum"])
    rx = fr.data("rx_sum")
    t_us = fr.fast_time_s * 1e6
    pulse = shown_pulse(rx.shape[0])
    r = fr.truth_range_m()
    t_p_us = float(run.get("radar", "t_p", default=0.0)) * 1e6
    # The truth's echo delay, read off the axes' pairing of range and fast time (range_m = c t / 2).
    tau_us = float(np.interp(r, fr.range_m, t_us)) if r is not None else None
    fig, (ax0, ax1, ax2) = plt.subplots(3, 1, figsize=(12, 9.5), height_ratios=[1, 1, 1.1], layout="constrained")
    s = rx[pulse]
    # whole PRI, then the echo window of the truth
    for ax, sl in ((ax0, slice(None)), (ax1, None)):
        if sl is None:
            if tau_us is None:
                centre = t_us[np.argmax(np.abs(s))]
                lo, hi = centre - 10, centre + 10
            else:
                lo, hi = tau_us - 0.5 * t_p_us, tau_us + 1.5 * t_p_us
            sl = (t_us >= lo) & (t_us <= hi)
        ax.plot(t_us[sl], s.real[sl], lw=0.6, color="C0", label="real")
        ax.plot(t_us[sl], s.imag[sl], lw=0.6, color="C1", alpha=0.85, label="imag")
        ax.plot(t_us[sl], np.abs(s[sl]), lw=0.8, color="black", label="magnitude")
        ax.set_xlim(t_us[sl][0], t_us[sl][-1])
        ax.set_ylabel("sum beam (√W)")
        ax.set_xlabel("fast time (µs)")
    ax0.set_title(f"sum beam, pulse {pulse} of CPI {fr.cpi} (before range processing), whole PRI", fontsize=10)
    ax1.set_title("about the echo window of the truth", fontsize=10)
    p_sum = np.mean(np.abs(rx) ** 2, axis=0)
    ax2.plot(t_us, 10 * np.log10(p_sum), lw=0.8, color="black", label=f"sum beam, mean over {rx.shape[0]} pulses")
    if "rx_signal" in fr.group:
        el = fr.data("rx_signal")
        p_el = np.mean(np.abs(el) ** 2, axis=(0, 1))
        ax2.plot(t_us, 10 * np.log10(p_el), lw=0.8, color="C2",
                 label=f"one element, mean over {el.shape[0]} elements x {el.shape[1]} pulses")
    noise = run.radar("noise_power_w")
    ax2.axhline(10 * np.log10(noise), color="C3", ls="--", lw=1.3, zorder=5,
                label=f"k·T0·f_s·F = {10 * np.log10(noise):.1f} dBW (thermal noise of one element)")
    ax2.set_ylabel("power (dBW)")
    ax2.set_xlabel("fast time (µs)")
    ax2.set_title("mean receive power vs fast time", fontsize=10)
    ax2.set_xlim(t_us[0], t_us[-1])
    lo, hi = np.percentile(10 * np.log10(p_sum), [0.5, 99.9])
    ax2.set_ylim(min(lo, 10 * np.log10(noise)) - 3, hi + 5)
    for ax in (ax0, ax1, ax2):
        if tau_us is not None:
            ax.axvspan(tau_us, tau_us + t_p_us, color=TRUTH_MARK, alpha=0.22, lw=0,
                       label=f"echo window of the truth (R = {r / 1e3:.3f} km, t_p = {t_p_us:g} µs)")
        ax.legend(loc="upper right", ncols=2)
    ax0.set_ylim(ax0.get_ylim()[0], ax0.get_ylim()[1] * 1.25)
    ax1.set_ylim(ax1.get_ylim()[0], ax1.get_ylim()[1] * 1.25)
    fig.suptitle(f"viewRxSignal: receive signal in the time domain\n{fr.label()}")
    return fig


def view_correlation_fft(run):
    fr = SavedFrame(run, ["correlation_spectrum"])
    c = fr.data("correlation_spectrum")
    f = np.fft.fftshift(fr.range_frequency_hz) / 1e6
    p = np.fft.fftshift(np.abs(c) ** 2, axes=1)
    pulse = shown_pulse(p.shape[0])
    fig, ax = plt.subplots(figsize=(11, 5.4), layout="constrained")
    p_one = db10(p[pulse])
    ax.plot(f, p_one, lw=0.5, color="C0", alpha=0.75, label=f"pulse {pulse}")
    ax.plot(f, db10(p.mean(axis=0)), lw=1.5, color="black", label=f"mean over {p.shape[0]} pulses")
    bw = float(run.get("radar", "bw", default=0.0))
    if bw > 0:
        for sgn in (-1, 1):
            ax.axvline(sgn * bw / 2e6, color="C3", ls="--", lw=1, label="±bw/2 (LFM sweep)" if sgn > 0 else None)
    top = float(max(p_one.max(), db10(p.mean(axis=0)).max()))
    ax.set_ylim(max(top - DYNAMIC_RANGE_DB, float(np.percentile(p_one, 1)) - 5), top + 5)
    ax.set_xlim(f[0], f[-1])
    ax.set_xlabel("baseband frequency (MHz)")
    ax.set_ylabel("|spectrum x matched filter|² (dB)")
    r_win = run.get("radar", "r_win", default="?")
    d_win = run.get("radar", "d_win", default="?")
    ax.set_title(f"viewCorrelationFFT: sum-beam spectrum x conjugate {r_win}-windowed transmit spectrum, before the "
                 f"IFFT\n(n_fft = {c.shape[1]}, bin {(f[1] - f[0]) * 1e3:.2f} kHz; {d_win} Doppler window weights "
                 f"applied per pulse)\n{fr.label()}", fontsize=10.5)
    ax.legend(loc="lower center")
    return fig


def view_range_time_domain(run):
    fr = SavedFrame(run, ["range_cube"])
    p = fr.power("range_cube")
    r = fr.range_m
    pulse = shown_pulse(p.shape[0])
    p0 = db10(p[pulse])
    pm = db10(p.mean(axis=0))
    tr = fr.truth_range_m()
    fig, (ax0, ax1) = plt.subplots(2, 1, figsize=(12, 7.5), layout="constrained")
    rs = fr.range_window(40)
    for ax, sl, zoom in ((ax0, slice(None), False), (ax1, rs, True)):
        ax.plot(r[sl] / 1e3, p0[sl], lw=1.0 if zoom else 0.6, color="C0", alpha=0.85,
                marker="." if zoom else None, ms=4, label=f"pulse {pulse}")
        ax.plot(r[sl] / 1e3, pm[sl], lw=1.3, color="black", marker="." if zoom else None, ms=4,
                label=f"mean power over the {p.shape[0]} pulses")
        if tr is not None:
            ax.axvline(tr / 1e3, color=TRUTH_MARK, lw=1.6, ls="--", label=f"truth range {tr / 1e3:.4f} km")
        ax.set_xlim(r[sl][0] / 1e3, r[sl][-1] / 1e3)
        ax.set_ylabel("|range cube|² (dB)")
        ax.legend(loc="upper right")
    top = float(max(p0.max(), pm.max()))
    ax0.set_ylim(max(top - DYNAMIC_RANGE_DB, float(np.percentile(p0, 0.5)) - 3), top + 5)
    ax1.set_ylim(max(top - DYNAMIC_RANGE_DB, float(np.percentile(p0[rs], 5)) - 3), top + 5)
    ax0.set_title("all range bins", fontsize=10)
    ax1.set_title(f"about the truth (range bin {run.range_bin_m:.2f} m)", fontsize=10)
    ax0.set_xlabel("range (km)")
    ax1.set_xlabel("range (km)")
    d_win = run.get("radar", "d_win", default="?")
    fig.suptitle(f"viewRangeTimeDomain: one pulse after range processing (sum beam, {d_win} Doppler window "
                 f"weights applied)\n{fr.label()}")
    return fig


def view_range_cube(run):
    fr = SavedFrame(run, ["range_cube"])
    p_db = db10(fr.power("range_cube"))
    vlim = color_limits(p_db)
    r = fr.range_m
    pulses = np.arange(p_db.shape[0], dtype=float)
    fig, (ax0, ax1) = plt.subplots(1, 2, figsize=(13, 5.4), width_ratios=[1.5, 1], layout="constrained")
    tr = fr.truth_range_m()
    for ax, sl in ((ax0, slice(None)), (ax1, fr.range_window(32))):
        zoom = sl != slice(None)
        img, pool = (p_db[:, sl], 1) if zoom else peak_hold(p_db)
        rr = r[sl]
        ext = image_extent(rr / 1e3, pulses, img.shape[1], pool)
        im = ax.imshow(img, origin="lower", aspect="auto", extent=ext, vmin=vlim[0], vmax=vlim[1],
                       interpolation="nearest")
        dr = (rr[1] - rr[0]) / 1e3
        ax.set_xlim(rr[0] / 1e3 - dr / 2, rr[-1] / 1e3 + dr / 2)
        ax.grid(False)
        ax.set_xlabel("range (km)")
        ax.set_ylabel("pulse (slow time = pulse / PRF)")
        if tr is not None:
            edge_ticks(ax, x=tr / 1e3)
        if zoom:
            ax.set_title("about the truth (every bin)", fontsize=10)
            x0, x1 = ax.get_xlim()
            ax0.add_patch(Rectangle((x0, ext[2]), x1 - x0, ext[3] - ext[2], fill=False, ec="white", lw=0.8, ls="--",
                                    zorder=4))
        else:
            ax.set_title("all range bins" + (f" (each pixel: max over {pool} range bins)" if pool > 1 else ""),
                         fontsize=10)
    fig.colorbar(im, ax=[ax0, ax1], shrink=0.95, pad=0.01, label="|range cube|² (dB)")
    if tr is not None:
        fig.legend(handles=[Line2D([], [], color=TRUTH_MARK, lw=3, label="truth range (ticks at the edges)")],
                   loc="outside lower center")
    d_win = run.get("radar", "d_win", default="?")
    fig.suptitle(f"viewRangeCube: range-processed sum beam, pulse vs range, CPI {fr.cpi} ({d_win} Doppler window "
                 f"weights applied along the pulses)\n{fr.label()}")
    return fig


def view_rd_cube(run):
    fr = SavedFrame(run, ["rd_power"])
    p = fr.power("rd_power")
    mask = fr.data("detection_map") > 0 if "detection_map" in fr.group else None
    d_win = run.get("radar", "d_win", default="?")
    return rd_figure(run, fr, p, f"viewRDCube: range-Doppler power of CPI {fr.cpi} ({d_win} Doppler window)",
                     "power (dB)", mask)


def view_incoherent_cube(run):
    fr = SavedFrame(run, [])
    if fr.integration != "incoherent" or "incoherent_power" not in fr.group:
        if fr.integration == "binary":
            raise LeftOut("the saved frame is binary (M-of-N)")
        raise LeftOut(f"run.h5 has no /frame/incoherent_power (integration = {fr.integration})")
    p = fr.power("incoherent_power")
    mask = fr.data("detection_map") > 0 if "detection_map" in fr.group else None
    n = run.get("radar", "cpi_per_frame", default="N")
    return rd_figure(run, fr, p, f"viewIncoherentCube: power integrated incoherently over {n} CPIs",
                     f"mean power over {n} CPIs (dB)", mask)
