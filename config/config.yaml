# Workflow configuration: every experiment's grid lives here.
# scenario: overrides of the library's documented defaults (python -m reproisar --show-defaults);
#           each override is recorded with provenance "assumed: set in the workflow config".
scenario: {}

# Algorithm 1 settings (see reproisar.solve.options.AOOptions); errata: corrected | paper per erratum;
# heading_model: frozen (the paper: γ_n fixed inside a step) | linearized (our extension)
ao:
  tol: 1.0e-6
  max_iter: 50
  heading_model: frozen
  errata: {c4_form: corrected, c5_form: corrected, g5_gradient: corrected}

figures:
  # Fig. 4: trajectories for the paper's three sensing durations
  fig4_durations_s: [20, 30, 40]
  # Fig. 5: sum rate vs T (the paper shows the curve, not its grid: assumed 10..60 s)
  fig5_durations_s: [10, 15, 20, 25, 30, 35, 40, 50, 60]
  # Fig. 6: sum rate vs P_max (grid not given: assumed 30..70 W around the paper's 45-60 W)
  fig6_p_max_w: [30, 35, 40, 45, 50, 55, 60, 65, 70]
  # Figs. 7-8: the paper's traced P_max values
  fig7_p_max_w: [45, 50, 55, 60]
  # Fig. 9: SNR_min sweep (range not given: assumed -30..20 dB, wide enough for the single-HAPs
  # energy floor to cross the budget under the default scenario)
  fig9_snr_min_db: [-30, -25, -20, -15, -10, -5, 0, 5, 10, 15, 20]

# The bistatic SAR images of the default run and of Fig. 4's trajectories (reproisar.studies.imaging.compute; the ranges
# and reasons of each setting are in reproisar.studies.imaging.settings.SETTING_RANGES): how finely the point-spread function
# is sampled and measured, not what it is. The PSF of a matched-filtered LFM depends on B, not on T_p, once
# T_p B >> 1; T_p B = 300 keeps the echoes short (the processing-gain assumption's 10 us would give the same PSF
# at five times the samples).
imaging:
  time_bandwidth: 300
  pixels: 128
  pixel_fraction: 0.25
  grid_spacing_cells: 8
  azimuth_oversampling: 1.25
  range_oversampling: 1.25

# Positioning errors on the image (reproisar.studies.motion_errors.compute; the paper's future work, l. 434 and l. 1236): each
# set's default run, its middle CPI's centre target imaged with the echoes from the true positions (planned + a
# white or a Gauss-Markov drift error of rms sigma per axis, on the UAV or on the HAPs) and the image from the
# planned ones; `draws` seeded draws per sigma, log-spaced from 1 mm to 2 m
motion_errors:
  sigmas_m: [0.001, 0.002, 0.004, 0.008, 0.016, 0.032, 0.064, 0.125, 0.25, 0.5, 1.0, 2.0]
  draws: 10
  seed: 20261224
  drift_tau_s: 10.0  # the drift's correlation time: minutes for standalone GNSS, seconds for RTK
  cpi: middle

# A trajectory robust to the UAV's positioning error (reproisar.studies.robust.compute; the paper's future work, l. 1239): each
# set's default scenario solved again with C4-C6 holding for every UAV position within a ball of radius eps around
# the planned one (reproisar.studies.robust.model), for each radius; every design checked on the exact worst case and at
# `samples` seeded uniform positions per slot (and the three worst positions). Radii: `balls_m` on a positioning
# receiver's scale (standalone GNSS is about 3.3 m of 3-D rms, RTK 3 cm), and shares of each set's closed-form
# limit (past it no design can exist), so that each sweep reaches where the robust problem becomes infeasible
robust:
  balls_m: [0.0, 0.03, 0.3, 1.5, 3.0, 5.0, 7.0, 8.0, 9.0, 10.0]
  limit_fractions: [0.05, 0.1, 0.2, 0.4, 0.6, 0.8, 0.9, 1.0]
  samples: 64
  seed: 20261225

# Small-scale fading on each design's rate (reproisar.studies.channel.fading_compute; the paper's future work, l. 409, l. 435,
# l. 1235): the default run's and the Fig. 5-6 designs' slots under unit-mean Rician fading, K from the HAPs
# elevation (K in dB linear in the elevation between its horizon and zenith values: assumed), the ergodic and
# outage sum rates exact slot by slot, and the default run's sweep over a constant K with a seeded Monte Carlo check
fading:
  k_horizon_db: 0.0
  k_zenith_db: 15.0
  k_sweep_db: [0.0, 5.0, 10.0, 15.0, 20.0, 30.0]
  outage_percent: [1.0, 10.0]
  mc_draws: 4000
  seed: 20261224

