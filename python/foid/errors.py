"""The errors of foid as exceptions, one for each exit code of the ``foid`` command line.

Every one carries ``field`` and ``rule`` (what the CLI prints as ``field: rule``) and
``exit_code`` (what ``foid`` would have exited with, docs/client.md "Exit codes and errors").
"""

from typing import Optional


class FoidError(Exception):
    """Base of every foid error: ``field`` names what was wrong, ``rule`` what it broke."""

    exit_code = 3

    def __init__(self, field: str, rule: str) -> None:
        super().__init__(f"{field}: {rule}")
        self.field = field
        self.rule = rule


class JobFailed(FoidError):
    """The job ran and failed, or was cancelled (exit code 1).

    ``error`` is the job's ``{"field", "rule"}``, ``status`` is ``"failed"`` or
    ``"cancelled"`` and ``result`` the whole result document (what it produced before it
    ended, its setup and model).
    """

    exit_code = 1

    def __init__(self, field: str, rule: str, status: str = "failed",
                 result: Optional[dict] = None) -> None:
        super().__init__(field, rule)
        self.error = {"field": field, "rule": rule}
        self.status = status
        self.result = result


class SpecError(FoidError, ValueError):
    """The spec, its data or an argument broke a rule (exit code 2), here or at foidd."""

    exit_code = 2


class InternalError(FoidError, RuntimeError):
    """A bug or an I/O failure in foid or foidd (exit code 3)."""

    exit_code = 3


class NotFound(FoidError, LookupError):
    """No job has that id (exit code 4)."""

    exit_code = 4


class NoDaemon(FoidError, ConnectionError):
    """No foidd answered within the client's timeout (exit code 5)."""

    exit_code = 5


class NotFinished(FoidError):
    """The job has not finished: its result was asked for, or ``wait`` gave up (exit code 6)."""

    exit_code = 6


class NotPermitted(FoidError, PermissionError):
    """This DDS Security identity's role forbids the call, e.g. a viewer's submit (exit code 7)."""

    exit_code = 7

