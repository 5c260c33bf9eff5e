"""The repository's Rust examples (examples/*.rs) run from Python, e.g. the exact monolithic
references the co-simulations are checked against.

EHSA_EXAMPLE_PROFILE names the cargo profile they are built in: release by default (the
reports' long runs); the Python tests use dev (tests/python/conftest.py), which
`cargo test --workspace` has built already in the test command, where release would
build them again, with fat LTO, for about two minutes. Both profiles compute the same
numbers: neither allows fast-math, and the physics crate is optimised in both."""

import os
import subprocess

from . import paths


def run(name, args, **kwargs):
    """`cargo run --example NAME -- ARGS` from the repository root, checked;
    `kwargs` go to subprocess.run (capture_output, text, ...)."""
    profile = os.environ.get("EHSA_EXAMPLE_PROFILE", "release")
    command = ["cargo", "run", "--quiet", "--profile", profile, "--example", name, "--", *args]
    return subprocess.run(command, cwd=str(paths.ROOT), check=True, **kwargs)