# Rain over a mission (reproisar.studies.channel.rain_compute; snakemake -c2 channel, which needs the optional extra itu): three
# climates, each a city (ITU-R P.837/P.839/P.618 read at its coordinates), a P.1853 series of `days` at `sample_s`,
# seeded, cut into missions; the outage time is counted against each SNR the user needs (an assumption: the paper
# names none; 0 dB about a robust low-rate mode, 10 dB about 16-QAM).
rain:
  sites:
    Thuwal: {latitude_deg: 22.30, longitude_deg: 39.10, climate: arid}
    Munich: {latitude_deg: 48.14, longitude_deg: 11.58, climate: temperate}
    Singapore: {latitude_deg: 1.35, longitude_deg: 103.82, climate: tropical}
  exceedance_percent: [0.001, 0.002, 0.005, 0.01, 0.02, 0.05, 0.1, 0.2, 0.5, 1.0, 2.0, 5.0]
  days: 365.0
  sample_s: 1.0
  seed: 20261224
  required_snr_db: [0.0, 10.0]

# The AO's start ensemble (reproisar.study.start_ensemble; the paper gives no start: "Initialization: initial the
# UAV path and power", Algorithm 1, l. 855). Every run of every set is solved from each start; each claim's verdict
# is judged on the best solution over the ensemble and from every start (holds, fails, rests on the start, or
# within resolution). `documented` is the start of the ao section, the one the figures and recordings are solved
# from. Each start: the start heuristic's heading turned by heading_offset_deg [deg], its altitude profile (auto:
# level, else descending if C4 fails at z_0) and its speed as speed_factor x the minimum-power speed; a start given
# as null is dropped (a config merged over this one can only add keys)
start_ensemble:
  documented: heading_0
  starts:
    heading_0: {heading_offset_deg: 0}
    heading_60: {heading_offset_deg: 60}
    heading_120: {heading_offset_deg: 120}
    heading_180: {heading_offset_deg: 180}
    heading_240: {heading_offset_deg: 240}
    heading_300: {heading_offset_deg: 300}
    descend: {profile: descend}
    level_fast: {profile: level, speed_factor: 1.6}

# The scenario sets the pipeline builds, side by side (reproisar.study.scenario_sets): each maps to its
# overrides file on top of this config; link_budget is the documented defaults, physical (and free_space when
# built) the claim map's choice (snakemake -c2 map_adopt writes their files). Every set's outputs: results/<set>/, figures/<set>/,
# recordings/<set>/
scenario_sets:
  link_budget: null
  physical: config/physical.yaml
  free_space: config/free_space.yaml

# The errata runs (results/errata/runs/<variant>/): names from reproisar.study.errata.ERRATA_VARIANTS
errata_variants: [reference, eq25_paper, eq28_paper, c5_reference_b20mhz, c5_paper_b20mhz, tol_paper, all_paper]

# Beyond the paper (snakemake -c2 beyond)
beyond:
  # SLSQP cross-check of (P3) on a short aperture (N = 10 at δ = 0.5 s)
  crosscheck_duration_s: 5.0
  # finer slots at T = 30 s: N = 60, 120, 240, 600, 1200, 2400
  long_aperture_slots_s: [0.5, 0.25, 0.125, 0.05, 0.025, 0.0125]
  # the multi-start family runs on every point of this grid
  multistart_grid: fig5_durations_s
  # one-at-a-time sensitivity of every claim: assumed parameter -> values besides the default, and why
  sensitivity:
    wavelength_m: {values: [0.0125, 0.06, 0.1], reason: "Ku (24 GHz) to S band (3 GHz)"}
    processing_gain: {values: [1.5e+4, 1.5e+5, 1.5e+7], reason: "100× fewer to 10× more integrated samples"}
    snr_min_db: {values: [0.0, 5.0, 15.0], reason: "image-quality thresholds in use"}
    extra_loss_db: {values: [5.0, 10.0, 17.1], reason: "moderate to heavy rain fades, up to the box's top"}
    user_noise_figure_db: {values: [0.0, 8.0, 12.0], reason: "an ideal receiver to a poor handset"}
    user_rx_gain_dbi: {values: [-3.0, 6.0, 12.0], reason: "handset to directional terminal"}
    signal_bandwidth_hz: {values: [2.0e+7, 5.0e+7, 3.0e+8], reason: "the one B of C5 and the rate, narrow to wide"}
    haps_radius_m: {values: [300.0, 3000.0, 6000.0], reason: "tight to wide station-keeping circles"}
    haps_speed_mps: {values: [15.0, 45.0], reason: "slow to fast HAPS"}
    haps_theta0_rad: {values: [1.5707963267948966, 3.141592653589793], reason: "other orbit phases"}
    uav_x0_m: {values: [-1000.0, 1000.0, 3000.0], reason: "UAV starts farther from / nearer to / past the arc"}

