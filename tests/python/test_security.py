"""DDS Security identities (`foid security init`): a viewer may not submit or cancel, and says
so with NotPermitted before any daemon is asked, as `foid submit` exits 7."""

import json
import os
import subprocess
import sys

import pytest

from conftest import DOMAIN, cli, example

# Cyclone DDS mixes up the permissions of participants with different identities in one
# process (tests/server/daemon_security_test.cc), so each identity runs in a process of its own.
AS_IDENTITY = """
import json, sys
import foid
identity, call, spec = sys.argv[1], sys.argv[2], json.loads(sys.argv[3])
client = foid.Client(domain=int(sys.argv[4]), security=identity, timeout=2.0)
try:
    client.submit(spec) if call == "submit" else client.cancel("00000000-0000-4000-8000-000000000000")
except foid.FoidError as error:
    print(json.dumps({"kind": type(error).__name__, "field": error.field, "rule": error.rule,
                      "exit_code": error.exit_code}))
"""


@pytest.fixture(scope="module")
def project(tmp_path_factory):
    folder = str(tmp_path_factory.mktemp("security") / "project")
    cli("security", "init", folder)
    return folder


@pytest.mark.parametrize("call", ["submit", "cancel"])
def test_a_viewer_is_not_permitted(project, call):
    run = subprocess.run([sys.executable, "-c", AS_IDENTITY, os.path.join(project, "viewer"), call,
                          json.dumps(example("design_alpha_1.0.json")), str(DOMAIN)],
                         capture_output=True, text=True, timeout=60)
    assert run.returncode == 0, run.stderr
    error = json.loads(run.stdout)
    assert error["kind"] == "NotPermitted" and error["exit_code"] == 7
    assert error["field"] == "permissions"


def test_a_folder_that_is_no_identity_is_a_spec_error(tmp_path):
    import foid
    with pytest.raises(foid.SpecError) as raised:
        foid.Client(domain=DOMAIN, security=str(tmp_path / "missing"))
    assert raised.value.field == "--security"
