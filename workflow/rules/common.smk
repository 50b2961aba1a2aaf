# Config checks (once, before any job), the scenario sets and their run ids, the path patterns every rule
# writes (one layout for every set: results/<set>/, figures/<set>/, recordings/<set>/), library file lists
# and input functions.
import os
import sys


from reproisar.core.scenario import ScenarioError
from reproisar.core.yamlfile import load_yaml
from reproisar.solve.options import cache_memory_bytes
from reproisar.jobs import files
from reproisar.jobs import guard as guard_files
from reproisar.jobs.workflow_config import validated_workflow_config
from reproisar.jobs.figures import write_captions
from reproisar.output.figures import FIGURES
from reproisar.output.markdown import template_path
from reproisar.output.pages import pages, resolve_reads
from reproisar.study import config as C
from reproisar.study import scenario_sets as S
from reproisar.study.claims import CLAIM_TABLES, FUTURE_WORK
from reproisar.study.claims.future_work import OPTIONAL_TABLES
from reproisar.study.start_settings import ensemble_settings
from reproisar.study.tables import TABLES
from reproisar.study import study_folders
from reproisar.study.study_folders import rule_files as study_rule_files


def _bad_config(message):
    """Bad input: one line naming the key, the value and the allowed range, exit code 2, no job runs."""
    print(f"error: bad config: {' '.join(str(message).split())}", file=sys.stderr)
    sys.exit(2)


#: the package the jobs import must be this checkout's src/reproisar (or the copy REPROISAR_PACKAGE names: the
#: workflow tests edit a copy), else a job would run another checkout's code without a word
_PKG = Path(C.__file__).resolve().parents[1]
_OWN = Path(workflow.basedir).resolve() / "src" / "reproisar"
if _PKG != _OWN and os.environ.get("REPROISAR_PACKAGE", "") != str(_PKG):
    print(
        f"error: the imported reproisar is {_PKG}, not this checkout's {_OWN}: install this checkout "
        "(pip install -e .) or run the checkout the package belongs to",
        file=sys.stderr,
    )
    sys.exit(2)

try:
    for _f in workflow.configfiles:  # Snakemake's own YAML loading keeps the last of two equal keys silently
        load_yaml(_f)
    #: the validated config, the scenario sets, and set -> its validated config (its overrides on top of CFG)
    CFG, SETS, SET_CFG = validated_workflow_config(config, workflow.basedir)
except (C.ConfigError, ScenarioError) as exc:
    _bad_config(exc)

ROOTS = {s: S.roots(s) for s in SETS}
#: the AO's start ensemble (start_ensemble: in the config), the same for every set
ENSEMBLE = ensemble_settings(CFG)
#: the future-work claims each target judges: the default pipeline's, and the channel target's (their tables need
#: the optional extra, reproisar.study.claims.future_work.OPTIONAL_TABLES)
FUTURE_WORK_CLAIMS = {
    part: [c for c, r in FUTURE_WORK.items() if (r.table in OPTIONAL_TABLES) == (part == "channel")]
    for part in ("default", "channel")
}
#: scenario set -> the runs of its claims' tables (each solved from every start of the ensemble)
CLAIM_RUNS = {s: sorted({r for t in CLAIM_TABLES for r in TABLES[t].run_ids(SET_CFG[s])}) for s in SETS}
#: the same layout as path patterns over the {scenario_set} wildcard (the rules' inputs and outputs)
P = S.roots("{scenario_set}")
RUN_IDS = {s: C.all_run_ids(SET_CFG[s]) for s in SETS}
#: scenario set -> sweep -> its run ids (one AO job per sweep, workflow/rules/runs.smk)
BATCHES = {s: C.run_batches(SET_CFG[s]) for s in SETS}
#: scenario set -> run id -> its sweep (whose job writes the run, and whose manifest lists it)
SWEEP_OF = {s: {r: b for b, ids in BATCHES[s].items() for r in ids} for s in SETS}
ERRATA = CFG["errata_variants"]
#: the claim map's settings (workflow/rules/maps.smk), empty in a config without a map: then no map job, and
#: REPRODUCTION.md has no map section
MAPS = CFG["maps"]
#: the map's committed record, from which the default target builds what the map says
MAP_RECORD = "config/map_points.csv"
#: the study pages of the report (report/<page>.md): the map's (rule map_page) only when the config has a map
#: the report's pages, each registered beside its context builder (reproisar.output.pages)
PAGES = pages()
STUDY_PAGES = [p for p, spec in PAGES.items() if spec.study and (p != "maps" or MAPS)]
#: the pages rule report_page renders (the map's has its own rule)
RENDERED_PAGES = [p for p, spec in PAGES.items() if spec.context is not None]


