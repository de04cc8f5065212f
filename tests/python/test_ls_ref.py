"""The presets inside both FMUs as the layered standard FMI-LS-REF ships parameter sets:
extra/org.fmi-standard.fmi-ls-ref/ holds every preset and fmi-ls-manifest.xml, which is valid
against the standard's manifest schema (tests/schema/fmi-ls-ref-manifest.xsd, a transcription,
importing the fmi-ls attributes from the FMI 3.0 schema fmpy bundles) and lists each file with
role "parameter" and type application/x-ssp-parameter-set. Each shipped set is a valid SSV of the
FMU's own parameters (names, units, declared ranges), the one labelled "default" is the model
description's start values, and fmpy applying a set from inside the FMI 3.0 FMU gives the
command line's launch with that preset to 1e-9 of peak."""
import pathlib
import posixpath
import zipfile

import fmpy
import numpy as np
import pytest
from fmpy import simulate_fmu
from fmpy.ssp.ssd import read_ssv
from lxml import etree

from conftest import ROOT, cli_launch

FMUS = [ROOT / "target" / "fmu" / "ShoradLaunch.fmu", ROOT / "target" / "fmu" / "ShoradLaunch-fmi3.fmu"]
DIR = "extra/org.fmi-standard.fmi-ls-ref"
MANIFEST = f"{DIR}/fmi-ls-manifest.xml"
PRESETS = sorted(p.stem for p in (ROOT / "presets").glob("*.ssv"))
SSV_TYPE = "application/x-ssp-parameter-set"


XS = "{http://www.w3.org/2001/XMLSchema}"
FMI_LS = "http://fmi-standard.org/fmi-ls-manifest"


class Schema:
    """The transcribed schema under libxml2, plus the one rule libxml2 leaves out: the `fixed`
    value of an attribute use that refers to a global attribute (the fmi-ls attributes of the
    root) is not enforced by it, so it is checked here, from the same schema text."""

    def __init__(self):
        text = (ROOT / "tests" / "schema" / "fmi-ls-ref-manifest.xsd").read_text()
        base = pathlib.Path(fmpy.__file__).parent / "schema" / "fmi3" / "fmi3LayeredStandardManifest.xsd"
        assert base.is_file(), base
        tree = etree.fromstring(text.replace("FMI_LS_MANIFEST_XSD", base.as_uri()).encode())
        self.xsd = etree.XMLSchema(tree)
        root = tree.find(f"{XS}element[@name='fmiReferences']")
        self.fixed = {}
        for a in root.iter(f"{XS}attribute"):
            if a.get("ref") and a.get("fixed") is not None:
                prefix, local = a.get("ref").split(":")
                assert a.nsmap[prefix] == FMI_LS
                self.fixed[f"{{{FMI_LS}}}{local}"] = a.get("fixed")
        assert len(self.fixed) == 2, self.fixed

    def errors(self, doc):
        found = [] if self.xsd.validate(doc) else [str(e) for e in self.xsd.error_log]
        found += [f"{k} is {doc.get(k)!r}, fixed to {v!r}" for k, v in self.fixed.items() if doc.get(k) != v]
        return found


@pytest.fixture(scope="module")
def schema():
    return Schema()


def manifest_of(fmu):
    assert fmu.is_file(), f"{fmu} missing: run `cargo run --release` first"
    with zipfile.ZipFile(fmu) as z:
        return z.read(MANIFEST), set(z.namelist())


