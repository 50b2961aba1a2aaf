"""The paper's errata: one registry of what each says, what the code does, and the run that measures it.

:data:`ERRATA` lists every erratum (where, what is wrong, what the code does, and the
:class:`ErrataVariant` that measures it, if any); :data:`ERRATA_VARIANTS` the runs, each the
default scenario with the printed form selected. ``errata_variants`` in the workflow config
chooses which variants run; REPRODUCTION.md is written from both.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Mapping, Sequence

import pandas as pd

from .record import RunRecord


@dataclass(frozen=True)
class ErrataVariant:
    """One measured run: the scenario overrides and AO option changes that select a printed form."""

    name: str
    erratum: str  # the erratum it measures, in a few words ('-' for a reference run)
    what: str  # what the run does
    reference: str  # the variant it is compared against (itself for a reference)
    scenario: Mapping[str, float] = field(default_factory=dict)
    ao: Mapping[str, Any] = field(default_factory=dict)
    test: str = "-"  # the test that demonstrates the erratum


@dataclass(frozen=True)
class Erratum:
    """One erratum of the paper: where, what is wrong, what the code does, and its variant (if measured)."""

    where: str
    problem: str
    fix: str
    variant: str | None = None


ERRATA_VARIANTS: dict[str, ErrataVariant] = {v.name: v for v in (
    ErrataVariant("reference", "-", "default scenario, every erratum in its corrected form", "reference"),
    ErrataVariant("eq25_paper", "eq (25): g5·g6 for (g5+g6)² − g5² − g6²",
                  "C4 surrogate with the paper's right side √(Pζ) (asks SNR ≥ 4·SNR_min)", "reference",
                  ao={"errata": {"c4_form": "paper"}},
                  test="tests/test_trajectory.py::test_c4_surrogate_bounds_two_g5_g6"),
    ErrataVariant("eq28_paper", "eq (28): gradient of g5² without the factor 2",
                  "g̃5² from eq (28) as printed; candidates accepted without the feasibility safeguard", "reference",
                  ao={"errata": {"g5_gradient": "paper"}, "enforce_feasibility": False},
                  test="tests/test_trajectory.py::test_paper_eq28_gradient_breaks_the_lower_bound"),
    ErrataVariant("c5_reference_b20mhz", "-", "B = 20 MHz so that κ > 0 and C5 binds; corrected C5 restriction",
                  "c5_reference_b20mhz", scenario={"signal_bandwidth_hz": 20e6}),
    ErrataVariant("c5_paper_b20mhz", "C5: slacks t ≥ ‖p−q_c‖², u t ≥ H² leave C5 vacuous",
                  "B = 20 MHz; the paper's C̃5a-c; candidates accepted without the safeguard", "c5_reference_b20mhz",
                  scenario={"signal_bandwidth_hz": 20e6},
                  ao={"errata": {"c5_form": "paper"}, "enforce_feasibility": False},
                  test="tests/test_trajectory.py::test_paper_c5_slacks_accept_a_point_that_violates_c5"),
    ErrataVariant("tol_paper", "Algorithm 1: tolerance 1e-10", "the paper's stopping tolerance ξ ≤ 1e-10",
                  "reference", ao={"tol": 1e-10},
                  test="tests/test_ao.py::test_default_scenario_converges_monotonically_and_feasibly"),
    ErrataVariant("all_paper", "eqs (25), (28) and C5 together", "all three printed forms, no safeguard", "reference",
                  ao={"errata": {"c4_form": "paper", "c5_form": "paper", "g5_gradient": "paper"},
                      "enforce_feasibility": False}),
)}

ERRATA: tuple[Erratum, ...] = (
    Erratum("eq (25), Sec. III-B", "(g5+g6)² − g5² − g6² equals 2·g5·g6, not g5·g6: the C4 surrogate is off by 2",
            "right side 2√(P_t ζ); paper form `Errata(c4_form='paper')`", "eq25_paper"),
    Erratum("C̃5a–c, Sec. III-B", "t_n ≥ ‖p−q_c‖² with u_n t_n ≥ H² lets t_n grow: C5 is not enforced; squaring "
            "cos β ≥ κ is valid only for κ ≥ 0", "κ ≤ 0: omitted (holds always); κ > 0: affine restriction "
            "‖p−q_c‖²_lin ≥ H²/(1−κ²); paper form `Errata(c5_form='paper')`", "c5_paper_b20mhz"),
    Erratum("eq (28) / Appendix A", "the gradient of g5² lacks the factor 2 (Appendix A has it and writes tan η for "
            "tan α)", "factor 2; paper form `Errata(g5_gradient='paper')`", "eq28_paper"),
    Erratum("Prop. 1, case 1 and proof", "writes Σ P δ = E for E^s; mixes λ and λ̃", "E^s; one multiplier λ̃δ = 1/μ "
            "(KKT certificate in `power.kkt_certificate`)"),
    Erratum("Algorithm 1", "reuses δ as the tolerance 10⁻¹⁰, below interior-point accuracy", "`AOOptions.tol = 1e-6`",
            "tol_paper"),
    Erratum("Sec. III-B text", "'each iteration monotonically improves the objective' needs exact solves and fixed "
            "headings", "a candidate is accepted only if the solver returned a point (optimal or optimal_inaccurate), "
            "it is feasible for C1–C9 and not worse (trust region shrinks otherwise)"),
    Erratum("eq (3) vs eq (28)", "γ is one angle but indexed γ_n; with γ_n the flight direction q_c is not affine in q",
            "γ_n frozen at the previous iterate inside a step; `AOOptions(heading_rad=...)` for a fixed heading"),
    Erratum("Table II", "E^s = '1.5 kW' and E = '10 kW' are energies", "read as 1.5 kJ and 10 kJ"),
)


def table_errata(records: Sequence[RunRecord]) -> pd.DataFrame:
    """What each paper-literal form changes, measured against the corrected run of the same scenario.

    ``records`` are the variants' runs, their ``run_id`` being ``errata_<variant>``.
    """
    runs = {r.run_id.removeprefix("errata_"): r.summary for r in records}
    rows = []
    for variant, s in runs.items():
        v = ERRATA_VARIANTS[variant]
        ref = runs.get(v.reference)
        outcomes = [h["outcome"] for h in s["history"]]
        viol = s["feasibility"]["worst_normalized_violation"] if s["feasibility"] else {}
        bad = {k: float(x) for k, x in viol.items() if float(x) > s["feasibility"]["tol"]}
        delta = (None if s["sum_rate_bps"] is None or ref is None or ref["sum_rate_bps"] is None
                 else s["sum_rate_bps"] - ref["sum_rate_bps"])
        rows.append({"variant": variant, "erratum": v.erratum, "what": v.what, "status": s["status"],
                     "sum_rate_bps": s["sum_rate_bps"], "delta_vs_corrected_bps": delta,
                     "iterations": s["iterations"], "p8_solves": s["p8_solves"],
                     "rejected_infeasible_candidates": outcomes.count("rejected_infeasible"),
                     "rejected_worse_candidates": outcomes.count("rejected_worse"),
                     "accepted_infeasible_steps": outcomes.count("accepted_infeasible"),
                     "final_violations": "; ".join(f"{k} {x:.3g}" for k, x in bad.items()) or "none",
                     "test": v.test})
    return pd.DataFrame(rows)
