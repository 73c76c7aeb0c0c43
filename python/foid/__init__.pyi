# Type stubs of the package foid (the extension module's functions and Client, re-exported).
# tests/python/test_stubs.py checks that they name what the package holds, with the same
# parameters.
import os
from types import TracebackType
from typing import Any, Callable, Dict, Optional, Sequence, Type, Union

from foid.errors import FoidError as FoidError
from foid.errors import InternalError as InternalError
from foid.errors import JobFailed as JobFailed
from foid.errors import NoDaemon as NoDaemon
from foid.errors import NotFinished as NotFinished
from foid.errors import NotFound as NotFound
from foid.errors import NotPermitted as NotPermitted
from foid.errors import SpecError as SpecError

__version__: str

_Spec = Union[Dict[str, Any], str, os.PathLike]
_ArrayLike = Any  # a numpy array or a (nested) list of numbers

def run(spec: _Spec, *, u: Optional[_ArrayLike] = ..., y: Optional[_ArrayLike] = ...,
        t: Optional[_ArrayLike] = ...,
        progress: Optional[Callable[[float], None]] = ...) -> Dict[str, Any]: ...
def model(spec: _Spec) -> Dict[str, Any]: ...

class Client:
    def __init__(self, domain: Optional[int] = ..., security: Optional[str] = ...,
                 timeout: float = ..., daemon: Optional[str] = ...) -> None: ...
    def health(self) -> Dict[str, Any]: ...
    def submit(self, spec: _Spec, *, u: Optional[_ArrayLike] = ..., y: Optional[_ArrayLike] = ...,
               t: Optional[_ArrayLike] = ..., spread: bool = ..., request_id: str = ...) -> str: ...
    def status(self, job: str) -> Dict[str, Any]: ...
    def wait(self, job: str, *,
             progress: Optional[Callable[[float, str, str], None]] = ...,
             max_wait: Optional[float] = ...) -> Dict[str, Any]: ...
    def result(self, job: str) -> Dict[str, Any]: ...
    def list(self, *, kind: Optional[str] = ..., status: Optional[str] = ..., limit: int = ...,
             offset: int = ..., parts: bool = ...) -> Dict[str, Any]: ...
    def query(self, where: Union[None, str, Sequence[str]] = ..., *, kind: Optional[str] = ...,
              status: Optional[str] = ..., objective: Optional[str] = ..., limit: int = ...,
              offset: int = ..., include_results: bool = ..., parts: bool = ...) -> Dict[str, Any]: ...
    def cancel(self, job: str) -> Dict[str, Any]: ...
    def close(self) -> None: ...
    def __enter__(self) -> "Client": ...
    def __exit__(self, kind: Optional[Type[BaseException]], value: Optional[BaseException],
                 traceback: Optional[TracebackType]) -> None: ...
