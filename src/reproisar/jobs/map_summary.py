"""What the claim map says, as workflow jobs: whether the map just built is the committed record (:func:`check`),
making it the record with the scenario sets chosen from it (:func:`adopt`, ``snakemake -c2 map_adopt``), the
map's tables from the record (:func:`summarize`, in the default target; its figures and report section are
:mod:`.map_page`'s), and the
first batch judged again against the record (:func:`replay`, in CI). Every table is read back and verified first.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any, Mapping

import pandas as pd

from ..core.yamlfile import dump_yaml, load_yaml
from ..output import io
from ..study import map_centre as Z
from ..study import map_findings as F
from ..study import map_refine as R
from ..study import maps as M
from ..study.start_settings import FAILS, HOLDS

#: the classes the report's headline counts (a round-off move must change none of them at a chosen point)
COUNTED = (HOLDS, FAILS)
#: the tables of what the map says (results/maps/<name>.csv)
TABLE_NAMES = ("coordinates", "claims", "boundaries", "largest", "robustness", "pairs", "chosen", "dependence",
               "knife_edge", "hold_out")


def stages(map_cfg: Mapping[str, Any], points: pd.DataFrame):
    """(design, refinement rounds, robustness rounds) of the map's points, as the stages that judged them."""
    design = points[points.stage == "design"].reset_index(drop=True)
    rounds = [points[points.stage == f"refine_{r}"].reset_index(drop=True)
              for r in range(int(map_cfg["refine"]["steps"]))]
    robust = [points[points.stage == f"robust_{r}"].reset_index(drop=True)
              for r in range(int(map_cfg["robustness"]["rounds"]))]
    return design, rounds, robust


def with_holding(points: pd.DataFrame) -> pd.DataFrame:
    """The map's points with ``holding``: how many discriminating claims each reproduces."""
    return points.assign(holding=sum(M.holds(points, c).astype(int) for c in R.discriminating()))


def tables(cfg: Mapping[str, Any], points: pd.DataFrame) -> dict[str, pd.DataFrame]:
    """What the map says, as tables: the coordinates' ranges, each claim's region, the boundaries, the largest
    sets, their robustness, every pair of discriminating claims, and the chosen points."""
    from ..study.claims import REGISTRY

    map_cfg = cfg["maps"]
    design, rounds, robust = stages(map_cfg, points)
    disc = R.discriminating()
    pts = with_holding(points)
    placed = pts[pts.stage.isin(["design", *[f"refine_{r}" for r in range(len(rounds))]])]
    cents = Z.centres(map_cfg, placed, robust)
    R.check_neighbours(map_cfg, cents[cents["round"] >= 0], robust)
    centre = pts[pts.stage == "centre"]
    check_centre(map_cfg, cents, centre)
    neighbours = pd.concat([*robust, centre[centre.check == Z.NEIGHBOUR]], ignore_index=True)
    rob = F.robustness(map_cfg, cents, neighbours, centre)
    chosen = F.choose(rob)
    return {"points": pts, "coordinates": M.coordinate_ranges(cfg),
            "knife_edge": F.knife_edge(rob, chosen), "hold_out": F.hold_out_check(rob, chosen),
            "claims": F.claim_regions(pts, list(REGISTRY)),
            "boundaries": F.boundaries(map_cfg, design, rounds, pts),
            "largest": F.largest_sets(pts, disc), "robustness": rob, "pairs": F.pairs(pts, disc),
            "dependence": F.dependence(pts),
            "chosen": pd.DataFrame([{"scenario_set": s, "point": p} for s, p in chosen.items()])}


def check_centre(map_cfg: Mapping[str, Any], cents: pd.DataFrame, centre: pd.DataFrame) -> None:
    """Raise ``ValueError`` unless the centre stage's rows are the tasks the layout places (the same indices,
    centres, checks and unit-cube points): a record drawn with another layout is never summarized as this one."""
    import numpy as np

    want = {i: (c, k, u) for i, c, k, u in Z.tasks(map_cfg, cents)}
    got = {int(r.point): r for r in centre.itertuples()}
    wrong = sorted(set(want) ^ set(got))
    if not wrong:
        u = R.u_of(centre.set_index(centre.point.astype(int)).loc[sorted(want)].reset_index(drop=True))
        wrong = [i for j, i in enumerate(sorted(want)) if int(got[i].centre) != want[i][0]
                 or str(got[i].check) != want[i][1] or not np.allclose(u[j], want[i][2], rtol=0.0, atol=1e-9)]
    if wrong:
        raise ValueError(f"maps: centre point {wrong[0]} is not where the layout places it (it was drawn with "
                         "another layout, or the stage is missing): rerun the centre stage")


def set_files(cfg: Mapping[str, Any], t: Mapping[str, pd.DataFrame]) -> dict[str, dict]:
    """The overrides file of each chosen scenario set (``physical``, and ``free_space`` when chosen)."""
    at, rob = t["points"].set_index("point", drop=False), t["robustness"].set_index("point", drop=False)
    return {r.scenario_set: F.set_file(cfg["maps"], r.scenario_set, at.loc[r.point], rob.loc[r.point],
                                       cfg["box"]) for r in t["chosen"].itertuples()}


