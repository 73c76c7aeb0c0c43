"""foid from Python: optimal input design and identification of fractional-order systems.

In-process jobs, as ``foid run`` and ``foid model`` (the spec a dict in the JSON contract of
docs/job-spec.md, the result a dict with numpy arrays)::

    import foid
    result = foid.run({"kind": "design", "plant": {"gain": 1, "time_constant": 1, "alpha": 1.0},
                       "design": {"objective": "A", "power_bound": 1}})
    result["result"]["spectrum"]["c"]          # numpy.ndarray

The service (foidd), as ``foid submit`` / ``wait`` / ``result``::

    with foid.Client() as client:
        job = client.submit(spec)
        result = client.wait(job, progress=lambda fraction, state, message: print(fraction))

Errors are exceptions (foid.errors): SpecError (.field, .rule), JobFailed (.error, .result),
NoDaemon, NotPermitted, NotFound, NotFinished, InternalError; all are FoidError.
See docs/python.md.
"""

from foid._foid import Client, __version__, model, run
from foid.errors import (FoidError, InternalError, JobFailed, NoDaemon, NotFinished, NotFound,
                         NotPermitted, SpecError)

__all__ = [
    "Client", "FoidError", "InternalError", "JobFailed", "NoDaemon", "NotFinished", "NotFound",
    "NotPermitted", "SpecError", "__version__", "model", "run",
]
