"""One 128 × 128-pixel bistatic SAR image from about 500 pulses (target ≤ 2 s on one core), and the imaging of
one pipeline run (3 CPIs × 9 targets), side by side in one run.

The image: the HAPs 10 km up and 1 km off, the UAV flying a straight line at 100 m/s and 110 m altitude, one
CPI of 1 s at 512 pulses, a point target at the beam centre; echo simulation, matched filtering, FFT
upsampling and back-projection (reproisar.core.imaging) are timed apart. Prints medians over ``--repeats``.
Run it on one core: ``taskset -c 0 python benchmarks/bench_imaging.py``.

Usage: python benchmarks/bench_imaging.py [--repeats 7] [--run results/link_budget/runs/default]
"""

import argparse
import math
import statistics
import time
from pathlib import Path

import numpy as np
from _machine import machine, today

from reproisar.core import imaging as im
from reproisar.output import io
from reproisar.studies.imaging import compute as si

LAM, B, V, Z = 0.03, 150e6, 100.0, 110.0
ROOT = Path(__file__).resolve().parents[1]


def one_image(pulses=512, pixels=128):
    """Seconds for (echoes, compression, back-projection) of one image, and the number of pulses."""
    centre = np.array([0.0, -Z, 0.0])  # 45° look to the right of +x

    def rx(t):
        t = np.atleast_1d(np.asarray(t, dtype=float))
        return np.c_[V * (t - 0.5), np.zeros_like(t), np.full_like(t, Z)]

    def tx(t):
        t = np.atleast_1d(np.asarray(t, dtype=float))
        return np.c_[np.full_like(t, 1000.0), 30.0 * t, np.full_like(t, 10000.0)]

    dr, da = 2.8, LAM * Z * math.sqrt(2) / (V * 1.0)
    g = np.arange(pixels) - pixels // 2
    u_r, u_a = np.array([0.0, -1.0, 0.0]), np.array([1.0, 0.0, 0.0])
    pix = centre + (g[:, None, None] * dr / 4 * u_r + g[None, :, None] * da / 4 * u_a).reshape(-1, 3)
    corners = np.array([centre + a * 16 * dr * u_r + b * 16 * da * u_a for a in (-1, 1) for b in (-1, 1)])
    smp = im.choose_sampling(corners, tx, rx, 0.0, 1.0, LAM, B, 300 / B, min_pulses=pulses)
    smp = im.Sampling(**{**smp.__dict__, "prf_hz": float(pulses),
                         "pulse_times_s": (np.arange(pulses) + 0.5) / pulses})
    p_tx, p_rx = tx(smp.pulse_times_s), rx(smp.pulse_times_s)
    start, n, keep = im.fast_time_window(corners, p_tx, p_rx, smp)
    t0 = time.perf_counter()
    echoes = im.simulate_echoes(centre, p_tx, p_rx, smp, start, n)
    t1 = time.perf_counter()
    data = im.range_compress(echoes, smp, keep)
    t2 = time.perf_counter()
    img = im.backproject(data, smp, start, p_tx, p_rx, pix)
    t3 = time.perf_counter()
    assert np.argmax(np.abs(img)) == (pixels // 2) * pixels + pixels // 2, "the PSF peak is not on the target"
    return t1 - t0, t2 - t1, t3 - t2, len(smp.pulse_times_s)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--repeats", type=int, default=7)
    ap.add_argument("--run", default=str(ROOT / "results" / "link_budget" / "runs" / "default"))
    a = ap.parse_args()
    rec = io.read_run(Path(a.run))
    img, run = [], []
    for _ in range(a.repeats):  # alternating, so that both see the same machine load
        img.append(one_image())
        t = time.perf_counter()
        si.image_run(rec.scenario, rec.slots)
        run.append(time.perf_counter() - t)
    echo, comp, bp, k = (statistics.median(x) for x in zip(*img))
    total = echo + comp + bp
    print(f"{machine()}; {today()}; medians of {a.repeats}")
    print("| image | pulses | echoes [s] | compression [s] | back-projection [s] | total [s] | target |")
    print("|---|---:|---:|---:|---:|---:|---|")
    print(f"| 128 × 128 pixels | {k:.0f} | {echo:.3f} | {comp:.3f} | {bp:.3f} | {total:.3f} | ≤ 2 s: "
          f"{'met' if total <= 2 else 'missed'} |")
    print(f"\nimaging of {a.run} (3 CPIs × 9 targets, cuts and one image per CPI): median "
          f"{statistics.median(run):.2f} s")


if __name__ == "__main__":
    main()
