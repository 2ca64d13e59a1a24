"""variables() is `bearing variables --json`; the FMUs inside the wheel load in fmpy and give
the bits the package's simulate gives."""

import json

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu

import bearing_fmu as bf
from conftest import cli_error

H = 1.0 / 51200


def test_variables_is_the_cli_json(cli):
    assert bf.variables() == json.loads(cli("variables", "--json").stdout)
    rb = bf.variables(model="RollingBearing")
    assert rb == json.loads(cli("variables", "--json", "--model", "RollingBearing").stdout)
    assert {"shaft.speed", "sensor.ay", "fault.width"} <= {v["name"] for v in rb}


def test_an_unknown_model_is_the_cli_error(cli):
    want = cli_error(cli, "variables", "--model", "Gearbox")
    with pytest.raises(bf.BearingError) as e:
        bf.variables(model="Gearbox")
    assert str(e.value) == want


@pytest.mark.parametrize("fmi_version", [2, 3])
def test_the_packaged_fmu_simulates_in_fmpy_as_the_package_does(fmi_version):
    path = bf.fmu_path("RollingBearing", fmi_version=fmi_version)
    assert path.is_file() and path.suffix == ".fmu"
    md = read_model_description(str(path))
    assert md.fmiVersion.startswith(str(fmi_version))
    # every output of the table is an output of the FMU
    outputs = {v.name for v in md.modelVariables if v.causality == "output"}
    table = {v["name"] for v in bf.variables(model="RollingBearing") if v["causality"] == "output"}
    assert table <= outputs
    start = {"load.y": 300.0, "sensor.noise_rms": 0.5}
    r = simulate_fmu(str(path), stop_time=256 * H, output_interval=H, start_values=start,
                     output=["sensor.ay"])
    t, y = bf.simulate(duration=256 * H, set=start)
    # an FMI host and the package drive the same Simulation: the same bits
    assert np.array_equal(r["sensor.ay"], y["sensor.ay"])


def test_the_bearing_element_fmus_are_packaged_too():
    for v in (2, 3):
        md = read_model_description(str(bf.fmu_path("BearingElement", fmi_version=v)))
        assert md.coSimulation.modelIdentifier == "BearingElement"
