import pytest

from solver import presets
from solver.nonlinear import critical_speed


@pytest.fixture(scope="session")
def wagon():
    """The ``indian-freight-empty`` preset (Kanoje et al. 2017, Table 1)."""
    return presets.load("indian-freight-empty")


STIFF_KPX = 1e7
"""N/m: the K_PX where the branch from the Hopf point never restabilises (issue 16)."""


@pytest.fixture(scope="session")
def stiff_kpx_wagon(wagon):
    """The preset with K_PX 1e7 N/m (test_continuation_stiff*.py)."""
    return wagon.with_overrides({"primary.longitudinal_stiffness": STIFF_KPX})


@pytest.fixture(scope="session")
def preset_fold(wagon, solver_results):
    """The preset's nonlinear critical speed by the default method (continuation, fold
    40.37 m/s, tracked hunting 39.93 m/s), computed once per run (test_continuation*.py)."""
    return solver_results(critical_speed, wagon)
