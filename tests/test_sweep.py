"""The dual-axis sweep (mems_accel.sweep): linear limit, breakdown flag, drive amplitude."""

import json
import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from conftest import ROOT, TINY, quick_sweep_spec, sweep_folder, workflow
from mems_accel import device, dual_axis, linearity, sweep
from mems_accel.packaging import PackagingMotion
from mems_accel.pipeline import config, paths
from mems_accel.records import Tolerances

_CONFIG = config.load(ROOT / paths.CONFIG, config.load_schema(ROOT / paths.SCHEMA))
SPEC, GEOMETRY = _CONFIG["sweep"], {g: _CONFIG["device"][g] for g in ("m", "h", "d")}
K, C = 10.0, 3.0  # the source report's springs; the damping of the broken-down point
OMEGA_T, LAM = math.sqrt(2 * K / GEOMETRY["m"]), C / GEOMETRY["m"]


def _device(k=K, c=C):
    """The grid point's device: springs `k`, damping `c`, the config's geometry."""
    return device.DualAxisDevice(k=k, c=c, **GEOMETRY)


def _linear_ratio(gamma):
    # Closed form of R ω_t²/(γ²F) for the linearised model: the single axis's A ω₀²/(γ²F).
    return OMEGA_T**2 / math.hypot(OMEGA_T**2 - gamma**2, 2 * LAM * gamma)


@pytest.mark.parametrize("gamma_over_omega_t", [0.3, 0.8, 1.2])
def test_orbit_ratio_tends_to_the_linear_one_at_second_order_in_the_drive(gamma_over_omega_t):
    gamma = gamma_over_omega_t * OMEGA_T
    solves = {F: sweep.orbit_ratio(gamma, _device(), F, SPEC) for F in (1e-4, 1e-3)}
    ratio = {F: s.ratio for F, s in solves.items()}
    # Forces odd in q, so ratio(F) = ratio(0) + b F² + O(F⁴): extrapolate to F = 0.
    extrapolated = (100 * ratio[1e-4] - ratio[1e-3]) / 99
    assert extrapolated == pytest.approx(_linear_ratio(gamma), rel=100 * SPEC["rtol"])
    excess = {F: r - _linear_ratio(gamma) for F, r in ratio.items()}
    assert excess[1e-3] / excess[1e-4] == pytest.approx(100, rel=0.05)
    assert not any(s.broken_down for s in solves.values())


@pytest.mark.slow
def test_gamma_max_tends_to_the_single_axis_value_as_the_drive_vanishes():
    single = float(linearity.gamma_max_exact(OMEGA_T, LAM, SPEC["E"]))
    found = {F: sweep.gamma_max(_device(), F, SPEC) for F in (1e-3, 0.1)}
    error = {F: abs(r.gamma_max / single - 1) for F, r in found.items()}
    # Stated tolerance of the linear limit; the bisection alone resolves γ to xtol·ω_t.
    assert SPEC["xtol"] * OMEGA_T / single < SPEC["linear_limit_rtol"]
    assert error[1e-3] <= SPEC["linear_limit_rtol"]
    assert error[0.1] > 10 * error[1e-3]  # the drive, not the solver, makes the difference
    assert all(r.physical for r in found.values())


@pytest.mark.slow
def test_a_broken_down_gamma_max_is_flagged_and_the_vertices_confirm_it():
    found = sweep.gamma_max(_device(), 1.0, SPEC)
    assert not found.physical
    gamma, solve = min(found.solves, key=lambda s: abs(s[0] - found.gamma_max))
    assert solve.broken_down
    # Independently of the model's own flag: rerun that orbit and look at the vertices.
    omega_t, period = OMEGA_T, 2 * math.pi / gamma
    t_end = max(SPEC["settle_periods"] * period, SPEC["settle_decay"] / LAM) + period
    q0, qdot0 = sweep._linear_orbit(omega_t, LAM, gamma, 1.0)
    run = dual_axis.simulate(
        PackagingMotion("revolving", gamma, 1.0),
        np.linspace(0, t_end, SPEC["n_t"]),
        dual_axis.InitialState(q0, qdot0),
        device=_device(),
        tolerances=Tolerances(SPEC["rtol"], SPEC["atol"]),
    )
    h, d = GEOMETRY["h"], GEOMETRY["d"]
    reach = max(
        np.max(np.abs(dual_axis.vertices_at(run.q[:, i], (0.0, 0.0, 0.0), h=h, d=d)[0]))
        for i in range(run.t.size)
    )
    assert reach > h / 2  # a corner of the proof mass is beyond the packaging wall


