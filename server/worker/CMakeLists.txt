# The worker processes and their supervisor (filled in by the worker work).
