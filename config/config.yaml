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

# The scenario sets the pipeline builds, side by side (reproisar.study.scenario_sets): each maps to its
# overrides file on top of this config; link_budget is the documented defaults, calibrated the calibration
# search's best. Every set's outputs: results/<set>/, figures/<set>/, recordings/<set>/
scenario_sets:
  link_budget: null
  calibrated: config/calibrated.yaml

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
    rho0_db: {values: [-40.0, -50.0, -70.0], reason: "free space at 2.4 GHz to heavy extra loss"}
    noise_power_dbm: {values: [-120.0, -100.0, -90.0], reason: "quieter to much noisier receivers"}
    user_rx_gain_dbi: {values: [-3.0, 6.0, 12.0], reason: "handset to directional terminal"}
    comm_bandwidth_hz: {values: [2.0e+5, 1.0e+7, 1.5e+8], reason: "narrowband to the full SAR bandwidth"}
    haps_radius_m: {values: [300.0, 3000.0, 6000.0], reason: "tight to wide station-keeping circles"}
    haps_speed_mps: {values: [15.0, 45.0], reason: "slow to fast HAPS"}
    haps_theta0_rad: {values: [1.5707963267948966, 3.141592653589793], reason: "other orbit phases"}
    uav_x0_m: {values: [-1000.0, 1000.0, 3000.0], reason: "UAV starts farther from / nearer to / past the arc"}
    comm_user_x_m: {values: [500.0, -1000.0], reason: "comm-only user nearer to / farther from the arc"}

# The calibration search (snakemake -c2 calibrate): the assumptions the paper does not give, each over a
# plausible range with its reason. The claims' criteria (reproisar.study.criteria) were fixed before it ran.
calibration:
  seed: 20261213
  sobol_log2: 5        # 32 quasi-random candidates (scrambled Sobol), plus the link-budget set itself
  refine: 16           # then 16 local perturbations of the best candidates
  refine_centres: 4
  refine_scale: 0.08   # standard deviation of a perturbation, in the unit cube
  parameters:
    rho0_db: {range: [-70.0, -50.0], reason: "channel gain at 1 m: free space at 10 GHz is -52.4 dB; UAV papers use -60 dB"}
    extra_loss_db: {range: [0.0, 50.0], reason: "Sec. II Remark: rain/atmospheric attenuation at X band plus implementation and polarization losses; 50 dB is a deep fade"}
    noise_power_dbm: {range: [-120.0, -100.0], reason: "kT0 B + F_n over 0.1-10 MHz"}
    user_rx_gain_dbi: {range: [-3.0, 10.0], reason: "handset to a small directional terminal"}
    comm_bandwidth_hz: {range: [2.0e+5, 2.0e+7], scale: log, reason: "narrowband to a wide communication channel"}
    haps_radius_m: {range: [500.0, 10000.0], scale: log, reason: "HAPS station-keeping circles of 1-20 km diameter"}
    haps_speed_mps: {range: [15.0, 60.0], reason: "solar HAPS to fast stratospheric platforms"}
    haps_theta0_rad: {range: [0.0, 6.283185307179586], reason: "the orbit phase at the start (arbitrary)"}
    uav_x0_m: {range: [-3000.0, 3000.0], reason: "UAV start within a few km of the orbit centre"}
    uav_y0_m: {range: [-3000.0, 3000.0], reason: "see uav_x0_m"}
    uav_z0_m: {range: [20.0, 480.0], reason: "inside [z_min, z_max] = [10, 500] m"}
    comm_user_x_m: {range: [-3000.0, 3000.0], reason: "the communication-only user at the beam centre, near the orbit centre"}
    comm_user_y_m: {range: [-3000.0, 3000.0], reason: "see comm_user_x_m"}
    wavelength_m: {range: [0.0125, 0.1], scale: log, reason: "Ku (24 GHz) to S band (3 GHz)"}
    processing_gain: {range: [1.5e+4, 1.5e+8], scale: log, reason: "100x fewer to 100x more integrated samples than 1.5e6"}
    snr_min_db: {range: [0.0, 20.0], reason: "image-quality thresholds in use"}
    signal_bandwidth_hz: {range: [5.0e+7, 3.0e+8], scale: log, reason: "SAR waveform bandwidths around B_r = 150 MHz"}
    p_max_w: {range: [40.0, 60.0], reason: "the paper's Figs. 6-8 use 45-60 W"}
    fig5_t_max_s: {range: [40.0, 90.0], reason: "Fig. 5's grid is not given: 9 durations from 10 s to this"}
    fig6_p_max_max_w: {range: [60.0, 90.0], reason: "Fig. 6's grid is not given: 9 powers from 30 W to this (50 W included)"}
    fig9_snr_max_db: {range: [10.0, 40.0], reason: "Fig. 9's grid is not given: 11 thresholds from -30 dB to this"}
