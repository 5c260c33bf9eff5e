"""Fixtures for the BallScrewEHSA FMU tests. The suite never builds the FMU: it tests
target/fmu/BallScrewEHSA.fmu as `cargo fmu` left it (build/test.sh runs `cargo fmu`
first). Everything else comes from the ehsa_fmu package (python/ehsa_fmu), installed into
target/venv by build/venv.sh: `from ehsa_fmu import reference as ref`."""

import os

import fmpy
import pytest
from ehsa_fmu import paths
from ehsa_fmu.fmu import FmuInstance

FMU_PATH = paths.fmu("BallScrewEHSA")

# The Rust reference examples in the dev profile, which `cargo test --workspace` has built
# before pytest in the test command (python/ehsa_fmu/rust_examples.py says why).
os.environ.setdefault("EHSA_EXAMPLE_PROFILE", "dev")


# --- the FMU -----------------------------------------------------------------


def require(path):
    """The path as a string, or the test fails saying how to build it."""
    if not path.is_file():
        pytest.fail(
            f"{paths.relative(path)} is missing: run `cargo fmu` first (build/test.sh does), from the repository root",
            pytrace=False,
        )
    return str(path)


@pytest.fixture(scope="session")
def fmu_path():
    return require(FMU_PATH)


@pytest.fixture(scope="session")
def wheel_fmu():
    """QuarterCarRoad.fmu, the co-simulation's other FMU."""
    return require(paths.fmu("QuarterCarRoad"))


@pytest.fixture(scope="session")
def model_description(fmu_path):
    return fmpy.read_model_description(fmu_path, validate=True)


@pytest.fixture(scope="session")
def unzipdir(fmu_path, tmp_path_factory):
    return fmpy.extract(fmu_path, unzipdir=str(tmp_path_factory.mktemp("fmu")))


@pytest.fixture(scope="session")
def vrs(model_description):
    """Variable name -> value reference."""
    return {v.name: v.valueReference for v in model_description.modelVariables}


@pytest.fixture
def make_slave(fmu_path, model_description, unzipdir):
    """Makes FmuInstances of BallScrewEHSA.fmu (sharing the session's unpacked FMU), all
    freed at the end of the test."""
    made = []

    def make(**kwargs):
        s = FmuInstance(fmu_path, model_description=model_description, unzipdir=unzipdir, **kwargs)
        made.append(s)
        return s

    yield make
    for s in reversed(made):
        s.free()


def pytest_report_header(config):
    return f"FMU under test: {paths.relative(FMU_PATH)} (exists: {FMU_PATH.is_file()})"
