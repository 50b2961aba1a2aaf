"""rerun recordings of one AO run (``rerun recordings/<run_id>.rrd`` opens it).

Entities (positions in metres, world frame right-handed with z up):

========================================  ==================================================
``/world/haps/orbit``                     the full HAPs circle (static)
``/world/haps/sensing_arc``               p_1..p_N (static)
``/world/haps/position``                  p_n on the ``slot`` timeline
``/world/uav/trajectory``                 q_1..q_N of the final iterate (static)
``/world/uav/position``                   q_n on the ``slot`` timeline
``/world/beam/ground_track``              q_c^1..q_c^N (static)
``/world/beam/center``                    q_c^n on the ``slot`` timeline
``/world/beam/uav_ray``, ``haps_ray``     the two legs of the bistatic geometry per slot
``/world/ao/trajectory``                  every accepted AO iterate on the ``ao_iteration`` timeline
``/series/<name>``                        power_w, speed_mps, altitude_m, sar_snr_db,
                                          sar_snr_min_db (threshold), rate_mbps on ``slot``
``/series/ao/sum_rate_mbps``              the objective on the ``ao_iteration`` timeline
========================================  ==================================================

Every recording carries a default blueprint: the 3D scene beside the time
series. rerun stores positions as float32, so a read-back compares to ~1e-7
relative.
"""

from __future__ import annotations

import os
import warnings
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:  # annotations only: reading a recording back never imports the solver
    from ..solve.ao import AOResult

SERIES = ("power_w", "speed_mps", "altitude_m", "sar_snr_db", "sar_snr_min_db", "rate_mbps")


def _blueprint():
    import rerun.blueprint as rrb

    return rrb.Blueprint(
        rrb.Horizontal(
            rrb.Spatial3DView(origin="/world", name="HAPs-UAV geometry"),
            rrb.Vertical(
                rrb.TimeSeriesView(origin="/series/power_w", name="transmit power [W]"),
                rrb.TimeSeriesView(origin="/series/speed_mps", name="UAV speed [m/s]"),
                rrb.TimeSeriesView(origin="/series/altitude_m", name="UAV altitude [m]"),
                rrb.TimeSeriesView(contents=["/series/sar_snr_db", "/series/sar_snr_min_db"],
                                   name="SAR SNR and SNR_min [dB]"),
                rrb.TimeSeriesView(origin="/series/rate_mbps", name="user rate [Mbit/s]"),
                rrb.TimeSeriesView(origin="/series/ao", name="AO sum rate [Mbit/s]"),
            ),
            column_shares=[3, 2],
        ),
        collapse_panels=True,
    )


def write_recording(res: AOResult, path: str | Path, run_id: str, run_checksum: str | None = None) -> Path:
    """Write the recording of a feasible run to ``path`` (an infeasible run logs its reason only).

    ``run_checksum``: the run folder's ``summary_sha256``, logged at ``/run/summary_sha256`` so that a
    recording swapped for another run's (even one with as many slots) is caught by :func:`verify_recording`."""
    import rerun as rr

    final = Path(path)
    final.parent.mkdir(parents=True, exist_ok=True)
    path = final.with_name(f".{final.name}.tmp{os.getpid()}")  # renamed once it reads back complete
    try:  # a full disk, a failed read-back: no temporary file left behind
        rec = rr.RecordingStream("reproisar", recording_id=run_id)
        rec.save(str(path))
        rec.send_blueprint(_blueprint(), make_active=True, make_default=True)
        rec.log("/world", rr.ViewCoordinates.RIGHT_HAND_Z_UP, static=True)
        rec.log("/status", rr.TextDocument(f"run {run_id}: {res.status} -- {res.stop_reason}"), static=True)
        if run_checksum is not None:
            rec.log("/run/summary_sha256", rr.TextDocument(run_checksum), static=True)
        if res.uav_m is None:
            return _finish(rec, path, final, 0)
        scn = res.scenario
        theta = np.linspace(0, 2 * np.pi, 361)
        orbit = np.c_[scn.haps_radius_m * np.cos(theta), scn.haps_radius_m * np.sin(theta),
                      np.full_like(theta, scn.haps_altitude_m)]
        rec.log("/world/haps/orbit", rr.LineStrips3D([orbit], colors=[[220, 40, 40]]), static=True)
        rec.log("/world/haps/sensing_arc", rr.LineStrips3D([res.haps_m], colors=[[40, 80, 230]], radii=[8.0]),
                static=True)
        start = scn.uav_start_m
        rec.log("/world/uav/trajectory", rr.LineStrips3D([np.vstack([start, res.uav_m])], colors=[[30, 30, 30]]),
                static=True)
        rec.log("/world/uav/start", rr.Points3D([start], colors=[[0, 160, 0]], radii=[6.0]), static=True)
        rec.log("/world/beam/ground_track", rr.LineStrips3D([res.beam_m], colors=[[230, 30, 30]]), static=True)
        t = scn.slot_times_s
        snr_db = 10 * np.log10(res.sar_snr)
        values = {
            "power_w": res.power_w, "speed_mps": res.speed_mps, "altitude_m": res.uav_m[:, 2],
            "sar_snr_db": snr_db, "sar_snr_min_db": np.full(scn.n_slots, scn.snr_min_db),
            "rate_mbps": res.rate_bps / 1e6,
        }
        for n in range(scn.n_slots):
            rec.set_time("slot", sequence=n + 1)
            rec.set_time("time", duration=float(t[n]))
            rec.log("/world/haps/position", rr.Points3D([res.haps_m[n]], colors=[[40, 80, 230]], radii=[20.0]))
            rec.log("/world/uav/position", rr.Points3D([res.uav_m[n]], colors=[[0, 0, 0]], radii=[5.0]))
            rec.log("/world/beam/center", rr.Points3D([res.beam_m[n]], colors=[[230, 30, 30]], radii=[5.0]))
            rec.log("/world/beam/uav_ray", rr.LineStrips3D([[res.uav_m[n], res.beam_m[n]]], colors=[[250, 150, 0]]))
            rec.log("/world/beam/haps_ray", rr.LineStrips3D([[res.haps_m[n], res.beam_m[n]]], colors=[[120, 120, 250]]))
            for name, v in values.items():
                rec.log(f"/series/{name}", rr.Scalars(float(v[n])))
        rec.reset_time()
        for k, (q, obj) in enumerate(zip(res.iterates_m, res.objective_history_bps)):
            rec.set_time("ao_iteration", sequence=k)
            rec.log("/world/ao/trajectory", rr.LineStrips3D([np.vstack([start, q])], colors=[[120, 120, 120]]))
            rec.log("/series/ao/sum_rate_mbps", rr.Scalars(obj / 1e6))
        return _finish(rec, path, final, scn.n_slots)
    except BaseException:
        path.unlink(missing_ok=True)
        raise


