"""What kind of evidence each claim is, as a statement about the whole box: every scenario ``Scenario`` accepts
without ``allow_unphysical`` inside the documented ranges (the config's ``box``; the grids, T
and E^s fixed).

* ``structural``: the model (or the project's safeguard) guarantees the claim on the whole box wherever the runs
  are feasible; the derivation is in its registration, valid on the whole box, and a test judges it on scenarios that
  span the box, its corners included (tests/test_kinds.py). Holding is not a reproduction of the paper's
  mechanism.
* ``unreachable``: the model as printed guarantees that the claim fails on the whole box; derivation and test.
* ``discriminating``: the model gets it either way inside the box; a saved scenario where it holds and one where
  it fails (the registration's ``demonstrations``, scenarios of
  :data:`reproisar.study.demonstrations.DEMO_SCENARIOS`), both accepted without ``allow_unphysical`` and both
  tested. Where a derivation covers part of the box it is stated with its consequence.
* ``unclassified``: none of the three could be shown (no derivation, and no failing scenario found): a finding,
  reported as such with the evidence it rests on.
"""

from __future__ import annotations

from ..core.scenario import Scenario

STRUCTURAL, UNREACHABLE, DISCRIMINATING, UNCLASSIFIED = "structural", "unreachable", "discriminating", "unclassified"
KIND_NAMES = (DISCRIMINATING, STRUCTURAL, UNREACHABLE, UNCLASSIFIED)


#: the shared derivations the registrations quote (reproisar.study.claims)
PAPER = Scenario()  # the paper's given values (Table II, Sec. IV text) and the documented defaults
KNEE_W = PAPER.isarac_energy_j / PAPER.duration_s  # E^s / T [W]
CAP = ("with P_max T ≤ E^s, N P_max δ ≤ E^s, so P ≡ P_max satisfies C9; the rate B log2(1 + a_n P_n) "
       "rises strictly in every P_n, so the water level lies above every cap and P_n = P_max in every slot "
       "(C4 needs L̃_n ≤ P_max, which feasibility already implies)")
C9 = ("with P_max T > E^s, P ≡ P_max would break C9; an allocation leaving energy unused could raise "
      "some P_n < P_max and gain rate, so the water-filling spends all of E^s (case ENERGY_ACTIVE, exact to "
      "round-off)")
PROP1_CAP, PROP1_C9 = "Prop. 1: " + CAP, "Prop. 1: " + C9
CLIFF = ("κ = P_max T / E^s decides it. The single-HAPs system serves the same scene as the bistatic run (l. 1216), "
         "so a_H,n = a_n; for κ ≤ 1 (P_max ≤ E^s/T) every slot sits at P_max whatever the floors while they are "
         "feasible (Prop. 1), so its rate equals the bistatic rate until the largest floor passes P_max, then it is "
         "infeasible: unreachable for κ ≤ 1 (the drop before infeasibility is exactly zero). The box reaches κ > 1 "
         "(P_max above E^s/T, as in the paper's own Figs. 7-8); there the floors move power off the water-filling "
         "optimum, a second-order loss that grows with κ, the spread of d_H,n and a weak link, largest at the "
         "feasibility edge: it holds only where the grid's last feasible SNR_min lies within a narrow window of the "
         "floor scale below the edge (demonstration kappa_1.2_far_weak, its processing gain placed inside that "
         "window by a bisection on the edge; the window is narrower than one step of the SNR_min grid)")
