"""Shared by the fmpy tests: they need the packaged FMU and fail, rather than skip, without it.

Every test finds the FMU through ``wingfmu.fmu_path()`` ($AEROELASTIC_FMU, else
target/fmu/2.0/AeroelasticWing.fmu), the helper the example scripts use too.
"""

import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "examples"))

import wingfmu  # noqa: E402


def pytest_sessionstart(session):
    fmu = wingfmu.fmu_path()
    if not fmu.is_file():
        pytest.exit(f"no FMU at {fmu}: run `cargo build-fmu` first", returncode=1)


@pytest.fixture(scope="session")
def fmu():
    """The path of the packaged FMU, as a string (what fmpy's functions take)."""
    return str(wingfmu.fmu_path())
