"""Shared by the fmpy tests: they need the packaged FMU and fail, rather than skip, without it."""

import os
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]


def pytest_sessionstart(session):
    fmu = Path(os.environ.get("AEROELASTIC_FMU", ROOT / "target" / "fmu" / "2.0" / "AeroelasticWing.fmu"))
    if not fmu.is_file():
        pytest.exit(f"no FMU at {fmu}: run `cargo build-fmu` first", returncode=1)
