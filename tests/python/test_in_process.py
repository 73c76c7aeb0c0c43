"""foid.run and foid.model against `foid run --json` and `foid model --json`: the same document
to the last bit (but for wall-clock times), numpy arrays where the document has numbers."""

import json
import os

import numpy
import pytest

import foid
from conftest import EXAMPLES, cli, example, foid_run_json, plain, small_experiment, without_times


def simulate_spec():
    spec = example("simulate_alpha_0.9.json")
    spec["simulation"] = {"method": "exact"}  # the exact recursion: milliseconds
    return spec


def identify_spec(simulated):
    spec = example("identify_alpha_0.9.json")
    spec["data"] = {"u": plain(simulated["result"]["simulation"]["u"]),
                    "y": plain(simulated["result"]["simulation"]["y"])}
    return spec


def design_spec():
    return example("design_alpha_1.0.json")


def advise_spec():
    spec = example("advise_alpha_0.9.json")
    spec["advise"] = {"max_pairs": 3}
    return spec


@pytest.mark.parametrize("make_spec", [simulate_spec, design_spec, advise_spec,
                                       lambda: small_experiment(runs=3, method="exact"),
                                       lambda: small_experiment(runs=2, method="cvode")],
                         ids=["simulate", "design", "advise", "experiment-exact", "experiment-cvode"])
def test_run_gives_the_numbers_of_foid_run(make_spec, tmp_path):
    spec = make_spec()
    result = foid.run(spec)
    assert result["status"] == "done"
    assert result["timing"]["seconds"] > 0
    assert without_times(result) == without_times(foid_run_json(spec, tmp_path))


def test_identify_from_arrays_is_identify_from_the_spec_and_from_foid_run(tmp_path):
    simulated = foid.run(simulate_spec())
    u = simulated["result"]["simulation"]["u"]
    y = simulated["result"]["simulation"]["y"]
    spec = example("identify_alpha_0.9.json")
    del spec["data"]
    from_arrays = foid.run(spec, u=u, y=y)
    from_lists = foid.run(identify_spec(simulated))
    expected = without_times(foid_run_json(identify_spec(simulated), tmp_path))
    assert without_times(from_arrays) == expected
    assert without_times(from_lists) == expected


def test_a_spec_file_runs_as_foid_run_runs_it(tmp_path):
    path = str(tmp_path / "design.json")
    with open(path, "w") as file:
        json.dump(design_spec(), file)
    assert without_times(foid.run(path)) == without_times(foid_run_json(design_spec(), tmp_path))


def test_a_job_that_fails_raises_job_failed_with_foid_runs_document(tmp_path):
    spec = design_spec()
    spec["design"]["power_bound"] = 0.5  # below the least-costly power of the application set
    with pytest.raises(foid.JobFailed) as failed:
        foid.run(spec)
    assert failed.value.field == "design.power_bound" and "least-costly power" in failed.value.rule
    assert failed.value.error == {"field": failed.value.field, "rule": failed.value.rule}
    assert failed.value.status == "failed" and failed.value.exit_code == 1
    assert without_times(failed.value.result) == without_times(foid_run_json(spec, tmp_path))


def test_model_is_foid_model(tmp_path):
    _, out = cli("model", os.path.join(EXAMPLES, "paper_model_alpha_0.9.json"), "--json")
    assert plain(foid.model(example("paper_model_alpha_0.9.json"))) == json.loads(out)


def test_numeric_arrays_are_numpy_arrays_of_their_shapes():
    simulated = foid.run(simulate_spec())["result"]
    for name in ("t", "u", "y"):
        signal = simulated["simulation"][name]
        assert isinstance(signal, numpy.ndarray) and signal.dtype == numpy.float64
        assert signal.shape == (500,)
    experiment = foid.run(small_experiment(runs=4))["result"]
    free = experiment["model"]["free"]  # α = 0.9, 1 pair, free numerator: b0, b1 of θ = [b0, b1, f1]
    assert free.dtype == numpy.int64 and free.tolist() == [0, 1]
    row = experiment["monte_carlo"]["table"][0]
    assert row["estimates"].dtype == numpy.float64 and row["estimates"].shape == (4, 3)  # runs × θ
    assert row["mape"].shape == (2,)  # per free parameter
    design = row["design"]
    assert design["fim"].shape == (2, 2) and design["covariance_bound"].shape == (2, 2)
    assert design["spectrum"]["c"].shape == (20,)  # fir_length
    assert experiment["model"]["state_space"]["a"].shape == (1, 1)  # one state: still a matrix


def test_numpy_inputs_of_any_numeric_dtype_are_read_as_numbers():
    spec = simulate_spec()
    spec["samples"] = numpy.int32(200)
    spec["noise_variance"] = numpy.float32(0.5)
    spec["model_ora"]["band"] = numpy.array([0.1, 100.0])
    as_numpy = foid.run(spec)
    spec.update(samples=200, noise_variance=float(numpy.float32(0.5)))
    spec["model_ora"]["band"] = [0.1, 100.0]
    assert without_times(as_numpy) == without_times(foid.run(spec))


def test_progress_rises_to_one():
    fractions = []
    foid.run(small_experiment(runs=3, method="cvode"), progress=fractions.append)
    assert fractions == sorted(fractions) and fractions[-1] == 1.0
    assert len(fractions) == 6  # one block per run and power bound


def test_version_is_foid_version():
    _, out = cli("--version")
    assert out.strip() == "foid " + foid.__version__
