"""Thermomechanical noise against the route through the damper's force noise."""

import numpy as np
import pytest
from scipy.constants import Boltzmann

from mems_accel import noise


@pytest.mark.parametrize(
    "m,omega0,Q,T", [(1e-9, 2 * np.pi * 42e3, 5.0, 300.0), (2e-7, 1e4, 1e3, 77.0)]
)
def test_brownian_acceleration_through_the_damping_coefficient(m, omega0, Q, T):
    b = m * omega0 / Q  # damping coefficient [N s/m]
    force = np.sqrt(4 * Boltzmann * T * b)  # force noise [N Hz^-1/2]
    assert noise.brownian_acceleration(m, omega0, Q, T) == pytest.approx(force / m, rel=1e-14)


def test_brownian_acceleration_scaling_laws():
    a = noise.brownian_acceleration(1e-9, 1e5, 10.0)
    assert noise.brownian_acceleration(4e-9, 1e5, 10.0) == pytest.approx(a / 2, rel=1e-14)
    assert noise.brownian_acceleration(1e-9, 4e5, 10.0) == pytest.approx(2 * a, rel=1e-14)
    assert noise.brownian_acceleration(1e-9, 1e5, 40.0) == pytest.approx(a / 2, rel=1e-14)
    assert noise.brownian_acceleration(1e-9, 1e5, 10.0, T=1200.0) == pytest.approx(2 * a, rel=1e-14)


def test_brownian_acceleration_names_bad_arguments():
    with pytest.raises(ValueError, match="`Q`"):
        noise.brownian_acceleration(1e-9, 1e5, 0.0)
    with pytest.raises(ValueError, match="`m`"):
        noise.brownian_acceleration(-1.0, 1e5, 1.0)
