"""D1Q3 LBGK advection–diffusion with entropy tracking (thesis App. C, spec seed-ch5 §7.4)."""

import math

import numpy as np
import pytest

from taichi_flow.lbm.advection_diffusion import AdvectionDiffusionD1Q3

N, LENGTH, U, C = 4000, 1.0, 0.1, 2.0


def _run(tau):
    x = (np.arange(N) + 0.5) * LENGTH / N
    rho0 = ((x >= 1 / 3) & (x <= 2 / 3)).astype(float)
    solver = AdvectionDiffusionD1Q3(rho0, LENGTH, U, C, tau)
    h0 = solver.entropy()
    steps = int(round(10.0 / solver.dt))  # t = 10 s: one full period of advection
    solver.step(steps)
    nu, t = solver.viscosity, solver.time
    s = math.sqrt(4 * nu * t)
    erf = np.vectorize(math.erf)
    # exact: the box advected by u t (= 1 m, one period) and diffused
    shifted = (x - U * t) % LENGTH
    exact = 0.5 * (erf((shifted - 1 / 3) / s) - erf((shifted - 2 / 3) / s))
    rho = solver.density()
    return solver, rho0, rho, exact, h0


@pytest.mark.parametrize("tau", [0.51, 0.501])
def test_entropy_identity_mass_and_erf_profile(f64, tau):
    solver, rho0, rho, exact, h0 = _run(tau)
    stats = solver.entropy_stats()
    assert stats["max_identity_residual"] < 1e-13  # eq. C.3.17 closed to round-off
    assert stats["max_dissipation"] <= 1e-15  # τ > ½: entropy never produced locally
    assert stats["entropy"] < h0
    assert rho.sum() == pytest.approx(rho0.sum(), rel=1e-13)  # mass to round-off
    l1 = np.abs(rho - exact).mean()
    if tau == 0.51:
        assert l1 < 5e-4  # spec re-run: 2.1e-4
        assert rho.min() > -1e-3
    else:
        # the quadratic entropy decays, yet positivity is lost at the jumps (reported, not hidden)
        assert l1 < 3e-3  # spec re-run: 1.6e-3
        assert rho.min() < -0.03 and rho.max() > 1.03


def test_convexity_limit_is_refused():
    with pytest.raises(ValueError, match="2c/3"):
        AdvectionDiffusionD1Q3(np.ones(10), 1.0, 1.5, 2.0, 0.6)
