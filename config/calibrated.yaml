description: 'calibrated scenario set: the search''s best candidate (23 of 31 claims reproduced; seed 20261213); generated
  by snakemake -c2 calibrate, do not edit by hand'
scenario:
  rho0_db:
    value: -50.7658
    provenance: assumed
    source: 'calibration candidate 37 (link-budget value default); range -70..-50: channel gain at 1 m: free space at 10 GHz
      is -52.4 dB; UAV papers use -60 dB'
  extra_loss_db:
    value: 48.4919
    provenance: assumed
    source: 'calibration candidate 37 (link-budget value default); range 0..50: Sec. II Remark: rain/atmospheric attenuation
      at X band plus implementation and polarization losses; 50 dB is a deep fade'
  noise_power_dbm:
    value: -113.248
    provenance: assumed
    source: 'calibration candidate 37 (link-budget value default); range -120..-100: kT0 B + F_n over 0.1-10 MHz'
  user_rx_gain_dbi:
    value: 4.53745
    provenance: assumed
    source: 'calibration candidate 37 (link-budget value default); range -3..10: handset to a small directional terminal'
  comm_bandwidth_hz:
    value: 2381540.0
    provenance: assumed
    source: 'calibration candidate 37 (link-budget value default); range 200000..2e+07: narrowband to a wide communication
      channel'
  haps_radius_m:
    value: 10000.0
    provenance: assumed
    source: 'calibration candidate 37 (link-budget value default); range 500..10000: HAPS station-keeping circles of 1-20
      km diameter'
  haps_speed_mps:
    value: 38.7445
    provenance: assumed
    source: 'calibration candidate 37 (link-budget value default); range 15..60: solar HAPS to fast stratospheric platforms'
  haps_theta0_rad:
    value: 0.594834
    provenance: assumed
    source: 'calibration candidate 37 (link-budget value default); range 0..6.28319: the orbit phase at the start (arbitrary)'
  uav_x0_m:
    value: 3000.0
    provenance: assumed
    source: 'calibration candidate 37 (link-budget value default); range -3000..3000: UAV start within a few km of the orbit
      centre'
  uav_y0_m:
    value: -1074.58
    provenance: assumed
    source: 'calibration candidate 37 (link-budget value default); range -3000..3000: see uav_x0_m'
  uav_z0_m:
    value: 372.779
    provenance: assumed
    source: 'calibration candidate 37 (link-budget value default); range 20..480: inside [z_min, z_max] = [10, 500] m'
  comm_user_x_m:
    value: 2699.26
    provenance: assumed
    source: 'calibration candidate 37 (link-budget value default); range -3000..3000: the communication-only user at the beam
      centre, near the orbit centre'
  comm_user_y_m:
    value: -863.169
    provenance: assumed
    source: 'calibration candidate 37 (link-budget value default); range -3000..3000: see comm_user_x_m'
  wavelength_m:
    value: 0.03143
    provenance: assumed
    source: 'calibration candidate 37 (link-budget value default); range 0.0125..0.1: Ku (24 GHz) to S band (3 GHz)'
  processing_gain:
    value: 10027000.0
    provenance: assumed
    source: 'calibration candidate 37 (link-budget value default); range 15000..1.5e+08: 100x fewer to 100x more integrated
      samples than 1.5e6'
  snr_min_db:
    value: 9.20712
    provenance: assumed
    source: 'calibration candidate 37 (link-budget value default); range 0..20: image-quality thresholds in use'
  signal_bandwidth_hz:
    value: 95420900.0
    provenance: assumed
    source: 'calibration candidate 37 (link-budget value default); range 5e+07..3e+08: SAR waveform bandwidths around B_r
      = 150 MHz'
  p_max_w:
    value: 56.9303
    provenance: assumed
    source: 'calibration candidate 37 (link-budget value default); range 40..60: the paper''s Figs. 6-8 use 45-60 W'
figures:
  fig5_durations_s: [10.0, 19.0, 28.0, 37.0, 46.0, 55.0, 64.0, 73.0, 82.5]
  fig6_p_max_w: [30.0, 35.7, 41.3, 47.0, 50.0, 52.6, 58.3, 63.9, 69.6, 75.2]
  fig9_snr_min_db: [-30.0, -25.37, -20.75, -16.12, -11.5, -6.87, -2.24, 2.38, 7.01, 11.64, 16.26]
