"""Workflow entry points: each reads files, calls the library, writes files; every Snakemake script is one
call into this package. No math here (the study layer computes; the output layer writes).

* :mod:`.runs` -- AO runs in batches (and the errata runs), their verification and invalidation;
* :mod:`.tables` -- the figure tables, the figures, the claims with their verdicts, REPRODUCTION.md;
* :mod:`.beyond` -- multi-start, the SLSQP cross-check, long apertures, sensitivity, BEYOND.md;
* :mod:`.files` -- which library files each kind of rule depends on.
"""
