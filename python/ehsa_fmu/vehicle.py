"""The full car (FullCarRide) with four harvesters: the exact monolithic reference from the
Rust core (``examples/full_car_reference.rs``), read as arrays.

The strut of each corner is the harvester's linear element between body corner and hub:
spring ``k``, damping ``c_eq(R_load)`` and inertance ``m_eq - m`` (docs/model-notes.md,
Sect. 10).
"""

import os
import tempfile

import numpy as np

from . import rust_examples

CORNERS = ["fl", "fr", "rl", "rr"]


def reference(t_end, dt, **options):
    """The exact monolithic full car at multiples of `dt`; `options` are the example's
    key=value arguments (road, sides, speed, r_load, k, ...)."""
    args = [f"t_end={t_end!r}", f"dt={dt!r}", *(f"{k}={v}" for k, v in options.items())]
    with tempfile.NamedTemporaryFile(suffix=".csv", delete=False) as f:
        out = f.name
    try:
        rust_examples.run("full_car_reference", [*args, f"out={out}"])
        data = np.genfromtxt(out, delimiter=",", names=True)
    finally:
        os.remove(out)
    return {name: data[name] for name in data.dtype.names}