@pytest.mark.slow
def test_every_solve_is_recorded_once_with_its_flag_and_the_swing_is_the_orbits():
    point = sweep.run_point(_device(c=1.0), 1e-3, SPEC)
    assert point["physical"] and point["F_over_h"] == 1e-3
    assert len(point["solves"]) >= SPEC["n_scan"] // 2
    fields = {"gamma", "ratio", "broken_down", "max_rotation", "rotation_drift"}
    assert all(set(s) == fields for s in point["solves"])
    gammas = [s["gamma"] for s in point["solves"]]
    assert len(set(gammas)) == len(gammas)  # no frequency solved twice
    # The swing at γ_max from a solve of its own: R/h = ratio (γ/ω_t)² F/h, the ratio being
    # R ω_t²/(γ² F); at the end of the range the ratio is 1 ± E.
    again = sweep.orbit_ratio(point["gamma_max_dual"], _device(c=1.0), 1e-3, SPEC)
    swing = again.ratio * (point["gamma_max_dual"] / point["omega_t"]) ** 2 * 1e-3
    assert point["swing_over_h"] == pytest.approx(swing / GEOMETRY["h"], rel=1e-9)
    assert abs(again.ratio - 1) == pytest.approx(SPEC["E"], abs=1e-3)
    # The rotation recorded at γ_max is that solve's, not the largest over the scan.
    assert point["rotation_at_gamma_max"] == pytest.approx(again.max_rotation, rel=1e-9)
    assert point["rotation_drift_at_gamma_max"] == pytest.approx(again.rotation_drift, rel=1e-6)
    # At this drive the rotation is ~F² small: measured later, γ_max is the same to within the
    # linear limit's tolerance, once for each later window.
    assert len(point["gamma_max_later"]) == SPEC["window_delays"]
    for later in point["gamma_max_later"]:
        assert later / point["gamma_max_dual"] - 1 == pytest.approx(
            0, abs=SPEC["linear_limit_rtol"]
        )


@pytest.mark.slow
def test_the_later_windows_estimate_is_a_search_with_the_orbits_measured_later():
    """The sweep estimates γ_max for each later measurement window from one longer run at
    γ_max; a whole search with every orbit measured that much later is the reference.  At a
    drive where the window moves γ_max by about 1 %, the two agree to a fifth of that move."""
    point = _device()
    spec = {**SPEC, "window_delays": 1}  # one whole search is the reference: seconds each
    found = sweep._search(point, 1e-2, spec, 0)
    estimates = sweep._later(found, point, 1e-2, spec)
    for delay, estimate in enumerate(estimates, start=1):
        searched = sweep._search(point, 1e-2, spec, delay).gamma_max
        moved = searched - found.gamma_max
        assert abs(moved) > 1e-3 * found.gamma_max  # the window matters at this drive
        assert estimate - searched == pytest.approx(0, abs=0.2 * abs(moved))


def test_the_rotation_grows_as_the_square_of_a_small_drive():
    """Started on the linear orbit with q₃ = 0, the mass is turned only by torques of second
    order in the translations (the rotation has no linear stiffness): q₃ ∝ F² as F → 0, its
    largest value and its change over the measured period alike."""
    gamma = 0.8 * OMEGA_T
    small, large = (sweep.orbit_ratio(gamma, _device(), F, SPEC) for F in (1e-4, 1e-3))
    assert small.max_rotation > 0 and small.rotation_drift > 0
    assert large.max_rotation / small.max_rotation == pytest.approx(100, rel=0.02)
    assert large.rotation_drift / small.rotation_drift == pytest.approx(100, rel=0.02)


def test_the_rotation_fields_match_an_independent_solve_of_the_same_orbit():
    """The hand-written Newton–Euler right-hand side, integrated by solve_ivp with dense
    output (no sampling, no interpolation), from the same linear-orbit start."""
    gamma, F = 0.6 * OMEGA_T, 0.01
    solve = sweep.orbit_ratio(gamma, _device(), F, SPEC)
    period = 2 * math.pi / gamma
    settle = max(SPEC["settle_periods"] * period, SPEC["settle_decay"] / LAM)
    rhs = dual_axis.make_rhs("revolving", gamma, backend="numpy", F=F)
    q0, qdot0 = sweep._linear_orbit(OMEGA_T, LAM, gamma, F)
    p = _device().p
    sol = solve_ivp(
        rhs,
        (0, settle + period),
        [*q0, *qdot0],
        args=(p,),
        rtol=1e-11,
        atol=1e-14,
        method="DOP853",
        dense_output=True,
    )
    q3 = sol.sol(np.linspace(0, settle + period, 20001))[2]
    assert solve.max_rotation == pytest.approx(np.max(np.abs(q3)), rel=1e-4)
    drift = abs(sol.sol(settle + period)[2] - sol.sol(settle)[2])
    assert solve.rotation_drift == pytest.approx(drift, rel=1e-4)


def test_the_default_grid_has_two_dozen_points_over_damping_and_drive():
    grid = SPEC["default"]
    assert len(paths.sweep_grid(SPEC)) >= 24
    assert len(grid["c"]) >= 6 and len(grid["F"]) >= 4