class RecordingError(ValueError):
    """A recording is missing, empty or does not read back with the expected number of slots."""


def _finish(rec, tmp: Path, final: Path, n_slots: int) -> Path:
    rec.flush()
    rec.disconnect()
    verify_recording(tmp, n_slots)
    os.replace(tmp, final)
    return final


def verify_recording(path: str | Path, n_slots: int, summary_sha256: str | None = None) -> None:
    """Read ``path`` back: it must hold the run status and, for a solved run, ``n_slots`` slots of
    every per-slot series; with ``summary_sha256``, it must carry that run checksum (it is that run's
    recording). ``rerun rrd verify`` alone accepts a 0-byte file; this does not."""
    path = Path(path)
    if not path.is_file() or path.stat().st_size == 0:
        raise RecordingError(f"{path}: missing or empty recording")
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("error")  # e.g. 'no footer/manifest': a file cut short
            series = read_series(path)
            entities = _entities(path)
            carried = _text(path, "/run/summary_sha256") if summary_sha256 is not None else None
    except Exception as exc:  # noqa: BLE001 - any decoding failure means a corrupt file
        raise RecordingError(f"{path}: does not decode as a rerun recording ({type(exc).__name__}: {exc})") from None
    if "/status" not in entities:
        raise RecordingError(f"{path}: has no /status entry (truncated?)")
    if summary_sha256 is not None and carried != summary_sha256:
        got = f"{carried[:12]}..." if carried else "none"
        raise RecordingError(f"{path}: carries run checksum {got}, its run folder's summary.json "
                             f"{summary_sha256[:12]}...: another run's recording, or one from an older run")
    for name in ("power_w", "speed_mps", "altitude_m", "sar_snr_db", "rate_mbps") if n_slots else ():
        got = len(series.get(f"/series/{name}", ()))
        if got != n_slots:
            raise RecordingError(f"{path}: /series/{name} has {got} slots, expected {n_slots} (truncated?)")


def _text(path: str | Path, entity: str) -> str | None:
    """The text of a TextDocument entity, or None."""
    from rerun.chunk import RrdReader

    for chunk in RrdReader(str(path)).store().stream().to_chunks():
        if str(chunk.entity_path) == entity:
            for col, vals in chunk.to_record_batch().to_pydict().items():
                if col.endswith(":text"):
                    return str(vals[0][0])
    return None


def _entities(path: str | Path) -> set[str]:
    from rerun.chunk import RrdReader

    return {str(c.entity_path) for c in RrdReader(str(path)).store().stream().to_chunks()}


