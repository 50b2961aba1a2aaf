"""The guard as one call: before Snakemake builds its DAG, every run folder, image and table of the built tree
whose files disagree with their checksums (truncated, edited) is invalidated, so that this invocation rebuilds
it (``workflow/rules/guard.smk`` calls :func:`guard`; ``benchmarks/bench_guard.py`` times it on a built tree).
Its own module, imported by no workflow script, so that editing it reruns no job."""

from __future__ import annotations

from pathlib import Path
from typing import Any, Mapping, Sequence

from ..output import io
from ..study import config as C
from ..study import scenario_sets as S
from ..study import study_folders
from . import verify

#: the two parts REPRODUCTION.md is concatenated from (rule ``reproduction``)
REPORT_PARTS = ("results/report/summary.md", "results/report/figures.md")


def map_drawing(argv: Sequence[str]) -> bool:
    """Whether a Snakemake command line draws or adopts a claim map (which needs no committed record yet)."""
    return any(a in ("maps", "map_adopt") or a.startswith("results/maps/points") for a in argv)


def checked_files(set_roots: Mapping[str, Mapping[str, str]], study_pages: Sequence[str], maps: bool,
                  asked: Sequence[str] = ()) -> list[str]:
    """Every output an invocation's targets write with its checksum beside it, which the guard checks: the
    committed ones (every set's figures, the map's figures and page when the config has a map, the report's study
    pages, REPRODUCTION.md, and ``asked``: the committed outputs of the studies the invocation names,
    :func:`reproisar.study.study_folders.asked_outputs`), the parts of REPRODUCTION.md and each set's verdict
    pages. ``set_roots``: set -> its roots (:func:`reproisar.study.scenario_sets.roots`)."""
    from ..output.figures import FIGURES

    ext = ("png", "pdf")
    per_set = [*FIGURES, *study_folders.set_figures()]
    figs = [f"{r['figures']}/{f}.{e}" for r in set_roots.values() for f in per_set for e in ext]
    map_figs = [f"figures/maps/{f}.{e}" for f in ("verdict_count", "boundaries") for e in ext] if maps else []
    verdicts = [f"{r['verdicts']}/{f}.html" for r in set_roots.values() for f in FIGURES]
    return [*figs, *map_figs, *(f"report/{p}.md" for p in study_pages), "REPRODUCTION.md", *asked,
            *REPORT_PARTS, *verdicts]


def check_map_sets(record: str, set_yamls: Mapping[str, Any], seed: int) -> None:
    """Every scenario set chosen from the claim map (``set_yamls``: set -> its overrides file) is exactly the point
    of the committed ``record`` that it names (:func:`reproisar.study.map_findings.set_file_problem`), else
    :class:`~reproisar.jobs.verify.GuardError` in one line naming the file, the key and both values."""
    from ..core.yamlfile import load_yaml
    from ..study.map_findings import set_file_problem

    points = None
    for name, path in set_yamls.items():
        if points is None:
            try:
                points = io.read_table(record)
            except (io.RunOutputError, OSError, ValueError) as exc:
                raise verify.GuardError(f"{' '.join(str(exc).split())}") from None
        bad = set_file_problem(path, load_yaml(path), points, record, seed)
        if bad:
            raise verify.GuardError(f"scenario set {name}: {bad}")


