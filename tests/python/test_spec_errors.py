"""A spec that breaks a rule raises SpecError naming the field and the rule, the very field and
rule `foid run` reports (tests/hostile/cases.json), whether it comes as a file or as a dict."""

import json
import math
import os

import numpy
import pytest

import foid
from conftest import HOSTILE, example

with open(os.path.join(HOSTILE, "cases.json")) as cases_file:
    CASES = json.load(cases_file)["specs"]


@pytest.mark.parametrize("case", CASES, ids=[case["file"] for case in CASES])
def test_a_hostile_spec_file_raises_what_foid_run_reports(case):
    with pytest.raises(foid.SpecError) as raised:
        foid.run(os.path.join(HOSTILE, case["file"]))
    assert raised.value.field == case["field"]
    assert case["rule"] in raised.value.rule
    assert raised.value.exit_code == 2


def refuse_constant(name):
    raise ValueError(f"{name} is no JSON")


def python_readable(case):
    """Cases whose file Python's json reads as the same document foid reads: not the syntax
    errors, bad UTF-8 or NaN / Infinity literals (Python accepts those; JSON does not)."""
    try:
        with open(os.path.join(HOSTILE, case["file"]), encoding="utf-8") as file:
            json.load(file, parse_constant=refuse_constant)
    except (ValueError, UnicodeDecodeError):
        return False
    return True


# A str is the path of a spec file to foid.run, not a document: document_string.json is one.
DICT_CASES = [case for case in CASES
              if python_readable(case) and case["file"] != "specs/document_string.json"]


@pytest.mark.parametrize("case", DICT_CASES, ids=[case["file"] for case in DICT_CASES])
def test_a_hostile_spec_as_a_dict_raises_the_same_field(case):
    with open(os.path.join(HOSTILE, case["file"])) as file:
        spec = json.load(file)
    with pytest.raises(foid.SpecError) as raised:
        foid.run(spec)
    assert raised.value.field == case["field"]
    assert case["rule"] in raised.value.rule


def identify_spec():
    spec = example("identify_alpha_0.9.json")
    del spec["data"]
    return spec


def test_a_nan_in_an_array_names_its_element():
    with pytest.raises(foid.SpecError) as raised:
        foid.run(identify_spec(), u=numpy.array([1.0, math.nan, 2.0]), y=[0.0, 1.0, 2.0])
    assert raised.value.field == "data.u[1]"
    assert "finite" in raised.value.rule


def test_a_value_json_cannot_hold_names_its_path():
    spec = example("design_alpha_1.0.json")
    spec["design"]["fir_length"] = {20}
    with pytest.raises(foid.SpecError) as raised:
        foid.run(spec)
    assert raised.value.field == "design.fir_length"
    assert "set" in raised.value.rule


def test_data_in_the_spec_and_as_arrays_is_refused():
    spec = example("identify_alpha_0.9.json")
    with pytest.raises(foid.SpecError) as raised:
        foid.run(spec, u=[1.0, 2.0], y=[1.0, 2.0])
    assert raised.value.field == "data"


def test_u_without_y_is_refused():
    with pytest.raises(foid.SpecError) as raised:
        foid.run(identify_spec(), u=[1.0, 2.0])
    assert raised.value.field == "y"


def test_data_of_different_lengths_is_the_cores_rule():
    with pytest.raises(foid.SpecError) as raised:
        foid.run(identify_spec(), u=numpy.zeros(10), y=numpy.zeros(9))
    assert raised.value.field == "data" and "equal lengths" in raised.value.rule


def test_spec_error_is_a_value_error_and_a_foid_error():
    with pytest.raises(ValueError):
        foid.run({"kind": "nonsense"})
    with pytest.raises(foid.FoidError):
        foid.model({"plant": {"gain": 1, "time_constant": 1, "alpha": -1}})
