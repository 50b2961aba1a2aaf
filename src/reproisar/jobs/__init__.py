"""Workflow entry points: each reads files, calls the library, writes files; every Snakemake script is one
call into this package. No math here (the study layer computes; the output layer writes).

* :mod:`.runs` -- AO runs in batches (and the errata runs);
* :mod:`.verify` -- the check of every run folder and recording before anything is built from it;
* :mod:`.tables` -- the figure tables, the claims with their verdicts;
* :mod:`.figures` -- every figure drawn from its table, and the report captions;
* :mod:`.report` -- REPRODUCTION.md;
* :mod:`.certify` -- the certified optimality gaps of Figs. 5-6;
* :mod:`.beyond` -- multi-start, the SLSQP cross-check, long apertures, sensitivity, BEYOND.md;
* :mod:`.calibration` -- the calibration search, its report and its reproducibility check;
* :mod:`.files` -- each rule's library inputs, derived from its script's import closure.
"""