def read_series(path: str | Path) -> dict[str, np.ndarray]:
    """Decode every ``/series/...`` and position entity of a recording into arrays (by slot or iteration)."""
    from rerun.chunk import RrdReader

    out: dict[str, list] = {}
    index: dict[str, list] = {}
    for chunk in RrdReader(str(path)).store().stream().to_chunks():
        ent = str(chunk.entity_path)
        d = chunk.to_record_batch().to_pydict()
        for col, vals in d.items():
            if col.endswith(":scalars"):
                out.setdefault(ent, []).extend(v[0] for v in vals)
            elif col.endswith(":positions"):
                out.setdefault(ent, []).extend(v[0] for v in vals)
            elif col.endswith(":strips"):
                out.setdefault(ent, []).extend(v[0] for v in vals)
        for key in ("slot", "ao_iteration"):
            if key in d:
                index.setdefault(ent, []).extend(d[key])
    result = {}
    for ent, vals in out.items():
        if ent in index and len(index[ent]) == len(vals):
            order = np.argsort(index[ent], kind="stable")
            vals = [vals[i] for i in order]
        try:
            result[ent] = np.asarray(vals, dtype=float)
        except ValueError:  # ragged line strips
            result[ent] = vals
    return result


def _entity(run_id: str) -> str:
    """A run id as one entity-path part (rerun escapes '=' and '.'): ``p_max_w=30`` → ``p_max_w_30``."""
    return run_id.replace("=", "_").replace(".", "p").replace("-", "m")


def write_ensemble_recording(trajectories: dict[str, dict[str, np.ndarray]], best: dict[str, str], default_slots,
                             scenario, path: str | Path) -> Path:
    """The start ensemble of one scenario set as one recording: every run's trajectory from every start
    (``/ensemble/<run>/<start>``, static, grey; ``=`` in a run id written ``_``) and its best solution's
    (``/ensemble/<run>/best``, black), and the
    default run's best solution on the ``slot`` timeline (the ``/series/...`` of :func:`write_recording`).

    ``trajectories``: run id → start → (N, 3) positions [m] (a start without a solution left out); ``best``: run id
    → the start of its best solution; ``default_slots``: the default run's best slots table (slots.csv columns),
    or None when no start solved it; ``scenario``: the default run's scenario."""
    return write_trajectory_groups(trajectories, best, default_slots, scenario, path, "ensemble",
                                   "; ".join(f"{r}: best from {s}" for r, s in best.items())
                                   or "no run solved from any start")


def write_trajectory_groups(groups: dict[str, dict[str, np.ndarray]], best: dict[str, str], timeline_slots,
                            scenario, path: str | Path, root: str, status: str) -> Path:
    """Groups of trajectories as one recording: every member's trajectory (``/<root>/<group>/<member>``, static,
    grey; ``=`` in a group name written ``_``) and each group's ``best`` member's again (``/<root>/<group>/best``,
    black), the one-line ``status`` (``/status``) and one solution on the ``slot`` timeline (the ``/series/...`` of
    :func:`write_recording`), read back before it replaces ``path``.

    ``groups``: group → member → (N, 3) positions [m]; ``best``: group → its best member; ``timeline_slots``: the
    slots table (slots.csv columns) of the solution put on the timeline, or None; ``scenario``: its scenario (its
    SNR_min is drawn beside its SNR)."""
    import rerun as rr

    final = Path(path)
    final.parent.mkdir(parents=True, exist_ok=True)
    tmp = final.with_name(f".{final.name}.tmp{os.getpid()}")
    try:
        rec = rr.RecordingStream("reproisar", recording_id=f"{final.stem}_{final.parent.name}")
        rec.save(str(tmp))
        rec.log("/world", rr.ViewCoordinates.RIGHT_HAND_Z_UP, static=True)
        rec.log("/status", rr.TextDocument(status), static=True)
        for rid, by_start in groups.items():
            for s, q in by_start.items():
                rec.log(f"/{root}/{_entity(rid)}/{s}", rr.LineStrips3D([q], colors=[[150, 150, 150]]), static=True)
            if rid in best:
                rec.log(f"/{root}/{_entity(rid)}/best", rr.LineStrips3D([by_start[best[rid]]], colors=[[20, 20, 20]],
                                                                radii=[3.0]), static=True)
        n = 0
        if timeline_slots is not None and len(timeline_slots):
            d = timeline_slots
            values = {"power_w": d.power_w, "speed_mps": d.speed_mps, "altitude_m": d.z_m,
                      "sar_snr_db": d.sar_snr_db, "sar_snr_min_db": np.full(len(d), scenario.snr_min_db),
                      "rate_mbps": d.rate_bps / 1e6}
            for k in range(len(d)):
                rec.set_time("slot", sequence=k + 1)
                rec.log("/world/uav/position", rr.Points3D([[d.x_m.iloc[k], d.y_m.iloc[k], d.z_m.iloc[k]]],
                                                           colors=[[0, 0, 0]], radii=[5.0]))
                for name, v in values.items():
                    rec.log(f"/series/{name}", rr.Scalars(float(np.asarray(v)[k])))
            n = len(d)
        rec.flush()
        rec.disconnect()
        verify_recording(tmp, n)
        found = _entities(tmp)
        missing = sorted(f"/{root}/{_entity(r)}/best" for r in best if f"/{root}/{_entity(r)}/best" not in found)
        if missing:
            raise RecordingError(f"{final}: lacks {missing[:3]} (truncated?)")
        os.replace(tmp, final)
        return final
    except BaseException:
        tmp.unlink(missing_ok=True)
        raise
