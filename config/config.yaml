# Workflow configuration: every experiment's grid lives here.
# scenario: overrides of the library's documented defaults (python -m reproisar --show-defaults);
#           each override is recorded with provenance "assumed: set in the workflow config".
scenario: {}

# Algorithm 1 settings (see reproisar.ao.AOOptions); errata: corrected | paper per erratum;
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

# The errata runs (results/errata/<variant>/): names from reproisar.study.errata.ERRATA_VARIANTS
errata_variants: [reference, eq25_paper, eq28_paper, c5_reference_b20mhz, c5_paper_b20mhz, tol_paper, all_paper]

workflow:
  # sweep points per AO job: 14 gives two jobs for the 27 runs (one per core); 1 gives one job per point,
  # for a cluster (see the README, "Running a large sweep on a cluster")
  batch: 14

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
