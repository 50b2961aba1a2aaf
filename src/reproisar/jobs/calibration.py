"""The calibration search as workflow jobs (a chain of stages, each a population job and batch jobs), in one job
(its candidates judged in parallel processes: the replay), and its outputs."""

from __future__ import annotations

import contextlib
import multiprocessing
import os
import sys
from pathlib import Path
from typing import Any, Mapping

import pandas as pd
import yaml

from ..output import io
from ..study import calibration as K
from ..study.claims import CHECKS

#: the BLAS thread counts Snakemake sets to a job's ``threads`` (snakemake.shell). The AO's numbers depend on
#: them (a summation order; a candidate's margins moved by 1e-4 between 1 and 2 threads), and the search's
#: batch jobs run with one thread, so the replay's worker processes get one too.
BLAS_THREAD_VARIABLES = ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS", "GOTO_NUM_THREADS",
                         "VECLIB_MAXIMUM_THREADS", "NUMEXPR_NUM_THREADS")


@contextlib.contextmanager
def one_blas_thread():
    """Within it, processes started (``spawn``) see one BLAS thread, as a batch job does; restored after."""
    old = {k: os.environ.get(k) for k in BLAS_THREAD_VARIABLES}
    os.environ.update({k: "1" for k in BLAS_THREAD_VARIABLES})
    try:
        yield
    finally:
        for k, v in old.items():
            if v is None:
                os.environ.pop(k, None)
            else:
                os.environ[k] = v


def run_search(cfg: Mapping[str, Any], workers: int, candidates_csv, compatibility_csv, set_yaml,
               log_path) -> pd.DataFrame:
    """Search (see :mod:`reproisar.study.calibration`) in ``workers`` processes of one BLAS thread each (as the
    chain's batch jobs), then :func:`write_outputs`."""
    with open(log_path, "w") as log:
        progress = _progress(log)
        ctx = multiprocessing.get_context("spawn")  # no state shared with the parent beyond the arguments
        with one_blas_thread(), ctx.Pool(max(1, workers)) as pool:
            df = K.search(cfg, pool.imap, progress)
    write_outputs(cfg, df, candidates_csv, compatibility_csv, set_yaml)
    return df


def batch_size(cfg: Mapping[str, Any]) -> int:
    """Candidates per evaluation job: ``calibration.batch_size``, 7 when the config does not say."""
    return int(cfg["calibration"].get("batch_size", 7))


