"""Fixtures for the BallScrewEHSA FMU tests. The suite never builds the FMU:
it tests target/fmu/BallScrewEHSA.fmu as `cargo fmu` left it."""

import os
from pathlib import Path

import fmpy
import pytest

from fmu_harness import Slave

ROOT = Path(__file__).resolve().parents[2]
FMU_PATH = ROOT / "target" / "fmu" / "BallScrewEHSA.fmu"


# --- the FMU -----------------------------------------------------------------


@pytest.fixture(scope="session")
def fmu_path():
    if not FMU_PATH.is_file():
        pytest.fail(
            f"{FMU_PATH} is missing: run cargo fmu first "
            "(source build/venv.sh && cargo fmu, from the repository root)",
            pytrace=False,
        )
    return str(FMU_PATH)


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
def make_slave(model_description, unzipdir):
    made = []

    def make(**kwargs):
        s = Slave(model_description, unzipdir, **kwargs)
        made.append(s)
        return s

    yield make
    for s in reversed(made):
        s.free()


def pytest_report_header(config):
    return f"FMU under test: {FMU_PATH} (exists: {os.path.isfile(FMU_PATH)})"
