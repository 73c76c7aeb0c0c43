"""The ```python blocks of README.md and docs/python.md run as written (from the repository
root, with this build's package), as readme_commands_test runs the ```sh blocks. Blocks that
talk to foidd (foid.Client()) need a daemon on the user's domain: test_service.py makes the
same calls against a real foidd."""

import os
import re

import pytest

SOURCE = os.environ["FOID_SOURCE_DIR"]


def python_blocks(page):
    with open(os.path.join(SOURCE, page)) as file:
        text = file.read()
    return [(page, text[:match.start()].count("\n") + 1, match.group(1))
            for match in re.finditer(r"^```python\n(.*?)^```$", text, re.MULTILINE | re.DOTALL)]


BLOCKS = python_blocks("README.md") + python_blocks("docs/python.md")
IN_PROCESS = [block for block in BLOCKS if "Client(" not in block[2]]


def test_the_pages_have_python_blocks():
    assert len(IN_PROCESS) >= 3 and len(BLOCKS) > len(IN_PROCESS)


@pytest.mark.parametrize("page,line,code", IN_PROCESS, ids=[f"{page}:{line}" for page, line, _ in IN_PROCESS])
def test_a_python_block_runs(page, line, code, monkeypatch):
    monkeypatch.chdir(SOURCE)
    exec(compile(code, f"{page}:{line}", "exec"), {"__name__": "__doc_block__"})
