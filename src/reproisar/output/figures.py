"""The figures of Sec. IV: one :class:`FigureSpec` each (the one home of their metadata).

The Snakemake wildcards, the captions in the HTML report, the per-figure text of REPRODUCTION.md and
the verdicts shown beside each figure all derive from :data:`FIGURES`. Drawing lives in
:mod:`reproisar.output.plotting` (called by :mod:`reproisar.jobs.figures`), so that metadata never imports it.
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class FigureSpec:
    """One figure: file stem, label in the compiled paper, caption, what the paper says, table, draw function."""

    stem: str
    label: str
    caption: str
    paper_says: str
    table: str  # the name of the :data:`reproisar.study.tables.TABLES` entry it is drawn from
    draw: str  # the name of the function of :mod:`reproisar.output.plotting` that draws it


FIGURES: dict[str, FigureSpec] = {f.stem: f for f in (
    FigureSpec('fig2_haps_orbit', 'Fig. 2',
               'HAPs orbit (red), the arc flown during the sensing duration (blue) and the half-power ground '
               'coverage of its beam aimed at the orbit centre (shaded).',
               'the HAPs circles at 10 km; a blue arc marks the sensing duration; the shaded ground area is the beam '
               'coverage',
               'fig2_haps_orbit', 'fig2'),
    FigureSpec('fig3_convergence', 'Fig. 3',
               'True sum rate of (P1) at each accepted AO iterate, default scenario.',
               'the sum rate increases monotonically and converges after about five iterations',
               'fig3_convergence', 'fig3'),
    FigureSpec('fig4_trajectories', 'Fig. 4',
               'UAV 3D trajectory (dashed) and beam-centre ground projection (red) for T = 20, 30, 40 s; start '
               '(green) and end (purple) marked.',
               'the beam-centre projection is roughly semicircular while the altitude varies; longer T spans a '
               'larger horizontal range, and each T gives a differently shaped path',
               'fig4_trajectories', 'fig4'),
    FigureSpec('fig5_sum_rate_vs_T', 'Fig. 5',
               'Sum rate vs synthetic aperture time, ISARAC (AO) vs communication-only; lower panel: the difference.',
               'ISARAC beats communication-only; the sum rate rises with T and then saturates because of C9',
               'fig5_sum_rate_vs_T', 'fig5'),
    FigureSpec('fig6_sum_rate_vs_pmax', 'Fig. 6',
               'Sum rate vs maximum transmit power, ISARAC (AO) vs communication-only; lower panel: the difference.',
               'both systems improve with P_max, ISARAC keeps a clear advantage, and the gain saturates beyond about '
               '50 W',
               'fig6_sum_rate_vs_pmax', 'fig6'),
    FigureSpec('fig7_power_traces', 'Fig. 7',
               'HAPs transmit power over time for P_max = 45, 50, 55, 60 W (dotted: caps).',
               'at 45 and 50 W the power sits at the cap; at 55 and 60 W C9 forces it to vary below the cap',
               'fig7_8_traces', 'fig7'),
    FigureSpec('fig8_speed_traces', 'Fig. 8',
               'UAV speed V_n over time for P_max = 45, 50, 55, 60 W.',
               'the speed declines and then stabilizes; P_max changes it only marginally',
               'fig7_8_traces', 'fig8'),
    FigureSpec('fig9a_sum_rate_vs_snrmin', 'Fig. 9(a)',
               'Sum rate vs SAR SNR threshold: HAPs-UAV bistatic (AO) vs single-HAPs ISARAC on the same scene; '
               'crosses mark infeasible points.',
               'the bistatic sum rate is almost flat over SNR_min; the single-HAPs rate degrades and then becomes '
               'infeasible',
               'fig9_single_haps', 'fig9a'),
    FigureSpec('fig9b_energy_floor', 'Fig. 9(b)',
               'Normalized sensing energy floor Σ L_n δ / E^s vs SNR threshold; above the red line the budget cannot '
               'meet the SNR constraint.',
               'the single-HAPs energy floor rises past the budget while the bistatic floor stays far below it',
               'fig9_single_haps', 'fig9b'),
)}


def figures_of(label: str) -> list[FigureSpec]:
    """The figures with paper label ``label`` (e.g. 'Fig. 7')."""
    return [f for f in FIGURES.values() if f.label == label]
