"""raildyn numerical core: rail-vehicle stability and curving models.

Pure numpy/scipy/pydantic; never imports from ``app``. Data flows one way:
spec (``solver.spec``) -> model (``solver.assembly``: bodies and elements) -> analysis -> result.
"""

from solver import compiled_cache

compiled_cache.install()  # before any kernel module is imported: see solver.compiled_cache
