# A tiny second scenario set for the workflow tests: a rain fade inside the attenuation budget and a wider
# orbit (the tiny grids of tiny_config.yaml are kept), so the DAG builds two sets quickly.
description: tiny second scenario set for the workflow tests
scenario:
  extra_loss_db: {value: 15.0, provenance: assumed, source: "workflow test: a rain fade on the user link"}
  haps_radius_m: {value: 2000.0, provenance: assumed, source: "workflow test: a wider orbit"}