def guard(set_cfgs: Mapping[str, Mapping[str, Any]], dry_run: bool, results: str = "results",
          records: Sequence[str] = (), map_sets: Mapping[str, Any] | None = None,
          map_seed: int | None = None, checked: Sequence[str] = (), records_missing_ok: bool = False,
          errata: Sequence[str] = ()) -> list[str]:
    """Invalidate what the tree of the scenario sets ``set_cfgs`` (set -> its validated config) holds corrupt,
    after checking that every folder the rebuilds write is writable (one line naming it otherwise, nothing
    deleted):

    - a run folder (of each set, and of the ``errata`` variants) whose files disagree with the checksums in its
      summary.json, or whose recording does not read back (the start ensemble's runs too, without recordings);
    - an AO job's manifest (a sweep's, the start ensemble's) that one of those runs invalidates, or that no longer
      says what its runs hold (:func:`~reproisar.jobs.verify.stale_manifests`): the job's one declared output;
    - a run's images: an edited or partial image file or a swapped recording reruns that run's imaging;
    - an edited table (its checksum, written beside it, differs), in every folder of ``results`` that holds a
      table, the run folders aside;
    - an output of ``checked`` written with its checksum beside it (the committed figures, report pages,
      REPRODUCTION.md and the studies' committed outputs, whose checksums are committed too; the parts of
      REPRODUCTION.md; the verdict pages) that is truncated or edited (its checksum differs, or is missing).

    ``records`` are committed tables that jobs read and no rule rebuilds (the claim map's record): one missing, or
    present and disagreeing with its checksum, is :class:`~reproisar.jobs.verify.GuardError` naming it, in every
    invocation, since a job reading it would fail (or none would ask for it); ``records_missing_ok``: an invocation
    that draws a new map, which needs no record yet.

    ``map_sets`` (set -> its overrides file, the sets chosen from the map) must each be exactly the point of the
    record (``records[0]``) it names, with the map's ``map_seed`` (:func:`check_map_sets`), in every invocation
    but one that draws or adopts a map (the workflow passes none then: map_adopt writes them from the new map).

    Under ``dry_run`` (Snakemake executes no job: -n, --lint, --report, --dag, --unlock, ...) it only names what
    a real run would rebuild and changes no file. Returns the lines it printed."""
    records = [p for p in records if Path(p).exists() or not records_missing_ok]
    for path in records:  # missing or edited: no rule rebuilds it (a job reading it would fail, or none asks)
        bad = io.table_problem(path)
        if bad:
            raise verify.GuardError(f"{bad}; a committed record no rule rebuilds: restore it (git checkout -- {path} "
                               f"{io.checksum_path(path)}); snakemake -c2 map_adopt rewrites both from a new map")
    if map_sets and records:
        check_map_sets(records[0], map_sets, map_seed)
    plans = []
    for s, cfg in set_cfgs.items():
        roots, ids, sweeps = S.roots(s), C.all_run_ids(cfg), C.run_batches(cfg)
        sweep_of = {r: sweep for sweep, rs in sweeps.items() for r in rs}
        writes = {f"{roots['runs']}/{r}": [*(f"{roots['runs']}/{q}" for q in sweeps[sweep_of[r]]),
                                           roots["runs"], roots["recordings"], roots["sweeps"]] for r in ids}
        bad = verify.corrupt_runs([f"{roots['runs']}/{r}" for r in ids],
                                  {f"{roots['runs']}/{r}": f"{roots['recordings']}/{r}.rrd" for r in ids},
                                  downstream=roots["check"], writes=writes)
        manifests = {f"{roots['sweeps']}/{sweep}.json": [f"{roots['runs']}/{r}" for r in rs]
                     for sweep, rs in sweeps.items()}
        plans += bad + verify.stale_manifests(manifests, [p.target for p in bad],
                                              None if any(p.target == roots["check"] for p in bad) else roots["check"])
        if cfg.get("start_ensemble"):  # the ensemble's runs: one job per set writes every other start's
            from ..study.start_ensemble import claim_run_ids
            from ..study.start_settings import ensemble_settings

            folders = [f"{roots['starts']}/{st.name}" for st in ensemble_settings(cfg).others]
            dirs = [f"{f}/{r}" for f in folders for r in claim_run_ids(cfg)]
            bad = verify.corrupt_runs(dirs, downstream=roots["ensemble"],
                                      writes={d: [*dirs, *folders, roots["starts"]] for d in dirs})
            plans += bad + verify.stale_manifests(
                {roots["starts_manifest"]: dirs}, [p.target for p in bad],
                None if any(p.target == roots["ensemble"] for p in bad) else roots["ensemble"])
    if errata:  # the errata runs: one job writes them, their recordings and their table
        runs = [f"{results}/errata/runs/{v}" for v in errata]
        plans += verify.corrupt_runs(runs, {d: f"recordings/errata/{Path(d).name}.rrd" for d in runs},
                                downstream=f"{results}/errata/errata_effects.csv",
                                writes={d: [*runs, f"{results}/errata/runs", "recordings/errata"] for d in runs})
    plans += study_folders.guard_plans(set_cfgs)  # each study's own files (the imaging's run images)
    plans += verify.edited_tables(verify.table_folders(results))
    plans += verify.damaged_committed(checked)
    return verify.apply_rebuilds(plans, dry_run)