wildcard_constraints:
    scenario_set="|".join(SETS),
    run_id=r"[^/]+",
    step=r"\d+",
    batch=r"\d+",
    sweep="|".join(sorted({b for s in SETS for b in BATCHES[s]})),
    round=r"\d+",
    job=r"\d+",


SCRIPTS = Path(workflow.basedir) / "workflow" / "scripts"


def _package_path(p):
    """A package file as an input of a rule, relative to the working directory when the package lies inside it (a
    checkout's src/), so that a built tree moved with its package has nothing to do; absolute otherwise (a
    package installed elsewhere stays where it is)."""
    return os.path.relpath(p) if Path(p).resolve().is_relative_to(Path.cwd().resolve()) else str(p)


def lib(script):
    """The library modules a workflow script can execute (its import closure, reproisar.jobs.files): a rule's first
    input, so that editing a module reruns exactly the rules that can run it. ``script``: a name in workflow/scripts,
    or the path of a study's script (studies/<name>/scripts/)."""
    return [_package_path(p) for p in files.script_files(script if isinstance(script, Path) else SCRIPTS / script)]


RUN_FILES = ("summary.json", "slots.csv", "history.csv", "scenario.json")
#: True under `snakemake -n`: then parsing the workflow changes no file (it only says what a real run would do)
DRYRUN = bool(getattr(getattr(workflow, "output_settings", None), "dryrun", False))
#: the options under which Snakemake parses the workflow but executes no job: then the guard (guard.smk) changes
#: no file either
NOT_EXECUTING = (
    "--lint",
    "--report",
    "--dag",
    "--d3dag",
    "--rulegraph",
    "--filegraph",
    "--unlock",
    "--list",
    "--list-target-rules",
    "--summary",
    "--detailed-summary",
    "--list-changes",
    "--touch",
    "--cleanup-metadata",
    "--cleanup-shadow",
    "--list-untracked",
    "--delete-all-output",
    "--delete-temp-output",
    "--print-compilation",
    "--archive",
    "--containerize",
    "--export-cwl",
    "--generate-unit-tests",
    "--lc",
    "--li",
    "--lp",
    "--list-code-changes",
    "--list-input-changes",
    "--list-params-changes",
)
SHORT_NOT_EXECUTING = "nltSD"  # -n, -l, -t, -S, -D
#: True when this invocation is about to execute jobs: the main process, not a dry run, none of NOT_EXECUTING
EXECUTES = (
    workflow.is_main_process
    and not DRYRUN
    and not any(a.split("=")[0] in NOT_EXECUTING for a in sys.argv[1:])
    and not any(
        a[:1] == "-" and a[1:2].isalpha() and a[1:].isalpha() and set(a[1:]) & set(SHORT_NOT_EXECUTING)
        for a in sys.argv[1:]
    )
)
#: the report caption of each figure, written from its FigureSpec (the one home of captions); not under -n
CAPTIONS = write_captions(Path(".snakemake") / "report_captions", write=not DRYRUN)


def run_files(run_ids, root):
    """Every file of the given runs under ``root`` (the errata's, which one job writes as declared outputs)."""
    return [f"{root}/{r}/{f}" for r in run_ids for f in RUN_FILES]


