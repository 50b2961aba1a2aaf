"""Workflow entry points: each reads files, calls the library, writes files; every Snakemake script is one
call into this package. No math here (the study layer computes; the output layer writes).

* :mod:`.runs` -- one AO run per job (and the errata runs);
* :mod:`.verify` -- the check of every run folder and recording before anything is built from it;
* :mod:`.tables` -- the figure tables;
* :mod:`.judging` -- the claims with their verdicts (apart, so that a criterion never reruns a table);
* :mod:`.figures` -- every figure drawn from its table, and the report captions;
* :mod:`.report` -- REPRODUCTION.md and BEYOND.md;
* :mod:`.certify` -- the certified optimality gaps of Figs. 5-6;
* :mod:`.thresholds` -- what each claim a set does not reproduce needs, in the quantity that decides it;
* :mod:`.beyond` -- multi-start, the SLSQP cross-check, long apertures, sensitivity;
* :mod:`.map_design`, :mod:`.maps`, :mod:`.map_summary`, :mod:`.map_page` -- the claim map: its design, its other
  stages, what it says, its figures and page;
* :mod:`.imaging` -- the bistatic SAR images of a run and a set's imaging table;
* :mod:`.imaging_figure` -- a set's imaging figure;
* :mod:`.files` -- each rule's library inputs, derived from its script's import closure.
"""
