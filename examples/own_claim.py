"""A claim of one's own, registered and judged: "a wider HAPs orbit lowers the sum rate", on the table of
``own_sweep.py``.

``python examples/own_claim.py [OUT_DIR]`` reads ``OUT_DIR/own_sweep.csv`` (run ``own_sweep.py`` first) and prints
the verdict; the claim's registration holds everything about it once (its criterion, its kind and why), as the
paper's 38 claims do (``reproisar.study.claims``).
"""

import sys
from pathlib import Path

import numpy as np
import pandas as pd

from reproisar.api import REPRODUCED, claim, judged, untestable

out = Path(sys.argv[1] if len(sys.argv) > 1 else ".")

#: the criterion, fixed before looking at the table: each step outward loses more than the solver can resolve
RESOLUTION_REL = 1e-4


@claim("own sweep", "own_sweep", claim="a wider HAPs orbit lowers the sum rate",
       criterion=f"the sum rate falls by more than {RESOLUTION_REL:g} (relative) at every step of the radius",
       quotes=[(0, "an example claim of one's own: no sentence of the paper")], kind="unclassified",
       reason="no derivation: an example of the API, judged on one sweep")
def own_wider_orbit_lowers_the_rate(t: pd.DataFrame):
    """Judged on a table with columns haps_radius_m and sum_rate_mbps, one row per point."""
    t = t.sort_values("haps_radius_m")
    if len(t) < 2 or t.sum_rate_mbps.isna().any():
        return untestable("fewer than two solved points")
    drop = -np.diff(t.sum_rate_mbps.to_numpy()) / t.sum_rate_mbps.to_numpy()[:-1]
    return judged(f"relative drops {np.round(drop, 5).tolist()}", bool((drop > RESOLUTION_REL).all()),
                  float(drop.min() / RESOLUTION_REL - 1))


verdict = own_wider_orbit_lowers_the_rate(pd.read_csv(out / "own_sweep.csv"))
print(f"{verdict.claim_id}: {verdict.verdict} ({verdict.evidence}; margin {verdict.margin:.3g})")
print(f"criterion: {verdict.criterion}")
print(f"reproduced: {verdict.verdict == REPRODUCED}")