def sweep_manifests(s, run_ids):
    """The manifests of the sweeps of set ``s`` that write ``run_ids`` (the ao_runs jobs' outputs, in sweep order);
    what a rule reading those runs takes as its input, since a sweep's job declares its manifest alone."""
    sweeps = {SWEEP_OF[s][r] for r in run_ids}
    return [f"{ROOTS[s]['sweeps']}/{b}.json" for b in BATCHES[s] if b in sweeps]


def run_manifest(run_id):
    """An input function: the manifest of the sweep of the rule's set that writes run ``run_id`` (a run id, or
    None for the rule's ``{run_id}`` wildcard)."""
    return lambda w: sweep_manifests(w.scenario_set, [run_id or w.run_id])


def run_dir(run_id):
    """A param function: the folder of run ``run_id`` of the rule's set (None: the ``{run_id}`` wildcard's)."""
    return lambda w: f"{ROOTS[w.scenario_set]['runs']}/{run_id or w.run_id}"


def job_config(*sections, scenario_set=None, **narrowed):
    """The config sections a job reads, as its one ``cfg`` param: the script passes it to the library and reads
    no other config (no workflow script reads ``snakemake.config``), and a change to any of them, and only to
    them, reruns the job. ``scenario_set``: that set's validated config (its scenario and grids), else the
    workflow's; ``narrowed``: a section replaced by the part the job reads."""
    cfg = SET_CFG[scenario_set] if scenario_set else CFG
    return {**{k: cfg[k] for k in sections}, **narrowed}


def set_job_config(*sections):
    """:func:`job_config` of the rule's ``{scenario_set}``, as an input function."""
    return lambda wildcards: job_config(*sections, scenario_set=wildcards.scenario_set)


def table_runs(s):
    """The runs the figure tables of scenario set ``s`` aggregate."""
    return sorted({r for t in TABLES.values() for r in t.run_ids(SET_CFG[s])})


def table_inputs(wildcards):
    """The manifests of the runs the tables of one set aggregate (each run's files and recording)."""
    return {"runs": sweep_manifests(wildcards.scenario_set, table_runs(wildcards.scenario_set))}


def table_recordings(wildcards):
    """The recordings of the runs the tables of one set aggregate (a param: the tables job reads each back)."""
    r = ROOTS[wildcards.scenario_set]
    return [f"{r['recordings']}/{rid}.rrd" for rid in table_runs(wildcards.scenario_set)]


def start_root(s, start):
    """Where scenario set ``s``'s claim runs solved from the ensemble's ``start`` go (one folder per run)."""
    return f"{ROOTS[s]['starts']}/{start}"


def ensemble_inputs(wildcards):
    """The manifests of one set's runs from every start of the ensemble (the documented start's are the set's own
    runs)."""
    s = wildcards.scenario_set
    return {"documented": sweep_manifests(s, CLAIM_RUNS[s]), "starts": ROOTS[s]["starts_manifest"]}


def future_work_tables(part, scenario_set):
    """Table name -> path of the study tables one set's future-work claims of ``part`` are judged on."""
    return {
        FUTURE_WORK[c].table: f"results/{scenario_set}/{FUTURE_WORK[c].table}.csv" for c in FUTURE_WORK_CLAIMS[part]
    }


#: each study folder's per-set targets: its rules.smk appends a function of the set (reproisar.studies)
STUDY_SET_TARGETS = []


def set_targets(s):
    """Every output of scenario set ``s``."""
    r = ROOTS[s]
    return (
        expand(f"{r['figures']}/{{fig}}.{{ext}}", fig=FIGURES, ext=("png", "pdf"))
        + expand(f"{r['tables']}/{{table}}.csv", table=TABLES)
        + sweep_manifests(s, RUN_IDS[s])
        + [r["starts_manifest"]]
        + [r["check"], r["claims"]]
        + expand(f"{r['verdicts']}/{{fig}}.html", fig=FIGURES)
        + [r["ensemble"], r["start_runs"], r["ensemble_recording"]]
        + [f for targets in STUDY_SET_TARGETS for f in targets(s)]
    )


