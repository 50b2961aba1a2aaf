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
  fig5_durations_s: [10.0, 15.0, 20.5, 25.5, 30.5, 35.5, 41.0, 46.0, 51.0]
  fig6_p_max_w: [30.0, 35.7, 41.5, 47.2, 50.0, 53.0, 58.7, 64.5, 70.2, 76.0]
  fig9_snr_min_db: [-30.0, -26.0, -22.0, -18.0, -14.0, -10.0, -6.0, -2.0, 2.0, 6.0, 10.0]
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
  held_together:
    fig3_monotone: [43, 36, 42, 43, 30, 7, 23, 42, 42, 43, 43, 17, 3, 43, 30, 0, 42, 43, 21]
    fig3_five_iterations: [36, 36, 35, 36, 26, 5, 19, 35, 35, 36, 36, 12, 3, 36, 24, 0, 35, 36, 17]
    fig4_range: [42, 35, 42, 42, 30, 7, 23, 41, 41, 42, 42, 16, 3, 42, 29, 0, 41, 42, 20]
    fig4_altitude_varies: [43, 36, 42, 43, 30, 7, 23, 42, 42, 43, 43, 17, 3, 43, 30, 0, 42, 43, 21]
    fig5_beats_comm_only: [30, 26, 30, 30, 30, 6, 22, 29, 29, 30, 30, 11, 2, 30, 21, 0, 29, 30, 14]
    fig5_rises_then_saturates: [7, 5, 7, 7, 6, 7, 6, 6, 6, 7, 7, 7, 0, 7, 5, 0, 7, 7, 4]
    fig6_beats_comm_only: [23, 19, 23, 23, 22, 6, 23, 22, 22, 23, 23, 12, 0, 23, 15, 0, 22, 23, 9]
    fig6_both_improve: [42, 35, 41, 42, 29, 6, 22, 42, 42, 42, 42, 16, 3, 42, 29, 0, 41, 42, 21]
    fig6_rises_then_saturates: [42, 35, 41, 42, 29, 6, 22, 42, 42, 42, 42, 16, 3, 42, 29, 0, 41, 42, 21]
    fig7_hugs_cap: [43, 36, 42, 43, 30, 7, 23, 42, 42, 43, 43, 17, 3, 43, 30, 0, 42, 43, 21]
    fig7_c9_binds: [43, 36, 42, 43, 30, 7, 23, 42, 42, 43, 43, 17, 3, 43, 30, 0, 42, 43, 21]
    fig7_varies_below_cap: [17, 12, 16, 17, 11, 7, 12, 16, 16, 17, 17, 17, 0, 17, 13, 0, 17, 17, 12]
    fig8_declines_then_stabilizes: [3, 3, 3, 3, 2, 0, 0, 3, 3, 3, 3, 0, 3, 3, 2, 0, 3, 3, 1]
    fig8_pmax_marginal: [43, 36, 42, 43, 30, 7, 23, 42, 42, 43, 43, 17, 3, 43, 30, 0, 42, 43, 21]
    fig9_bistatic_flat: [30, 24, 29, 30, 21, 5, 15, 29, 29, 30, 30, 13, 2, 30, 30, 0, 30, 30, 21]
    fig9_single_degrades_then_infeasible: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    fig9_single_floor_crosses: [42, 35, 41, 42, 29, 7, 22, 41, 41, 42, 42, 17, 3, 42, 30, 0, 44, 44, 21]
    fig9_single_floor_rises: [43, 36, 42, 43, 30, 7, 23, 42, 42, 43, 43, 17, 3, 43, 30, 0, 44, 49, 21]
    fig9_bistatic_floor_far_below: [21, 17, 20, 21, 14, 4, 9, 21, 21, 21, 21, 12, 1, 21, 21, 0, 21, 21, 21]
