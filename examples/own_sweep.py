"""A sweep of one's own: the sum rate against the HAPs orbit radius, every point checked on C1–C9, and its figure.

``python examples/own_sweep.py [OUT_DIR]`` writes ``own_sweep.csv`` (one row per point) and ``own_sweep.png``.
"""

import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import pandas as pd  # noqa: E402

from reproisar.api import AOOptions, Scenario, check_solution, run_ao  # noqa: E402

out = Path(sys.argv[1] if len(sys.argv) > 1 else ".")
base = Scenario(duration_s=10.0)
rows = []
for radius_m in (500.0, 1000.0, 2000.0, 4000.0):
    scn = base.replace(haps_radius_m=radius_m)  # every other parameter as in base, re-validated
    res = run_ao(scn, AOOptions(max_iter=20))
    feasible = res.sum_rate_bps is not None and check_solution(
        scn, res.uav_m, res.speed_mps, res.power_w, res.heading_rad).feasible
    rows.append({"haps_radius_m": radius_m, "status": res.status, "iterations": res.iterations,
                 "sum_rate_mbps": res.sum_rate_bps / 1e6 if res.sum_rate_bps is not None else float("nan"),
                 "feasible_c1_c9": feasible})
    print(f"r = {radius_m:6.0f} m: {res.status}, {rows[-1]['sum_rate_mbps']:.4f} Mbit/s, C1-C9 feasible: {feasible}")
table = pd.DataFrame(rows)
table.to_csv(out / "own_sweep.csv", index=False)

fig, ax = plt.subplots(figsize=(3.5, 2.6))
ax.plot(table.haps_radius_m, table.sum_rate_mbps, "o-")
ax.set_xscale("log")
ax.set_xlabel("HAPs orbit radius r [m]")
ax.set_ylabel("sum rate [Mbit/s]")
ax.grid(True, alpha=0.3)
fig.savefig(out / "own_sweep.png", dpi=150, bbox_inches="tight")
print(f"wrote {out / 'own_sweep.csv'} and {out / 'own_sweep.png'}")
sys.exit(0 if table.feasible_c1_c9.all() else 1)