search_findings:
  best_candidate: 37
  best_reproduced: 23
  best_max_gap_to_bound_rel: 0.03925
  candidates: 49
  most_claims_at_once: 23
  never_together:
  - fig4_altitude_matters / fig7_c4_governs
  - fig4_altitude_matters / fig8_declines_then_stabilizes
  - fig4_altitude_matters / fig8_plateau_min_power
  - fig4_altitude_matters / conclusion_monotone_decrease
  - fig4_scene_in_beam / fig5_rises_then_saturates
  - fig4_scene_in_beam / conclusion_monotone_decrease
  - fig5_rises_then_saturates / fig7_c4_governs
  - fig5_rises_then_saturates / fig8_declines_then_stabilizes
  - fig5_rises_then_saturates / fig8_plateau_min_power
  - fig5_rises_then_saturates / conclusion_monotone_decrease
  - fig6_beats_comm_only / fig8_declines_then_stabilizes
  - fig6_beats_comm_only / fig8_plateau_min_power
  - fig7_c4_governs / fig7_varies_below_cap
  - fig7_c4_governs / fig8_declines_then_stabilizes
  - fig7_c4_governs / fig8_plateau_min_power
  - fig7_c4_governs / conclusion_monotone_decrease
  - fig7_varies_below_cap / fig8_declines_then_stabilizes
  - fig7_varies_below_cap / fig8_plateau_min_power
  - fig7_varies_below_cap / conclusion_monotone_decrease
  - fig8_declines_then_stabilizes / conclusion_monotone_decrease
  - fig8_plateau_min_power / conclusion_monotone_decrease
  never_reproduced:
  - fig8_ordered_shifts
  - fig9_single_degrades_then_infeasible
  - fig9_less_sensitive
  link_budget_max_gap_to_bound_rel: 0.0001921
  held_together:
    fig3_monotone: [43, 29, 39, 42, 42, 43, 12, 11, 34, 35, 9, 43, 27, 43, 43, 43, 4, 43, 17, 5, 1, 42, 43, 0, 28, 0, 0, 42,
      43, 43, 2]
    fig3_monotone_unguarded: [29, 29, 26, 28, 29, 29, 7, 9, 23, 23, 3, 29, 15, 29, 29, 29, 3, 29, 8, 4, 1, 28, 29, 0, 17,
      0, 0, 28, 29, 29, 1]
    fig3_five_iterations: [39, 26, 39, 38, 38, 39, 10, 11, 30, 31, 8, 39, 23, 39, 39, 39, 4, 39, 15, 5, 1, 38, 39, 0, 25,
      0, 0, 38, 39, 39, 2]
    fig4_range: [42, 28, 38, 42, 41, 42, 12, 10, 33, 34, 9, 42, 27, 42, 42, 42, 4, 42, 17, 4, 1, 41, 42, 0, 27, 0, 0, 41,
      42, 42, 2]
    fig4_projection_expands: [42, 29, 38, 41, 42, 42, 12, 10, 34, 34, 9, 42, 27, 42, 42, 42, 4, 42, 17, 4, 1, 41, 42, 0, 28,
      0, 0, 41, 42, 42, 2]
    fig4_distinct_shapes: [43, 29, 39, 42, 42, 43, 12, 11, 34, 35, 9, 43, 27, 43, 43, 43, 4, 43, 17, 5, 1, 42, 43, 0, 28,
      0, 0, 42, 43, 43, 2]
    fig4_altitude_matters: [12, 7, 10, 12, 12, 12, 12, 3, 10, 10, 7, 12, 11, 12, 12, 12, 0, 12, 11, 0, 0, 12, 12, 0, 7, 0,
      0, 12, 12, 12, 0]
    fig4_scene_in_beam: [11, 9, 11, 10, 10, 11, 3, 11, 9, 10, 0, 11, 3, 11, 11, 11, 1, 11, 2, 3, 1, 10, 11, 0, 7, 0, 0, 11,
      11, 11, 0]
    fig5_beats_comm_only: [34, 23, 30, 33, 34, 34, 10, 9, 34, 34, 7, 34, 24, 34, 34, 34, 2, 34, 12, 4, 1, 33, 34, 0, 23, 0,
      0, 33, 34, 34, 2]
    fig5_user_nearer_nadir: [35, 23, 31, 34, 34, 35, 10, 10, 34, 35, 7, 35, 24, 35, 35, 35, 2, 35, 12, 5, 1, 34, 35, 0, 23,
      0, 0, 34, 35, 35, 2]
    fig5_rises_then_saturates: [9, 3, 8, 9, 9, 9, 7, 0, 7, 7, 9, 9, 8, 9, 9, 9, 0, 9, 9, 0, 0, 9, 9, 0, 7, 0, 0, 9, 9, 9,
      0]
    fig5_saturation_from_c9: [43, 29, 39, 42, 42, 43, 12, 11, 34, 35, 9, 43, 27, 43, 43, 43, 4, 43, 17, 5, 1, 42, 43, 0, 28,
      0, 0, 42, 43, 43, 2]
    fig6_beats_comm_only: [27, 15, 23, 27, 27, 27, 11, 3, 24, 24, 8, 27, 27, 27, 27, 27, 2, 27, 15, 0, 0, 27, 27, 0, 17, 0,
      0, 26, 27, 27, 2]
    fig6_both_improve: [43, 29, 39, 42, 42, 43, 12, 11, 34, 35, 9, 43, 27, 43, 43, 43, 4, 43, 17, 5, 1, 42, 43, 0, 28, 0,
      0, 42, 43, 43, 2]
    fig6_rises_then_saturates: [43, 29, 39, 42, 42, 43, 12, 11, 34, 35, 9, 43, 27, 43, 43, 43, 4, 43, 17, 5, 1, 42, 43, 0,
      28, 0, 0, 42, 43, 43, 2]
    fig7_hugs_cap: [43, 29, 39, 42, 42, 43, 12, 11, 34, 35, 9, 43, 27, 43, 43, 43, 4, 43, 17, 5, 1, 42, 43, 0, 28, 0, 0, 42,
      43, 43, 2]
    fig7_c4_governs: [4, 3, 4, 4, 4, 4, 0, 1, 2, 2, 0, 4, 2, 4, 4, 4, 4, 4, 0, 0, 0, 4, 4, 0, 1, 0, 0, 3, 4, 4, 0]
    fig7_c9_binds: [43, 29, 39, 42, 42, 43, 12, 11, 34, 35, 9, 43, 27, 43, 43, 43, 4, 43, 17, 5, 1, 42, 43, 0, 28, 0, 0, 42,
      43, 43, 2]
    fig7_varies_below_cap: [17, 8, 15, 17, 17, 17, 11, 2, 12, 12, 9, 17, 15, 17, 17, 17, 0, 17, 17, 0, 0, 17, 17, 0, 13, 0,
      0, 17, 17, 17, 0]
    fig8_declines_then_stabilizes: [5, 4, 5, 4, 4, 5, 0, 3, 4, 5, 0, 5, 0, 5, 5, 5, 0, 5, 0, 5, 1, 5, 5, 0, 4, 0, 0, 5, 5,
      5, 0]
    fig8_plateau_min_power: [1, 1, 1, 1, 1, 1, 0, 1, 1, 1, 0, 1, 0, 1, 1, 1, 0, 1, 0, 1, 1, 1, 1, 0, 1, 0, 0, 1, 1, 1, 0]
    fig8_c3_binds: [42, 28, 38, 41, 41, 42, 12, 10, 33, 34, 9, 42, 27, 42, 42, 42, 4, 42, 17, 5, 1, 42, 42, 0, 27, 0, 0, 41,
      42, 42, 2]
    fig8_pmax_marginal: [43, 29, 39, 42, 42, 43, 12, 11, 34, 35, 9, 43, 27, 43, 43, 43, 4, 43, 17, 5, 1, 42, 43, 0, 28, 0,
      0, 42, 43, 43, 2]
    fig8_ordered_shifts: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    fig9_bistatic_flat: [28, 17, 25, 27, 28, 28, 7, 7, 23, 23, 7, 28, 17, 28, 28, 28, 1, 28, 13, 4, 1, 27, 28, 0, 28, 0, 0,
      28, 28, 28, 1]
    fig9_single_degrades_then_infeasible: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
      0, 0, 0, 0]
    fig9_less_sensitive: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    fig9_single_floor_crosses: [42, 28, 38, 41, 41, 42, 12, 11, 33, 34, 9, 42, 26, 42, 42, 42, 3, 42, 17, 5, 1, 41, 42, 0,
      28, 0, 0, 44, 44, 44, 2]
    fig9_single_floor_rises: [43, 29, 39, 42, 42, 43, 12, 11, 34, 35, 9, 43, 27, 43, 43, 43, 4, 43, 17, 5, 1, 42, 43, 0, 28,
      0, 0, 44, 49, 49, 3]
    fig9_bistatic_floor_far_below: [43, 29, 39, 42, 42, 43, 12, 11, 34, 35, 9, 43, 27, 43, 43, 43, 4, 43, 17, 5, 1, 42, 43,
      0, 28, 0, 0, 44, 49, 49, 3]
    conclusion_monotone_decrease: [2, 1, 2, 2, 2, 2, 0, 0, 2, 2, 0, 2, 2, 2, 2, 2, 0, 2, 0, 0, 0, 2, 2, 0, 1, 0, 0, 2, 3,
      3, 3]
