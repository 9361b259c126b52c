# The tiny configuration of the workflow tests: every step runs, on few cases and short
# time grids, so that a whole build takes well under a minute on two cores. Laid over
# config/config.yaml.
single_axis:
  k: [1.0, 100.0]
  lam: [0.5, 5.0]
  n_t: 301
  n_gamma: 101
  rtol: 1.0e-9
  atol: 1.0e-10
  error_target: 1.0e-6
  fidelity_zeta: [0.5]
  fidelity_n_t: 4001
linearity:
  omega0_wide: [1.0, 10.0]
  lam_wide: [0.0, 0.5, 5.0]
  n_zeta: 40
  n_E: 20
frequency_response:
  zeta: [0.05, 0.7071]
  n_x: 101
  n_zeta: 60
dual_axis:
  rtol: 1.0e-8
  atol: 1.0e-10
  n_t: 401
  energy_drift_target: 1.0e-7
  tolerance_target: 1.0e-6
  stationary: {t_end: 2.0, q0: [[0.1, 0.0, 0.0], [0.05, -0.1, 0.3]]}
  revolving: {gamma: 1.0, t_end: 4.0}
  revolving_spinning: {gammas: [1.0, 5.0], t_end: 4.0}
  damped: {c: [0.0, 1.0], q0: [0.1, 0.05, 0.3], t_end: 4.0}
  animation: {gamma: 5.0, frames: 4, fps: 4, snapshot_time: 1.0}
  nonlinearity: {amplitudes: [0.002, 0.004, 0.032, 0.128], t_end: 4.0, fit_max: 0.005}
  cross_axis: {mismatch: [0.0, 0.1, 0.5]}
sweep:
  default: {k: [10.0], c: [3.0], F: [0.01, 1.0]}
  linear_limit_rtol: 1.0e-2
  n_t: 401
  n_scan: 5
  xtol: 1.0e-3
