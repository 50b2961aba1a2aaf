$schema: "https://json-schema.org/draft/2020-12/schema"
description: >
  Structure of the reproisar workflow configuration (config/config.yaml). The values' meaning (every
  override and sweep point a valid scenario, AO options in range, problem sizes within the memory limit)
  is checked after this by reproisar.study.config.validate_config.
type: object
additionalProperties: false
required: [scenario, ao, figures, errata_variants, beyond, box, start_ensemble]
properties:
  scenario:
    description: overrides of the library defaults (python -m reproisar --show-defaults), name -> number
    type: object
    additionalProperties:
      anyOf:
        - type: number
        - type: object
          required: [value]
          properties:
            value: {type: number}
  ao:
    type: object
    additionalProperties: false
    properties:
      tol: {type: number, exclusiveMinimum: 0}
      max_iter: {type: integer, minimum: 1}
      trust_region_m: {type: number, exclusiveMinimum: 0}
      trust_region_min_m: {type: number, exclusiveMinimum: 0}
      trust_region_max_m: {type: number, exclusiveMinimum: 0}
      trust_region_grow: {type: number, minimum: 1}
      trust_region_shrink: {type: number, exclusiveMinimum: 1}
      feasibility_tol: {type: number, exclusiveMinimum: 0}
      memory_limit_gib: {type: number, exclusiveMinimum: 0}
      max_solves: {type: integer, minimum: 1}
      phase_one_max_iter: {type: integer, minimum: 1}
      heading_rad: {type: [number, "null"]}
      start_heading_offset_deg: {type: number, minimum: -360, maximum: 360}
      solver_options:
        description: Clarabel settings (name -> value), checked against Clarabel's own by AOOptions
        type: object
      start_profile: {enum: [auto, level, descend, climb]}
      start_speed_factor: {type: number, exclusiveMinimum: 0}
      heading_model: {enum: [frozen, linearized]}
      dpp: {enum: [auto, always, never]}
      errata:
        type: object
        additionalProperties: false
        properties:
          c4_form: {enum: [corrected, paper]}
          c5_form: {enum: [corrected, paper]}
          g5_gradient: {enum: [corrected, paper]}
  figures:
    type: object
    # the grid keys are listed once, in $defs/grid_key (and GRIDS in reproisar.study.config, tested equal); that
    # every grid is present is checked by validate_config, which names the missing one
    propertyNames: {$ref: "#/$defs/grid_key"}
    additionalProperties: {$ref: "#/$defs/grid"}
  errata_variants:
    type: array
    items: {type: string}
    uniqueItems: true
  beyond:
    type: object
    additionalProperties: false
    required: [crosscheck_duration_s, long_aperture_slots_s, multistart_grid, sensitivity]
    properties:
      crosscheck_duration_s: {type: number, exclusiveMinimum: 0}
      long_aperture_slots_s: {$ref: "#/$defs/grid"}
      multistart_grid: {$ref: "#/$defs/grid_key"}
      sensitivity:
        type: object
        additionalProperties:
          type: object
          additionalProperties: false
          required: [values, reason]
          properties:
            values: {$ref: "#/$defs/grid"}
            reason: {type: string, minLength: 1}
  imaging:
    description: how the bistatic SAR images are simulated and measured (reproisar.studies.imaging.settings.ImagingSettings)
    type: object
    additionalProperties: false
    properties:
      time_bandwidth: {type: number}
      pixels: {type: integer}
      pixel_fraction: {type: number}
      grid_spacing_cells: {type: number}
      azimuth_oversampling: {type: number}
      range_oversampling: {type: number}
      cut_fraction: {type: number}
      cut_half_cells: {type: number}
      max_pulses: {type: integer}
  robust:
    description: the robust-trajectory sweep of each set's default scenario (reproisar.studies.robust.settings.RobustSettings)
    type: object
    additionalProperties: false
    properties:
      balls_m: {type: array, items: {type: number}, minItems: 1}
      limit_fractions: {type: array, items: {type: number}}
      samples: {type: integer}
      seed: {type: integer}
  motion_errors:
    description: the positioning-error sweep of each set's default run (reproisar.studies.motion_errors.compute.MotionSettings)
    type: object
    additionalProperties: false
    properties:
      sigmas_m: {type: array, items: {type: number}, minItems: 1}
      draws: {type: integer}
      seed: {type: integer}
      drift_tau_s: {type: number}
      cpi: {type: string}
  fading:
    description: Rician fading on each design's rate (reproisar.studies.channel.fading_settings.FadingSettings)
    type: object
    additionalProperties: false
    properties:
      k_horizon_db: {type: number}
      k_zenith_db: {type: number}
      k_sweep_db: {type: array, items: {type: number}, minItems: 1}
      outage_percent: {type: array, items: {type: number}, minItems: 1}
      mc_draws: {type: integer}
      seed: {type: integer}
  rain:
    description: rain over a mission at named sites (reproisar.studies.channel.rain_settings.RainSettings; snakemake -c2 channel, the optional extra itu)
    type: object
    additionalProperties: false
    properties:
      sites: {type: object, additionalProperties: {type: [object, "null"]}}
      exceedance_percent: {type: array, items: {type: number}, minItems: 1}
      days: {type: number}
      sample_s: {type: number}
      seed: {type: integer}
      required_snr_db: {type: array, items: {type: number}, minItems: 1}
  start_ensemble:
    description: the AO's start ensemble (reproisar.study.start_settings.EnsembleSettings); every run of every set solved from each start
    type: object
    additionalProperties: false
    required: [documented, starts]
    properties:
      documented: {type: string}
      starts:
        description: start name -> its settings (null drops the start)
        type: object
        minProperties: 2
        additionalProperties:
          type: [object, "null"]
          additionalProperties: false
          properties:
            heading_offset_deg: {type: number, minimum: 0, exclusiveMaximum: 360}
            profile: {enum: [auto, level, descend, climb]}
            speed_factor: {type: number, minimum: 0.5, maximum: 3}
  scenario_sets:
    description: scenario set -> its overrides file (null for link_budget, the documented defaults; null for another set drops it)
    type: object
    required: [link_budget]
    additionalProperties: {type: [string, "null"]}
  maps:
    description: the claim map (reproisar.study.maps), snakemake -c2 maps; null for none (no map job, no map section)
    type: [object, "null"]
    additionalProperties: false
    required: [seed, points, batch_size, jobs, refine, robustness, dependence]
    properties:
      seed: {type: integer}
      points: {type: integer, minimum: 1, maximum: 100000}
      batch_size: {type: integer, minimum: 1, maximum: 10000}
      jobs: {type: integer, minimum: 1, maximum: 1000}
      refine:
        type: object
        additionalProperties: false
        required: [pairs_per_claim, steps]
        properties:
          pairs_per_claim: {type: integer, minimum: 0, maximum: 100}
          steps: {type: integer, minimum: 0, maximum: 20}
      robustness:
        type: object
        additionalProperties: false
        required: [candidates, neighbours, radius, rounds]
        properties:
          candidates: {type: integer, minimum: 1, maximum: 100}
          neighbours: {type: integer, minimum: 0, maximum: 10000}
          radius: {type: number, exclusiveMinimum: 0, maximum: 0.5}
          rounds: {type: integer, minimum: 1, maximum: 10}
      dependence:
        type: object
        additionalProperties: false
        required: [points]
        properties:
          points: {type: integer, minimum: 0, maximum: 100000}
  box:
    description: the box, every scenario within these ranges (reproisar.study.kinds, reproisar.study.maps)
    type: object
    additionalProperties:
      type: object
      additionalProperties: false
      required: [range, reason]
      properties:
        range: {type: array, items: {type: number}, minItems: 2, maxItems: 2}
        scale: {enum: [linear, log]}
        reason: {type: string, minLength: 1}
$defs:
  grid_key: {enum: [fig4_durations_s, fig5_durations_s, fig6_p_max_w, fig7_p_max_w, fig9_snr_min_db]}
  grid:
    type: array
    minItems: 1
    items: {type: number}