# The box: the assumptions the paper does not give that physics leaves free, each over a range with its reason.
# Every scenario `Scenario` accepts without allow_unphysical inside these ranges (the grids, T and E^s fixed) is
# in the box; the claims' kinds are statements about all of it, and the claim map draws its points from it. The
# derived quantities (rho0 from the wavelength, the user's noise from k T0 B F_u, one bandwidth B, the
# communication-only user at the HAPs beam centre) are not in it (reproisar.core.scenario). The claims'
# criteria (reproisar.study.criteria) were fixed before any map was drawn.
box:
  extra_loss_db: {range: [0.0, 17.1], reason: "Sec. II Remark: rain (ITU-R P.618 at 0.01 % of the year, P.838 for circular polarization), gases, clouds and the deterministic losses beyond free space: the attenuation budget's least value over the box's orbit radii (17.14 dB) rounded down to 0.1 dB (reproisar.core.atmosphere; the config check and tests/test_kinds.py keep it)"}
  user_noise_figure_db: {range: [0.0, 10.0], reason: "an ideal receiver (0 dB) to a poor handset"}
  user_rx_gain_dbi: {range: [-3.0, 10.0], reason: "handset to a small directional terminal"}
  signal_bandwidth_hz: {range: [2.0e+7, 3.0e+8], scale: log, reason: "the one B of C5 and the rate: narrow SAR waveforms to twice B_r"}
  haps_radius_m: {range: [500.0, 5000.0], scale: log, reason: "HAPS station-keeping circles of 1-10 km diameter"}
  haps_speed_mps: {range: [15.0, 60.0], reason: "solar HAPS to fast stratospheric platforms"}
  haps_theta0_rad: {range: [0.0, 6.283185307179586], reason: "the orbit phase at the start (arbitrary)"}
  uav_x0_m: {range: [-3000.0, 3000.0], reason: "UAV start within a few km of the orbit centre, around the HAPs nadir"}
  uav_y0_m: {range: [-3000.0, 3000.0], reason: "see uav_x0_m"}
  uav_z0_m: {range: [20.0, 480.0], reason: "inside [z_min, z_max] = [10, 500] m"}
  processing_gain: {range: [1.5e+4, 1.5e+8], scale: log, reason: "100x fewer to 100x more integrated samples than 1.5e6 (with SNR_min: the floor scale)"}
  snr_min_db: {range: [0.0, 20.0], reason: "image-quality thresholds in use"}
  p_max_w: {range: [40.0, 60.0], reason: "P_max against E^s/T = 50 W: the paper's Figs. 6-8 use 45-60 W"}

# The claim map (snakemake -c2 maps; not part of the default target): a scrambled Sobol design over the six
# effective coordinates of reproisar.study.maps, seeded, judged on every claim in batch jobs whose content
# follows from their index alone, then bisection along each claim's boundary and the robustness of the largest
# holding sets (reproisar.study.map_refine). snakemake -c2 map_adopt makes it the committed record
# (config/map_points.csv), from which the default target builds results/maps/ and figures/maps/.
maps:
  seed: 20261224
  points: 256       # the design: a power of 2 (the Sobol balance); the time per point is in docs/benchmarks.md
  batch_size: 16    # design points per batch job
  jobs: 2           # jobs per refinement round and for the robustness stage
  # per discriminating claim, the closest (holding, failing) pairs of design points, bisected `steps` times
  refine: {pairs_per_claim: 2, steps: 3}
  # the top `candidates` points (and as many without extra loss), each with `neighbours` points in the cube of
  # half-width `radius` (a share of each coordinate's drawn range) around it; `rounds` times, each round on the best
  # points not yet measured (a neighbour may hold more claims than its centre)
  robustness: {candidates: 4, neighbours: 32, radius: 0.03, rounds: 2}
  # the design's first `points` points, each raw parameter no coordinate carries moved to its range's ends with the
  # coordinates held (reproisar.study.map_dependence): whether a verdict depends on more than the coordinates
  dependence: {points: 8}
