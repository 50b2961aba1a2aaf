"""Command line: run one scenario without the workflow.

    python -m reproisar                       # the default scenario
    python -m reproisar my_scenario.yaml      # overrides from a YAML file
    python -m reproisar --set snr_min_db=5 --run-id snr5 --out results/runs
    python -m reproisar --show-defaults       # the parameter table with provenance, then exit

Prints the parameter table with provenance and one progress line per (P8)
solve, then writes results/runs/<run_id>/{slots.csv, history.csv,
scenario.json, summary.json} and recordings/<run_id>.rrd -- the same files
the workflow writes, through the same function (reproisar.jobs.runs.run_scenario).

Exit codes (one meaning each):
  0  a solution, verified against the original constraints C1-C9 (converged or iteration_cap)
  1  no solution: infeasible (with a closed-form certificate) or no_feasible_start (phase I's
     best violation is in summary.json)
  2  bad input: a parameter, option, file or run id was rejected before any solve
  3  solver failure (P8 never optimal) or an unexpected error; the traceback goes to
     <out>/<run_id>/error.log
"""

from __future__ import annotations

import argparse
import os
import re
import sys
import traceback
from pathlib import Path

from .core.errors import one_line
from .core.scenario import Scenario, ScenarioError, parse_assignment
from .core.status import EXIT_BAD_INPUT, EXIT_FAILURE, EXIT_OK, exit_code
from .solve.ao import AOOptions, check_problem_size
from .solve.trajectory import Errata

#: a run id names one folder: no path separator and no '..', and it fits a file name with its suffixes
RUN_ID_RE = re.compile(r"[A-Za-z0-9_.=+-]{1,200}")


def _parse_set(items: list[str]) -> dict[str, float]:
    """The ``--set`` overrides; a parameter set twice is refused (which one was meant cannot be known)."""
    out: dict[str, float] = {}
    for item in items:
        name, value = parse_assignment(item)
        if name in out:
            raise ScenarioError(f"--set {name} given twice ({name}={out[name]:g} and {item}); give it once")
        out[name] = value
    return out


def _check_run_id(rid: str) -> str:
    if not RUN_ID_RE.fullmatch(rid) or rid in (".", ".."):
        raise ValueError(f"--run-id {rid[:80]!r}{'...' if len(rid) > 80 else ''} must be a plain name of 1 to 200 "
                         "letters, digits and . _ = + - (no path separator, no '..')")
    return rid


def _io_message(exc: OSError) -> str:
    """One line for a file-system fault: the file and the system's reason."""
    name = exc.filename if exc.filename is not None else "an output file"
    return f"cannot write {name}: {exc.strerror or type(exc).__name__}"


def _check_writable(folder: Path) -> None:
    """Create ``folder`` and write a probe file in it (OSError if it is a file, read-only, full, ...)."""
    folder.mkdir(parents=True, exist_ok=True)
    if not folder.is_dir():
        raise NotADirectoryError(20, "not a folder", str(folder))
    probe = folder / f".write-probe-{os.getpid()}"
    try:
        with open(probe, "wb") as fh:
            fh.write(b"0" * 4096)
            fh.flush()
            os.fsync(fh.fileno())
    finally:
        probe.unlink(missing_ok=True)


def _write_log(path: Path, text: str) -> str:
    """Write the traceback log; say where it went, or that it could not be written."""
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(text)
        return f"traceback in {path}"
    except OSError as exc:
        return f"the traceback could not be written: {_io_message(exc)}"


class _Parser(argparse.ArgumentParser):
    def error(self, message):  # one line, exit code 2 (bad input), as for every other bad input
        print(f"error: {message} (see reproisar --help)", file=sys.stderr)
        sys.exit(EXIT_BAD_INPUT)


def main(argv: list[str] | None = None) -> int:
    ap = _Parser(prog="reproisar", description=__doc__.split("\n\n")[0],
                                 epilog="exit codes: " + "; ".join(
                                     f"{c} {m}" for c, m in ((0, "verified solution"), (1, "no solution (infeasible "
                                                             "or no feasible start, with evidence)"),
                                                            (2, "bad input"), (3, "solver failure or unexpected "
                                                             "error (traceback in <out>/<run_id>/error.log)"))),
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("scenario", nargs="?", help="YAML file with scenario overrides (default: the defaults)")
    ap.add_argument("--set", action="append", default=[], metavar="NAME=VALUE", help="override one parameter")
    ap.add_argument("--run-id", default=None, help="name of the run (default: the YAML file's stem or 'default')")
    ap.add_argument("--out", default="results/runs", help="parent folder of the run folder [results/runs]")
    ap.add_argument("--recordings", default="recordings", help="folder of the .rrd recording [recordings]")
    ap.add_argument("--no-recording", action="store_true", help="do not write the rerun recording")
    ap.add_argument("--tol", type=float, default=1e-6, help="AO stopping tolerance ξ, in (0, 0.1] [1e-6]")
    ap.add_argument("--max-iter", type=int, default=50, help="AO iteration cap, in [1, 10000] [50]")
    ap.add_argument("--paper-errata", action="store_true",
                    help="build P8 with all three errata in the paper's printed form")
    ap.add_argument("--show-defaults", action="store_true", help="print the parameter table and exit")
    args = ap.parse_args(argv)  # argparse itself exits with 2 on a malformed command line
    try:
        scn = Scenario.from_yaml(args.scenario) if args.scenario else Scenario()
        if args.set:
            scn = scn.replace(**_parse_set(args.set))
        errata = Errata("paper", "paper", "paper") if args.paper_errata else Errata()
        options = AOOptions(tol=args.tol, max_iter=args.max_iter, errata=errata)
        if args.show_defaults:
            print(scn.table())
            return EXIT_OK
        check_problem_size(scn, options)
        rid = _check_run_id(args.run_id if args.run_id is not None else
                            (Path(args.scenario).stem if args.scenario else "default"))
    except (ScenarioError, ValueError) as exc:
        print(f"error: {exc}", file=sys.stderr)
        return EXIT_BAD_INPUT
    rec = None if args.no_recording else Path(args.recordings) / f"{rid}.rrd"
    outdir = Path(args.out) / rid
    try:  # before any solve: an output folder that cannot be written is one line, not a lost run
        _check_writable(outdir)
        if rec is not None:
            _check_writable(rec.parent)
    except OSError as exc:
        print(f"error: {_io_message(exc)}", file=sys.stderr)
        return EXIT_FAILURE
    from .jobs.runs import run_scenario

    try:
        res = run_scenario(scn, options, outdir, rec, rid)
    except OSError as exc:  # a file-system fault while writing (disk full, ...): one line, exit 3
        print(f"error: {_io_message(exc)}; the run's outputs are incomplete", file=sys.stderr)
        return EXIT_FAILURE
    except Exception as exc:  # noqa: BLE001 - an unexpected error: one line here, the traceback in the log
        where = _write_log(outdir / "error.log", traceback.format_exc())
        print(f"error: unexpected {one_line(exc)} ({where})",
              file=sys.stderr)
        return EXIT_FAILURE
    print(f"wrote {outdir}/" + ("" if rec is None else f" and {rec} (open with: rerun {rec})"))
    code = exit_code(res.status)
    if code:
        print(f"{res.status}: {res.stop_reason}", file=sys.stderr)
    return code


if __name__ == "__main__":
    sys.exit(main())