def check(cfg: Mapping[str, Any], built_csv, committed_csv, out_txt) -> str:
    """Whether the map just built is the committed record: every verdict, error and number (1e-6 relative)."""
    built, committed = io.read_table(built_csv), io.read_table(committed_csv)
    found = F.replay_differences(committed, built)
    text = (f"the map ({len(built)} points) reproduces the committed record {committed_csv}" if not found else
            f"the map ({len(built)} points) differs from the committed record {committed_csv} "
            f"({len(found)} differences, the first: {found[0]}); snakemake -c2 map_adopt makes it the record")
    Path(out_txt).write_text(text + "\n")
    return text


def adopt(cfg: Mapping[str, Any], built_csv, record_csv, set_paths: Mapping[str, Any], fallback_dir,
          log_path) -> str:
    """Make the map just built the committed record ``record_csv`` (with its checksum) and write the overrides file
    of each scenario set chosen from it: where the config's ``scenario_sets`` puts it (``set_paths``), else in
    ``fallback_dir`` with a line saying to add it."""
    points = io.read_table(built_csv)
    Path(record_csv).parent.mkdir(parents=True, exist_ok=True)
    io.write_table(points, record_csv)
    t = tables(cfg, points)
    lines = [f"{record_csv}: {len(points)} points"]
    for name, body in set_files(cfg, t).items():
        path = Path(set_paths[name]) if name in set_paths else Path(fallback_dir) / f"{name}.yaml"
        dump_yaml(body, path)
        lines.append(f"{path}: map point {body['map_point']['point']}"
                     + ("" if name in set_paths else f"; add `{name}: {path}` to the config's scenario_sets"))
    Path(log_path).write_text("\n".join(lines) + "\n")
    return "\n".join(lines)


def summarize(cfg: Mapping[str, Any], record_csv, set_yamls: Mapping[str, Any], outputs: Mapping[str, Any],
              set_claims: Mapping[str, Any] | None = None, set_classes: Mapping[str, Any] | None = None) -> dict:
    """The map's tables from the committed record, after checking that every scenario set chosen from the map
    (``set_yamls``: set -> its overrides file) is the map's choice. With ``set_claims`` (set -> its claims.csv from
    the pipeline's own runs), ``chosen`` gains, per set, the claims whose pipeline verdict differs from the map's at
    its point (none expected: one judge, one numerics); with ``set_classes`` (set -> its start_ensemble.csv), the
    claims a round-off move changes at its point that the headline counts (holds or fails; none expected). The
    figures and the report page are
    :mod:`reproisar.jobs.map_page`'s, a job of their own: a failing check here leaves the committed page and
    figures in place (Snakemake deletes a failed job's outputs)."""
    points = io.read_table(record_csv)
    t = tables(cfg, points)
    for name, body in set_files(cfg, t).items():
        if name not in set_yamls:
            raise ValueError(f"the map chooses a scenario set {name!r} (point {body['map_point']['point']}) that the "
                             f"config's scenario_sets lack: add {name}: config/{name}.yaml")
        have = (load_yaml(set_yamls[name]) or {}).get("map_point") or {}
        if have.get("point") != body["map_point"]["point"] or have.get("seed") != body["map_point"]["seed"]:
            raise ValueError(f"{set_yamls[name]}: map point {have.get('point')!r} (seed {have.get('seed')!r}), but the "
                             f"committed map chooses point {body['map_point']['point']}: snakemake -c2 map_adopt")
    if set_claims:
        rec = t["points"].set_index("point")
        rob = t["robustness"].set_index("point")
        differ, headline = [], []
        for r in t["chosen"].itertuples():
            got = io.read_table(set_claims[r.scenario_set]).set_index("claim_id").verdict
            differ.append("; ".join(f"{c} ({rec.loc[r.point].get(f'verdict_{c}')} in the map, {v} in the pipeline)"
                                    for c, v in got.items() if str(rec.loc[r.point].get(f"verdict_{c}")) != v))
            if set_classes:
                cls = io.read_table(set_classes[r.scenario_set]).set_index("claim_id")["class"]
                moved = [c for c in str(rob.loc[r.point, "round_off_changed"] or "").split("; ") if c]
                headline.append("; ".join(f"{c} ({cls[c]})" for c in moved if cls.get(c) in COUNTED))
        t["chosen"] = t["chosen"].assign(pipeline_differs=differ)
        if set_classes:
            t["chosen"] = t["chosen"].assign(round_off_counted=headline)
    for name in TABLE_NAMES:
        io.write_table(t[name], outputs[name])
    return t


def replay(record_csv, again_csv, out_txt, log_path) -> None:
    """Compare the map's first batch judged again (``again_csv``, verified) with the same points of the committed
    record: write ``out_txt`` if they agree; otherwise exit 1 naming every difference."""
    again = io.read_table(again_csv).drop(columns=["stage"], errors="ignore")
    saved = io.read_table(record_csv)
    saved = saved[saved.point.isin(again.point)].reset_index(drop=True)
    saved = saved[[c for c in saved.columns if c in again.columns or not saved[c].isna().all()]]
    saved = saved.drop(columns=["stage", "centre"], errors="ignore")
    found = F.replay_differences(saved, again)
    text = (f"the map's first batch ({len(again)} points) reproduced: every verdict, error and number as "
            f"committed in {record_csv}" if not found else
            f"the map's first batch differs from {record_csv}:\n" + "\n".join(found))
    with open(log_path, "w") as log:
        print(text, file=log)
    if found:
        raise SystemExit(text)
    with open(out_txt, "w") as f:
        print(text, file=f)

