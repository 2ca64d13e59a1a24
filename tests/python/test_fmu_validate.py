"""Both FMUs pass `fmpy validate` and `fmutool -check`; value references are unique per type
(neither tool checks that for FMI 2)."""

import subprocess
import sys
import zipfile
from collections import Counter
from pathlib import Path

import pytest
from fmpy import read_model_description
from fmpy.validation import validate_fmu

MODELS = ["RollingBearing", "BearingElement"]
BIN = Path(sys.executable).parent


@pytest.mark.parametrize("model", MODELS)
def test_fmpy_validate_finds_no_problems(built, model):
    assert validate_fmu(str(built[model])) == []
    cli = subprocess.run([str(BIN / "fmpy"), "validate", str(built[model])], capture_output=True, text=True)
    assert cli.returncode == 0, cli.stdout + cli.stderr
    assert "No problems found" in cli.stdout


@pytest.mark.parametrize("model", MODELS)
def test_fmutool_check_reports_no_errors(built, model):
    out = subprocess.run([str(BIN / "fmutool"), "-input", str(built[model]), "-check"],
                         capture_output=True, text=True)
    text = out.stdout + out.stderr
    assert out.returncode == 0, text
    assert "compliant with FMI-2.0" in text, text
    assert "No semantic error" in text, text
    assert "ERROR" not in text.upper().replace("NO SEMANTIC ERROR", ""), text


@pytest.mark.parametrize("model", MODELS)
def test_value_references_unique_per_type(built, model):
    md = read_model_description(str(built[model]))
    # enumerations share the Integer value-reference space in FMI 2
    kind = {"Enumeration": "Integer"}
    refs = Counter((kind.get(v.type, v.type), v.valueReference) for v in md.modelVariables)
    dupes = [k for k, n in refs.items() if n > 1]
    assert dupes == []
    names = Counter(v.name for v in md.modelVariables)
    assert [n for n, c in names.items() if c > 1] == []


@pytest.mark.parametrize("model", MODELS)
def test_fmu_layout_and_documentation(built, model):
    with zipfile.ZipFile(built[model]) as z:
        assert sorted(z.namelist()) == sorted([
            "modelDescription.xml", f"binaries/linux64/{model}.so", f"binaries/win64/{model}.dll",
            f"binaries/aarch64-linux/{model}.so", f"binaries/darwin64/{model}.dylib",
            "documentation/index.html"])
        html = z.read("documentation/index.html").decode()
        md_xml = z.read("modelDescription.xml").decode()
    md = read_model_description(str(built[model]))
    assert md.coSimulation.modelIdentifier == model
    for v in md.modelVariables:
        assert f"<code>{v.name}</code>" in html
        if v.start is not None:
            assert f"<td>{v.start}</td>" in html, v.name
    checked_in = (Path(__file__).resolve().parents[2] / "modelDescription" / f"{model}.xml").read_text()
    assert md_xml == checked_in


def test_model_structure(built):
    md = read_model_description(str(built["BearingElement"]))
    outputs = {u.variable.name: u for u in md.outputs}
    deps = {d.name for d in outputs["journal.fx"].dependencies}
    assert deps == {"journal.x", "journal.y"}
    assert {d.name for d in outputs["freq.bpfo"].dependencies} == {"shaft.speed"}
    assert outputs["sensor.ay"].dependencies == []
    initial = {u.variable.name for u in md.initialUnknowns}
    assert "contact.stiffness_used" in initial
    assert set(outputs) <= initial
    assert md.coSimulation.providesDirectionalDerivative
    de = md.defaultExperiment
    assert (float(de.startTime), float(de.stopTime), float(de.stepSize)) == (0.0, 1.0, 1.953125e-05)
    assert float(de.tolerance) > 0
    rig = read_model_description(str(built["RollingBearing"]))
    assert not rig.coSimulation.providesDirectionalDerivative
    assert md.guid != rig.guid


@pytest.mark.parametrize("header", ["fmi2Functions.h", "fmi2FunctionTypes.h", "fmi2TypesPlatform.h",
                                    "fmi3Functions.h", "fmi3FunctionTypes.h", "fmi3PlatformTypes.h"])
def test_vendored_fmi_headers_are_the_official_ones(header):
    import fmpy
    official = Path(fmpy.__file__).parent / "c-code" / header
    vendored = Path(__file__).resolve().parents[2] / "include" / header
    assert vendored.read_bytes() == official.read_bytes()
