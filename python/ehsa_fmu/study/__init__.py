"""The paper's parametric study of the BS-EHSA, driven through the packaged FMU with fmpy
(examples/paper_study.py runs it).

Modules:

- ``paper``       the grid of the study and the figures the paper prints (nothing computed)
- ``runs``        one reusable FMU instance per thread: 20-s means, steady-state means, statics
- ``parallel``    runs tasks serially, on a local process pool or on a Dask cluster
- ``study``       the study itself: grid, Table 2, Fig. 2, optimum load, comfort
- ``outputs``     the CSV, Markdown and PNG files
- ``report``      report.md, with the verdicts on the paper's claims computed from the results
- ``realistic``   beyond the paper: end stops, a battery behind a diode bridge, a bench efficiency
                  curve, through the FMU's extensions (``realistic_report`` writes realistic.md)

Every number of the study comes out of the FMU; ``ehsa_fmu.reference`` (the closed form) is
never used to produce a result, only to fill the labelled cross-check columns.
"""
