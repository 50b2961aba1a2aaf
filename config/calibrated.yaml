description: 'calibrated scenario set: the search''s best candidate (17 of 19 claims reproduced; seed 20261213); generated
  by snakemake -c2 calibrate, do not edit by hand'
scenario:
  rho0_db:
    value: -68.6094
    provenance: assumed
    source: 'calibration candidate 37 (link-budget value default); range -70..-50: channel gain at 1 m: free space at 10 GHz
      is -52.4 dB; UAV papers use -60 dB'
  extra_loss_db:
    value: 35.8291
    provenance: assumed
    source: 'calibration candidate 37 (link-budget value default); range 0..50: Sec. II Remark: rain/atmospheric attenuation
      at X band plus implementation and polarization losses; 50 dB is a deep fade'
  noise_power_dbm:
    value: -113.569
    provenance: assumed
    source: 'calibration candidate 37 (link-budget value default); range -120..-100: kT0 B + F_n over 0.1-10 MHz'
  user_rx_gain_dbi:
    value: -0.95764
    provenance: assumed
    source: 'calibration candidate 37 (link-budget value default); range -3..10: handset to a small directional terminal'
  comm_bandwidth_hz:
    value: 4906400.0
    provenance: assumed
    source: 'calibration candidate 37 (link-budget value default); range 200000..2e+07: narrowband to a wide communication
      channel'
  haps_radius_m:
    value: 2082.91
    provenance: assumed
    source: 'calibration candidate 37 (link-budget value default); range 500..10000: HAPS station-keeping circles of 1-20
      km diameter'
  haps_speed_mps:
    value: 23.4269
    provenance: assumed
    source: 'calibration candidate 37 (link-budget value default); range 15..60: solar HAPS to fast stratospheric platforms'
  haps_theta0_rad:
    value: 5.58817
    provenance: assumed
    source: 'calibration candidate 37 (link-budget value default); range 0..6.28319: the orbit phase at the start (arbitrary)'
  uav_x0_m:
    value: -790.309
    provenance: assumed
    source: 'calibration candidate 37 (link-budget value default); range -3000..3000: UAV start within a few km of the orbit
      centre'
  uav_y0_m:
    value: -464.528
    provenance: assumed
    source: 'calibration candidate 37 (link-budget value default); range -3000..3000: see uav_x0_m'
  uav_z0_m:
    value: 183.304
    provenance: assumed
    source: 'calibration candidate 37 (link-budget value default); range 20..480: inside [z_min, z_max] = [10, 500] m'
  comm_user_x_m:
    value: -1666.96
    provenance: assumed
    source: 'calibration candidate 37 (link-budget value default); range -3000..3000: the communication-only user at the beam
      centre, near the orbit centre'
  comm_user_y_m:
    value: 2424.24
    provenance: assumed
    source: 'calibration candidate 37 (link-budget value default); range -3000..3000: see comm_user_x_m'
  wavelength_m:
    value: 0.0280008
    provenance: assumed
    source: 'calibration candidate 37 (link-budget value default); range 0.0125..0.1: Ku (24 GHz) to S band (3 GHz)'
  processing_gain:
    value: 62183400.0
    provenance: assumed
    source: 'calibration candidate 37 (link-budget value default); range 15000..1.5e+08: 100x fewer to 100x more integrated
      samples than 1.5e6'
  snr_min_db:
    value: 5.83651
    provenance: assumed
    source: 'calibration candidate 37 (link-budget value default); range 0..20: image-quality thresholds in use'
  signal_bandwidth_hz:
    value: 73639300.0
    provenance: assumed
    source: 'calibration candidate 37 (link-budget value default); range 5e+07..3e+08: SAR waveform bandwidths around B_r
      = 150 MHz'
  p_max_w:
    value: 51.8486
    provenance: assumed
    source: 'calibration candidate 37 (link-budget value default); range 40..60: the paper''s Figs. 6-8 use 45-60 W'
figures:
  fig5_durations_s:
  - 10.0
  - 15.0
  - 20.5
  - 25.5
  - 30.5
  - 35.5
  - 41.0
  - 46.0
  - 51.0
  fig6_p_max_w:
  - 30.0
  - 35.7
  - 41.5
  - 47.2
  - 50.0
  - 53.0
  - 58.7
  - 64.5
  - 70.2
  - 76.0
  fig9_snr_min_db:
  - -30.0
  - -26.0
  - -22.0
  - -18.0
  - -14.0
  - -10.0
  - -6.0
  - -2.0
  - 2.0
  - 6.0
  - 10.0
search_findings:
  best_candidate: 37
  best_reproduced: 17
  best_max_gap_to_bound_rel: 0.01203
  candidates: 49
  most_claims_at_once: 17
  never_together:
  - fig5_rises_then_saturates / fig8_declines_then_stabilizes
  - fig6_beats_comm_only / fig8_declines_then_stabilizes
  - fig7_varies_below_cap / fig8_declines_then_stabilizes
  never_reproduced:
  - fig9_single_degrades_then_infeasible
  link_budget_max_gap_to_bound_rel: 0.0001921