#: the two parts REPRODUCTION.md is concatenated from (rule reproduction)
REPORT_PARTS = list(guard_files.REPORT_PARTS)
#: the committed outputs of the studies this invocation names (a study's target, such as beyond, or one of its
#: outputs): only then does the guard check them, as the default target does not rebuild them
STUDY_OUTPUTS_ASKED = study_folders.asked_outputs(sys.argv[1:])
#: True when this invocation draws or adopts a claim map (which needs no committed record yet)
MAP_DRAWING = guard_files.map_drawing(sys.argv[1:])


def checked_outputs():
    """Every output this invocation's targets write with its checksum beside it (reproisar.jobs.guard.checked_files)."""
    return guard_files.checked_files({s: ROOTS[s] for s in SETS}, STUDY_PAGES, bool(MAPS), STUDY_OUTPUTS_ASKED)


def batch_mem_mb(s, run_ids):
    """Memory to request for one sweep's AO runs of set ``s`` [MB]: the largest run's estimate plus what the
    process's other compiled problems can hold (reproisar.solve.options; the runs are solved in turn)."""
    cfg = SET_CFG[s]
    peak = max(C.check_problem_size(C.scenario_for(cfg, r), C.ao_options(cfg)) for r in run_ids)
    return 1 + int(peak + cache_memory_bytes()) // 2**20


# the claim map's jobs (workflow/rules/maps.smk)
from reproisar.jobs.map_summary import TABLE_NAMES as MAP_TABLES
from reproisar.study.maps import n_batches

MAP_BATCHES = list(range(n_batches(MAPS))) if MAPS else []
MAP_JOBS = list(range(int(MAPS["jobs"]))) if MAPS else []
MAP_ROUNDS = list(range(int(MAPS["refine"]["steps"]))) if MAPS else []
MAP_ROBUST_ROUNDS = list(range(int(MAPS["robustness"]["rounds"]))) if MAPS else []
#: what a map job reads (its one param): the link-budget scenario, the grids, the AO options, the box, the map
MAP_CFG = {k: CFG[k] for k in ("scenario", "figures", "ao", "box", "maps", "start_ensemble")}
#: the scenario sets chosen from the map and their overrides files (physical, and free_space when built)
MAP_SETS = {
    s: os.path.relpath(S.overrides_path(CFG, s, workflow.basedir))
    for s in ("physical", "free_space")
    if s in SETS and MAPS
}


def map_robust_before(wildcards):
    """Every job of the robustness rounds before this one (the candidates measured so far)."""
    return [f"results/maps/robust/round_{r}_job_{j}.csv" for r in range(int(wildcards.round)) for j in MAP_JOBS]


def map_rounds_before(wildcards):
    """Every job of the refinement rounds before this one (the bisection's state so far)."""
    return [f"results/maps/refine/round_{r}_job_{j}.csv" for r in range(int(wildcards.round)) for j in MAP_JOBS]


def template(name):
    """A report template of the package (output/templates/<name>, or a study folder's): an input of the rule that
    renders it, so that editing it reruns only that page."""
    return _package_path(template_path(name))


def page_inputs(wildcards):
    """A page's inputs: the library it runs, its template (and the shared macros) and the files it reads."""
    return {
        "lib": lib("report_page.py"),
        "template": [template(f"{wildcards.page}.md.j2"), template("macros.md.j2")],
        **resolve_reads(PAGES[wildcards.page].reads, ROOTS),
    }


def page_params(wildcards):
    """What a page's builder reads from the config: the sets in order (with their scenario overrides), the study
    pages the summary links to, the default scenario."""
    return {
        "sets": {s: dict(SET_CFG[s]["scenario"]) for s in SETS},
        "pages": STUDY_PAGES,
        "scenario": dict(CFG["scenario"]),
    }
