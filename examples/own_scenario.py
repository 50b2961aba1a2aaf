"""A scenario of one's own, solved by Algorithm 1 and checked on the original constraints C1–C9.

Run from anywhere: ``python examples/own_scenario.py [OUT_DIR]`` (default: the current folder). It writes
``own_scenario.rrd``, the optimized trajectory as a rerun recording (open it with ``rerun own_scenario.rrd``),
and exits 1 if the AO found no verified solution.
"""

import sys
from pathlib import Path

from reproisar.api import AOOptions, Scenario, ScenarioError, check_solution, run_ao, write_recording

out = Path(sys.argv[1] if len(sys.argv) > 1 else ".")

# every value is checked against its documented range (python -m reproisar --show-defaults lists them); an
# unphysical one is refused with a one-line ScenarioError naming the parameter, its value and the range
try:
    Scenario(haps_radius_m=-5.0)
except ScenarioError as exc:
    print(f"refused as expected: {exc}")

# a shorter flight over a wider HAPs orbit, with a stricter image-quality threshold than the defaults
scn = Scenario(duration_s=10.0, haps_radius_m=2000.0, snr_min_db=12.0)
res = run_ao(scn, AOOptions(max_iter=20), progress=lambda it: print(f"  iteration {it.iteration}: "
                                                                    f"{it.objective_bps / 1e6:.4f} Mbit/s"))
print(f"status {res.status} after {res.iterations} iterations: {res.stop_reason}")
if res.sum_rate_bps is None:
    sys.exit(1)
print(f"sum rate {res.sum_rate_bps / 1e6:.4f} Mbit/s over {scn.n_slots} slots of {scn.slot_s} s")

# run_ao has checked its answer already; the check is public so that a variant of one's own can do the same
report = check_solution(scn, res.uav_m, res.speed_mps, res.power_w, res.heading_rad)
print(f"C1-C9: {report.summary()}")
for name, v in sorted(report.violation.items()):
    print(f"  {name}: worst normalized residual {v:+.2e} (<= tol: holds)")
print(f"wrote {write_recording(res, out / 'own_scenario.rrd', 'own_scenario')}")
sys.exit(0 if report.feasible else 1)
