"""The documented install (docs/python.md): `cmake --install BUILD --component python` puts a
package that imports and runs with nothing of the build tree on the path."""

import glob
import os
import subprocess
import sys

from conftest import EXAMPLES

BINARY_DIR = os.environ["FOID_BINARY_DIR"]

CHECK = """
import json, sys
import foid
assert foid.__file__.startswith(sys.argv[1]), foid.__file__
with open(sys.argv[2]) as file:
    result = foid.run(json.load(file))
print(foid.__version__, result["status"])
"""


def test_the_installed_package_imports_and_runs(tmp_path):
    install = subprocess.run(["cmake", "--install", BINARY_DIR, "--component", "python"],
                             capture_output=True, text=True, env={**os.environ, "DESTDIR": str(tmp_path)})
    assert install.returncode == 0, install.stdout + install.stderr
    [package] = glob.glob(str(tmp_path / "**" / "foid" / "__init__.py"), recursive=True)
    site = os.path.dirname(os.path.dirname(package))
    assert os.path.isfile(os.path.join(site, "foid", "__init__.pyi"))
    environment = {key: value for key, value in os.environ.items() if key != "PYTHONPATH"}
    run = subprocess.run([sys.executable, "-c", CHECK, site, os.path.join(EXAMPLES, "design_alpha_1.0.json")],
                         capture_output=True, text=True, env={**environment, "PYTHONPATH": site}, cwd=tmp_path)
    assert run.returncode == 0, run.stderr
    assert run.stdout.split() == [__import__("foid").__version__, "done"]
