"""Shared by the fmpy tests: they need the packaged FMUs and fail, rather than skip, without them.

Every test finds the FMI 2.0 FMU through ``wingfmu.fmu_path()`` ($AEROELASTIC_FMU, else
target/fmu/2.0/AeroelasticWing.fmu), the helper the example scripts use too, and the FMI 3.0
FMU through ``fmu3_path()`` ($AEROELASTIC_FMU3, else target/fmu/3.0/AeroelasticWing.fmu).
"""

import os
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "examples"))

import wingfmu  # noqa: E402


FMU3_ENV = "AEROELASTIC_FMU3"


def fmu3_path() -> Path:
    """The FMI 3.0 FMU: $AEROELASTIC_FMU3, else the default build path."""
    return Path(os.environ.get(FMU3_ENV) or ROOT / "target" / "fmu" / "3.0" / "AeroelasticWing.fmu")


def pytest_sessionstart(session):
    for fmu in (wingfmu.fmu_path(), fmu3_path()):
        if not fmu.is_file():
            pytest.exit(f"no FMU at {fmu}: run `cargo build-fmu` first", returncode=1)


@pytest.fixture(scope="session")
def fmu():
    """The path of the packaged FMU, as a string (what fmpy's functions take)."""
    return str(wingfmu.fmu_path())


@pytest.fixture(scope="session")
def fmu3():
    """The path of the packaged FMI 3.0 FMU, as a string."""
    return str(fmu3_path())