def test_sweep_point_files_are_named_by_k_c_and_F():
    assert paths.sweep_point(10.0, 3.0, 0.001).name == "k10_c3_F0.001.json"
    assert paths.sweep_point("{k}", "{c}", "{F}").name == "k{k}_c{c}_F{F}.json"
    grid = SPEC[SPEC["size"]]
    assert len(paths.sweep_grid(SPEC)) == len(grid["k"]) * len(grid["c"]) * len(grid["F"])


def test_default_grid_spans_decades_of_drive_down_to_the_linear_limit():
    drives = SPEC["default"]["F"]
    assert max(drives) / min(drives) >= 1e3 and max(drives) >= GEOMETRY["h"]


@pytest.mark.slow  # over a second: the full suite runs it
def test_a_point_outside_the_band_at_the_scan_start_is_a_flagged_result():
    """k = 5 N/m, c = 6 N s/m (ζ ≈ 1.9): the range ends below the lowest scanned frequency.

    The linearised ratio at γ = scan_min·ω_t, worked by hand from A ω₀²/(γ²F) =
    1/√((1 − x²)² + (2ζx)²), is 0.943 there, outside 1 ± 0.05; at every drive of the large
    grid the point is recorded, with γ_max unknown below that frequency, not raised.
    """
    k, c = 5.0, 6.0
    omega_t = math.sqrt(2 * k / GEOMETRY["m"])
    zeta, x = c / (GEOMETRY["m"] * omega_t), SPEC["scan_min"]
    linear = 1 / math.sqrt((1 - x**2) ** 2 + (2 * zeta * x) ** 2)
    assert abs(linear - 1) > SPEC["E"]  # the premise, independent of the sweep's code
    for F in SPEC["large"]["F"]:
        point = sweep.run_point(_device(k, c), F, SPEC)
        assert point["outside_at_scan_min"] is True, F
        assert point["gamma_max_dual"] is None and point["relative_difference"] is None
        assert point["gamma_max_upper_bound"] == pytest.approx(x * omega_t, rel=1e-12)
        (solve,) = point["solves"]  # one solve decides it
        assert abs(solve["ratio"] - 1) > SPEC["E"]
        # The single axis agrees: its range ends below the scan too.
        assert point["gamma_max_single"] < point["gamma_max_upper_bound"]
    assert json.loads(json.dumps(point)) == point  # the record is plain JSON, as written


def test_a_point_inside_the_band_at_the_scan_start_is_not_flagged():
    point = sweep.run_point(_device(), 1e-3, {**SPEC, "n_scan": 3, "scan_max": 0.3})
    assert point["outside_at_scan_min"] is False and point["gamma_max_upper_bound"] is None


@pytest.mark.slow
def test_the_sweep_step_reports_a_point_below_the_scan_as_a_bound(tiny_build, tmp_path):
    """The workflow's sweep step builds with such a point and marks it in its table."""
    build = sweep_folder(tiny_build, tmp_path / "build")
    grid = tmp_path / "grid.yaml"
    grid.write_text("sweep:\n  default: {k: [5.0], c: [1.0, 6.0], F: [1.0e-02]}\n")
    proc = workflow(build, "results/sweep/tables.json", config=[TINY, grid])
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]
    numbers = json.loads((build / "results/sweep/numbers.json").read_text())
    assert (numbers["n_points"], numbers["n_below_scan"], numbers["n_physical"]) == ("2", "1", "1")
    (row,) = [
        r
        for r in json.loads((build / "results/sweep/tables.json").read_text())["grid"].splitlines()
        if r.startswith("| 5.00 | 6.00 |")
    ]
    tiny = config.load(TINY, config.load_schema(ROOT / paths.SCHEMA))
    # The lowest scanned γ: the grid's k is in units of the device's m ω₀², so ω_t = √10 ω₀.
    omega0 = math.sqrt(tiny["device"]["k"] / tiny["device"]["m"])
    bound = tiny["sweep"]["scan_min"] * math.sqrt(2 * 5.0) * omega0
    assert f"below scan: < {bound:.4g} rad/s" in row, row


def test_gamma_max_over_omega_t_depends_on_zeta_and_the_drive_alone():
    """Why one k suffices for the default grid (config/README.md): k = 40 N/m with c = 2 N s/m
    has the ζ = c/(m ω_t) of k = 10 N/m with c = 1 N s/m, its ω_t twice as high, and the same
    γ_max/ω_t to within the two searches' tolerance; twice the damping at k = 10 N/m does not.
    The claim is one of scale, so it holds for any settings: quick ones here."""
    spec = quick_sweep_spec(scan_max=1.0, n_scan=4, xtol=1e-4, rtol=1e-8)

    def scaled(k, c):
        return sweep.gamma_max(_device(k, c), 0.1, spec).gamma_max / math.sqrt(
            2 * k / GEOMETRY["m"]
        )

    same_zeta = scaled(10.0, 1.0)
    assert scaled(40.0, 2.0) == pytest.approx(same_zeta, abs=2 * spec["xtol"])
    assert abs(scaled(10.0, 2.0) - same_zeta) > 100 * spec["xtol"]