def stage_batches(cfg: Mapping[str, Any], folder) -> list[list[str]]:
    """Each stage's batch files under ``folder`` (``stage_<k>/batch_<b>.csv``, ``calibration.batch_size``
    candidates each): the workflow's chain of search jobs."""
    size = batch_size(cfg)
    return [[f"{folder}/stage_{k}/batch_{b}.csv" for b in range(-(-n // size))]
            for k, (_, n) in enumerate(K.stages(cfg))]


def read_candidates(batch_csvs) -> pd.DataFrame:
    """The candidates of ``batch_csvs`` in order (each file's checksum checked first)."""
    if not batch_csvs:
        return pd.DataFrame()
    frames = [io.read_table(p) for p in batch_csvs]
    df = pd.concat(frames, ignore_index=True)
    df["error"] = df["error"].astype(object).where(df["error"].notna(), "")
    return df


def write_population(cfg: Mapping[str, Any], stage: int, batch_csvs, out_csv) -> pd.DataFrame:
    """The points of stage ``stage`` from the candidates of the stages before it (:func:`K.population`)."""
    before = read_candidates(batch_csvs)
    points = K.population(cfg, stage, before)
    df = pd.DataFrame(points, columns=[f"u_{d.name}" for d in K.dimensions(cfg)])
    df.insert(0, "stage", K.stages(cfg)[stage][0])
    df.insert(0, "candidate", range(len(before), len(before) + len(points)))
    return io.write_table(df, out_csv)


def run_batch(cfg: Mapping[str, Any], population_csv, batch: int, out_csv, log_path) -> pd.DataFrame:
    """Judge batch ``batch`` of a stage's points (``calibration.batch_size`` of them), in this process."""
    pop = io.read_table(population_csv)
    size = batch_size(cfg)
    part = pop.iloc[batch * size:(batch + 1) * size]
    if part.empty:
        raise ValueError(f"calibration: {population_csv} has no batch {batch} of {size} points")
    cols = [f"u_{d.name}" for d in K.dimensions(cfg)]
    with open(log_path, "w") as log:
        rows = K.evaluate_points(cfg, part[cols].to_numpy(float), int(part.candidate.iloc[0]),
                                 str(part.stage.iloc[0]), progress=_progress(log))
    return io.write_table(pd.DataFrame(rows), out_csv)


def _progress(log):
    def say(row):
        print(f"candidate {row['candidate']:3d} ({row['stage']}): {row['reproduced']} of {len(CHECKS)} claims, "
              f"margin score {row['margin_score']:+.3f}, departure {row['departure']:.3f}, {row['wall_s']:.1f} s"
              + (f"; {row['error']}" if row["error"] else ""), file=log, flush=True)
    return say


def gather(cfg: Mapping[str, Any], batch_csvs, candidates_csv, compatibility_csv, set_yaml,
           pruning_csv=None, log_path=None) -> pd.DataFrame:
    """Every stage's candidates, the best's departures pruned (:func:`K.prune`, when ``pruning_csv`` is
    given), then :func:`write_outputs`."""
    df = read_candidates(batch_csvs)
    if df.candidate.tolist() != list(range(len(df))):
        raise ValueError("calibration: the batch files do not hold candidates 0, 1, ... in order")
    kept = steps = None
    if pruning_csv is not None:
        with open(log_path or "/dev/null", "w") as log:
            def say(step):
                print(f"reset {step['dimension']} ({step['best_value']:.6g} -> {step['link_budget_value']:.6g}): "
                      + ("kept reset" if step["reset"] else f"changes {step['verdicts_changed']}")
                      + f", {step['wall_s']:.1f} s", file=log, flush=True)
            kept, steps = K.prune(cfg, K.rank(K.searched(df)).iloc[0], say)
        io.write_table(steps, pruning_csv, checksum=False)
    write_outputs(cfg, df, candidates_csv, compatibility_csv, set_yaml, kept, steps)
    return df


def write_outputs(cfg: Mapping[str, Any], df: pd.DataFrame, candidates_csv, compatibility_csv, set_yaml,
                  kept: list[str] | None = None, pruning: pd.DataFrame | None = None) -> None:
    """Every candidate, the pairwise compatibility of the claims, and the best candidate as a scenario-set
    file with its reasons and what the search found beside it (the required departures included); with
    ``kept`` (:func:`K.prune`), the set departs only in those dimensions, and ``pruning`` says why."""
    io.write_table(df, candidates_csv, checksum=False)  # committed to config/: the replay checks it instead
    robust = K.robustness(df)
    df = K.searched(df)
    most, both, never = K.compatibility(df)
    io.write_table(both.reset_index(names="claim"), compatibility_csv, checksum=False)
    need = K.required_departures(df, cfg)
    findings = {"candidates": len(df), "most_claims_at_once": most,
                "never_together": [f"{a} / {b}" for a, b in never],
                "never_reproduced": [c for c in CHECKS if not (df[f"verdict_{c}"] == "reproduced").any()],
                "link_budget_max_gap_to_bound_rel": float(f"{df.max_gap_to_bound_rel.iloc[0]:.4g}"),
                # how many seeded neighbours of the best (config calibration.robustness) keep every verdict
                "robustness": {**robust, "radius": float(cfg["calibration"].get("robustness", {}).get("radius", 0))},
                # the compatibility table: for each claim, in how many candidates it holds together with each
                # claim (in the order of CHECKS; the diagonal: how often it holds at all)
                "held_together": {a: [int(round(both.loc[b, a] * len(df))) for b in CHECKS] for a in CHECKS},
                # for each claim the best does not reproduce: the nearest candidate where it holds
                "required_departures": [
                    {"claim_id": r.claim_id, "holds_in": int(r.holds_in), "changes": r.changes,
                     "user_snr_best_db": float(f"{r.user_snr_best_db:.4g}"),
                     "user_snr_there_db": None if pd.isna(r.user_snr_there_db) else float(f"{r.user_snr_there_db:.4g}")}
                    for r in need.itertuples()]}
    if pruning is not None:
        # each departure of the best reset to the link-budget value in turn, kept reset if no verdict changed
        findings["pruned"] = [{"dimension": r.dimension, "reset": bool(r.reset),
                               "verdicts_changed": r.verdicts_changed or "none"} for r in pruning.itertuples()]
    write_set(cfg, K.rank(df).iloc[0], set_yaml, findings, kept)


class _Dumper(yaml.SafeDumper):
    """Safe YAML with every list of numbers on one line (the grids and the compatibility table)."""


_Dumper.add_representer(list, lambda d, xs: d.represent_sequence(
    "tag:yaml.org,2002:seq", xs, flow_style=all(isinstance(x, (int, float)) for x in xs)))


def write_set(cfg: Mapping[str, Any], row: pd.Series, path, findings: Mapping[str, Any] | None = None,
              kept: list[str] | None = None) -> dict:
    """The best candidate as the ``physical`` scenario set (``config/physical.yaml``): each departure with its
    value, the link-budget value and the reason of its range (only the ``kept`` ones, if given)."""
    dims = [d for d in K.dimensions(cfg) if kept is None or d.name in kept]
    scenario = {}
    for d in dims:
        v = float(row[d.name])
        scenario[d.name] = {"value": float(f"{v:.6g}"), "provenance": "assumed",
                            "source": f"calibration candidate {int(row['candidate'])} (link-budget value "
                                      f"{cfg['scenario'].get(d.name, 'default')!s}); range {d.lo:g}..{d.hi:g}: "
                                      f"{d.reason}"}
    out = {"description": (f"physical scenario set: the search's best candidate in the physically consistent space "
                           f"({int(row['reproduced'])} of "
                           f"{len(CHECKS)} claims reproduced; seed {cfg['calibration']['seed']}); generated by "
                           "snakemake -c2 calibrate, do not edit by hand"),
           "scenario": scenario,
           # what the search found beside this candidate (read by REPRODUCTION.md; not a setting)
           "search_findings": {"best_candidate": int(row["candidate"]), "best_reproduced": int(row["reproduced"]),
                               "best_max_gap_to_bound_rel": float(f"{row['max_gap_to_bound_rel']:.4g}"),
                               **(findings or {})}}
    Path(path).write_text(yaml.dump(out, Dumper=_Dumper, sort_keys=False, allow_unicode=True, width=120))
    return out


def replay(cfg: Mapping[str, Any], workers: int, committed_csv, out_csv, log_path) -> int:
    """The search's first generation again (``generations: 0``, no neighbourhood), written to ``out_csv`` and
    compared with the first rows of the committed candidates: 0 if every candidate point, verdict and margin
    agrees (margins to 1e-9 relative), else 1 naming the first difference. A quick reproducibility check of
    the committed search (CI runs it; the full search is ``snakemake -c2 calibrate``)."""
    import numpy as np

    short = {**cfg, "calibration": {**cfg["calibration"], "generations": 0, "robustness": {"neighbours": 0,
                                                                                            "radius": 0.01}}}
    df = run_search(short, workers, out_csv, Path(out_csv).with_suffix(".compat.csv"),
                    Path(out_csv).with_suffix(".yaml"), log_path)
    ref = pd.read_csv(committed_csv, keep_default_na=False, na_values=[""]).head(len(df))
    problems = []
    for col in [c for c in df if c.startswith(("u_", "verdict_", "margin_")) or c in ("candidate", "stage")]:
        a, b = df[col].to_numpy(), ref[col].to_numpy() if col in ref else None
        if b is None:
            problems.append(f"{col}: not in {committed_csv}")
        elif col.startswith(("u_", "margin_")):
            same = np.isclose(a.astype(float), b.astype(float), rtol=1e-9, atol=1e-12, equal_nan=True)
            if not same.all():
                problems.append(f"{col}: differs (first at candidate {int(np.argmax(~same))})")
        elif not (a.astype(str) == b.astype(str)).all():
            problems.append(f"{col}: differs")
    with open(log_path, "a") as log:
        print("\n".join(problems) or f"the first {len(df)} candidates of {committed_csv} reproduced", file=log)
    print("\n".join(problems) or f"the first {len(df)} candidates of {committed_csv} reproduced from the seed",
          file=sys.stderr if problems else sys.stdout)
    return 1 if problems else 0


def main_check(generated, committed) -> int:
    """0 if the search reproduced the committed ``config/physical.yaml``, else 1 with the difference."""
    a, b = Path(generated).read_text(), Path(committed).read_text() if Path(committed).is_file() else ""
    if a == b:
        print(f"{committed} reproduced from its seed")
        return 0
    print(f"{committed} differs from what the search found ({generated}); copy it over to adopt it (and "
          "results/calibration/candidates.csv to config/physical_candidates.csv and "
          "results/calibration/pruning.csv to config/physical_pruning.csv)", file=sys.stderr)
    return 1


def write_report(cfg: Mapping[str, Any], candidates_csv, compatibility_csv, figure_png, out_md,
                 pruning_csv=None) -> str:
    """The calibration figure and CALIBRATION.md, from the saved candidates only."""
    from ..output.plotting import calibration_map
    from ..output.search_report import calibration_markdown

    full, comp = pd.read_csv(candidates_csv, keep_default_na=False, na_values=[""]), pd.read_csv(compatibility_csv)
    df = K.searched(full)
    dims = K.dimensions(cfg)
    top = K.influence(df, dims)
    scale = {d.name: d.scale for d in dims}
    calibration_map(df, top[0], top[1], len(CHECKS), [figure_png], log_axes=[n for n in top[:2] if scale[n] == "log"])
    robust = {**K.robustness(full), "radius": cfg["calibration"].get("robustness", {}).get("radius")}
    pruning = pd.read_csv(pruning_csv, keep_default_na=False, na_values=[""]) if pruning_csv else None
    text = calibration_markdown(df, comp, dims, top, list(CHECKS), K.required_departures(df, cfg), robust, pruning)
    Path(out_md).write_text(text)
    return text
