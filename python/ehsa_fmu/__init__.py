"""Drives the project's FMUs through fmpy.

Modules:

- ``paths``      the repository's folders (the packaged FMUs in target/fmu)
- ``fmu``        the one FMU wrapper: one instance, variables by name, its own log
- ``reference``  the one independent closed-form reference of the paper's model
- ``iso2631``    the ISO 2631-1 Wk frequency weighting
- ``study``      the paper's parametric study (examples/paper_study.py)
- ``cosim``      co-simulation masters with QuarterCarRoad (examples/cosim/report.py)
- ``vehicle``    the full car with four harvesters: its exact monolithic reference

Installed editable into target/venv by build/venv.sh; tests and examples import it by
name (``from ehsa_fmu import reference as ref``).
"""
