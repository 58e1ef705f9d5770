"""The packaged FMI 3.0 FMU under fmpy: valid, the same variables as the FMI 2.0 FMU, and the
same numbers.

Run from the repository root after `cargo build-fmu`:

    .venv/bin/python -m pytest tests/python

The FMUs come from $AEROELASTIC_FMU3 (else target/fmu/3.0/AeroelasticWing.fmu) and
$AEROELASTIC_FMU (else target/fmu/2.0/AeroelasticWing.fmu): the `fmu3` and `fmu` fixtures.
"""

import numpy as np
from fmpy import read_model_description, simulate_fmu
from fmpy.validation import validate_fmu

OUTPUTS = ["y", "alpha", "y_dot", "alpha_dot", "y_ddot", "alpha_ddot", "lift", "moment"]

# The seed's Fig. 8 case: hardening springs in a 15 m/s wind, 10 s in 1 ms steps.
FIG8 = dict(start_values={"xi": 0.09, "zeta": 50.0, "V_inf": 15.0}, stop_time=10.0, output_interval=1e-3)


def test_fmpy_finds_no_problems(fmu3):
    assert validate_fmu(fmu3) == []


def test_the_variables_are_those_of_the_fmi2_fmu(fmu, fmu3):
    def table(path):
        return {
            v.name: (v.valueReference, v.causality, v.variability, v.start,
                     v.unit or (v.declaredType.unit if v.declaredType else None))
            for v in read_model_description(path).modelVariables
        }

    fmi2, fmi3 = table(fmu), table(fmu3)
    time = fmi3.pop("time")
    assert time[1] == "independent" and time[0] not in {v[0] for v in fmi3.values()}
    assert fmi3.keys() == fmi2.keys()
    for name in fmi2:
        assert fmi3[name] == fmi2[name], name
    assert fmi3["alpha"][4] == "rad" and fmi3["m_T"][3] == "10.3"


def test_fig8_through_fmpy_gives_the_same_numbers_in_both_versions(fmu, fmu3):
    runs = [simulate_fmu(path, fmi_type="CoSimulation", output=OUTPUTS, **FIG8) for path in (fmu, fmu3)]
    fmi2, fmi3 = runs
    assert len(fmi3) == len(fmi2) == 10001
    for name in ["time", *OUTPUTS]:
        assert np.array_equal(fmi3[name], fmi2[name]), name
    # The limit cycle, not a decay: alpha still swings by degrees in the last second.
    assert np.max(np.abs(fmi3["alpha"][-1000:])) > np.radians(5.0)