@pytest.mark.parametrize("fmu", FMUS, ids=lambda p: p.name)
def test_the_manifest_is_valid_and_lists_every_preset_as_a_parameter_set(fmu, schema):
    xml, names = manifest_of(fmu)
    doc = etree.fromstring(xml)
    assert schema.errors(doc) == []
    related = doc.findall("Related")
    assert sorted(pathlib.PurePosixPath(r.get("source")).stem for r in related) == PRESETS
    for r in related:
        assert r.get("role") == "parameter" and r.get("type") == SSV_TYPE, etree.tostring(r)
        assert r.get("description"), etree.tostring(r)
        # A relative URI, resolved against the manifest's folder, naming a file of the archive.
        target = posixpath.normpath(posixpath.join(DIR, r.get("source")))
        assert target in names, target
    shipped = {n for n in names if n.startswith(DIR + "/") and n.endswith(".ssv")}
    assert shipped == {f"{DIR}/{p}.ssv" for p in PRESETS}
    defaults = [r.get("source") for r in related if any(l.get("name") == "default" for l in r.findall("Label"))]
    assert defaults == ["rbs70.ssv"]


@pytest.mark.parametrize("change", [
    ('role="parameter"', 'role="parameters"'),
    ('source="rbs70.ssv" ', ""),
    ('fmi-ls:fmi-ls-name="org.fmi-standard.fmi-ls-ref"', 'fmi-ls:fmi-ls-name="org.fmi-standard.fmi-ls-refs"'),
    ('fmi-ls:fmi-ls-version="1.0.0-alpha.1" ', ""),
    ('fmi-ls-description="Layered', 'fmi-ls-description="The layered'),
    ("<Label ", "<Tag "),
], ids=["role", "source", "name", "version", "description", "element"])
def test_the_schema_refuses_a_broken_manifest(change, schema):
    xml, _ = manifest_of(FMUS[0])
    text = xml.decode()
    assert change[0] in text, change
    assert schema.errors(etree.fromstring(text.replace(change[0], change[1], 1).encode()))


@pytest.mark.parametrize("fmu", FMUS, ids=lambda p: p.name)
def test_each_shipped_set_is_a_valid_ssv_of_the_fmus_parameters(fmu, tmp_path):
    md = fmpy.read_model_description(str(fmu))
    variables = {v.name: v for v in md.modelVariables}
    with zipfile.ZipFile(fmu) as z:
        z.extractall(tmp_path)
    for name in PRESETS:
        ps = read_ssv(str(tmp_path / DIR / f"{name}.ssv"), validate=True)
        assert len(ps.parameters) == 27, name
        for p in ps.parameters:
            v = variables[p.name]
            assert v.causality == "parameter", (name, p.name)
            assert p.unit == v.unit, (name, p.name, p.unit, v.unit)
            x = float(p.value)
            lo = float(v.min) if v.min is not None else -np.inf
            hi = float(v.max) if v.max is not None else np.inf
            assert lo <= x <= hi, (name, p.name, x, lo, hi)
        if name == "rbs70":
            # The default set is the FMU's start values, to the digits the .ssv gives.
            for p in ps.parameters:
                start = float(variables[p.name].start)
                assert abs(float(p.value) - start) <= 1e-12 * abs(start), (p.name, p.value, start)
            assert {p.name for p in ps.parameters} == {n for n, v in variables.items() if v.causality == "parameter"}


@pytest.mark.parametrize("name", PRESETS)
def test_fmpy_applying_a_set_from_inside_the_fmi3_fmu_gives_the_clis_launch(name, tmp_path):
    fmu = FMUS[1]
    with zipfile.ZipFile(fmu) as z:
        (tmp_path / "set.ssv").write_bytes(z.read(f"{DIR}/{name}.ssv"))
    values = {p.name: float(p.value) for p in read_ssv(str(tmp_path / "set.ssv")).parameters}
    cli = cli_launch(name, tmp_path, tolerance=1e-10, stop=1)
    names = [n for n in cli if n not in ("time", "missile.travelled")]
    r = simulate_fmu(str(fmu), stop_time=1.0, output_interval=1e-3, relative_tolerance=1e-10,
                     start_values=values, output=names)
    assert len(r) == len(cli["time"])
    worst = max(np.max(np.abs(r[n] - cli[n])) / max(np.max(np.abs(cli[n])), 1e-300) for n in names)
    assert worst <= 1e-9, (name, worst)
