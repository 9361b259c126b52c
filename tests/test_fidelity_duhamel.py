"""The Duhamel integral: an independent route to the single-axis response from rest."""

import numpy as np
import pytest

from mems_accel import fidelity, forcing, single_axis


@pytest.mark.parametrize("omega0,lam", [(2.0, 0.3), (1.0, 1.0), (1.0, 3.0)])
def test_duhamel_integral_equals_the_closed_form_response(omega0, lam):
    """Under f₁ = F sin γt from rest the closed form of single_axis.response is exact."""
    gamma, F = 1.7, 0.8
    drive = forcing.sinusoidal(F=F, gamma=gamma)
    t = np.linspace(0.2, 6.0, 7)
    q, _ = single_axis.response(omega0=omega0, lam=lam, gamma=gamma, t=t, F=F)
    epsabs, epsrel = 1e-13, 1e-12  # asked of the quadrature [m, 1]
    q_duhamel = fidelity.duhamel(omega0, lam, drive.fddot_scalar, t, epsabs=epsabs, epsrel=epsrel)
    # The quadrature's error is an estimate, not a bound: admit 10 times what was asked.
    assert np.max(np.abs(q_duhamel - q)) <= 10 * (epsrel * np.max(np.abs(q)) + epsabs)
