"""Every public function of the model refuses a bad argument with an error that names it.

The table below lists, for each public callable of the model's modules, a valid call and the
kind of each argument.  The enumeration is taken from the modules themselves, so a public
function added without a row here fails `test_every_public_callable_is_in_the_table`, and an
argument added without an entry fails `test_every_argument_of_a_function_is_in_its_row`.
"""

import dataclasses
import inspect
import math
import re
from dataclasses import dataclass, field

import numpy as np
import pytest
import sympy as sm

from conftest import quick_sweep_spec
from mems_accel import (
    codegen,
    device,
    dual_axis,
    fidelity,
    forcing,
    linearity,
    noise,
    packaging,
    records,
    single_axis,
    sweep,
)

MODULES = (
    single_axis,
    dual_axis,
    linearity,
    forcing,
    fidelity,
    noise,
    sweep,
    device,
    packaging,
    records,
)

# Records of results: built by the model's functions from validated values, never by a user.
RECORDS = {
    "dual_axis.DualAxisResult",
    "sweep.OrbitSolve",
    "sweep.GammaMax",
    "linearity.OptimalDamping",
}
NO_ARGUMENTS = {"dual_axis.numeric"}
# How the functions read the old form of their record arguments: test_records.py tests them.
CALL_HELPERS = {"records.bind", "records.positional", "records.unless_record", "records.record_of"}
# The record parameters of the functions whose rows give the records' fields one by one, the
# old way (their valid calls leave the records to their defaults).
RECORDS_OF = {
    "dual_axis.numpy_rhs": {"motion": packaging.PackagingMotion},
    "dual_axis.simulate": {
        "motion": packaging.PackagingMotion,
        "initial": dual_axis.InitialState,
        "device": device.DualAxisDevice,
        "tolerances": records.Tolerances,
    },
    "single_axis.simulate": {"tolerances": records.Tolerances},
    "single_axis.simulate_many": {"tolerances": records.Tolerances},
    "fidelity.omega0_for_error": {"scan": fidelity.ErrorScan},
    "fidelity.duhamel": {"quadrature": fidelity.Quadrature},
    **{
        f"sweep.{f}": {"device": device.DualAxisDevice}
        for f in ("orbit_ratio", "gamma_max", "run_point")
    },
}
# dual_axis's API for its generated code, which mems_accel.codegen keeps.
REEXPORTED = {"dual_axis": ("numeric", "use_generated", "load_generated")}
# A file, not a number: tested on its own below.
FILE_ARGUMENTS = {"dual_axis.load_generated"}


def public_callables():
    """``module.name`` of every public callable defined (not imported) in MODULES."""
    found = {}
    for module in MODULES:
        for name, obj in vars(module).items():
            if name.startswith("_") or not callable(obj):
                continue
            short = module.__name__.rsplit(".", 1)[1]
            if getattr(obj, "__module__", None) == module.__name__ or name in REEXPORTED.get(
                short, ()
            ):
                found[f"{short}.{name}"] = obj
    return found


class _NotAModel:
    """An object that is no generated model, with the same name in every process (the test's
    id holds it, and parallel workers must collect the same ids)."""

    def __repr__(self):
        return "not_a_model"


NOT_A_MODEL = _NotAModel()


@dataclass
class Row:
    """A valid call (`valid`, keyword arguments) and which of them are numbers.

    `scalars` and `arrays` name the numeric arguments (an array argument also gets a list of
    strings); `others` maps each other argument to a value of the wrong type.
    """

    valid: dict
    scalars: tuple = ()
    arrays: tuple = ()
    others: dict = field(default_factory=dict)


T = np.linspace(0.0, 1.0, 11)
F1 = forcing.sinusoidal(1.0, 2.0)
SPEC = quick_sweep_spec()
ORBIT_KEYS = {"settle_periods", "settle_decay", "n_t", "rtol", "atol"}  # what orbit_ratio reads
SCAN_KEYS = ORBIT_KEYS | {"E", "scan_min", "scan_max", "n_scan", "xtol"}  # and gamma_max
SPEC_USERS = {
    "sweep.orbit_ratio": ORBIT_KEYS,
    "sweep.gamma_max": SCAN_KEYS,
    # the point's geometry is its arguments (the config's device)
    "sweep.run_point": SCAN_KEYS | {"window_delays"},
}
RESULT = dual_axis.DualAxisResult(  # the device at rest: a valid record without a solve
    motion="stationary",
    gamma=1.0,
    F=1.0,
    p=device.parameters(),
    t=T[:2],
    q=np.zeros((3, 2)),
    qdot=np.zeros((3, 2)),
    packaging=np.zeros((3, 2)),
    lengths=np.full((4, 2), device.rest_length(device.H, device.D)),
    outside=np.zeros(2, bool),
    spring_collapsed=np.zeros(2, bool),
    breakdown_time=None,
    nfev=0,
)
ONE_SIDE = dict(omega0=10.0, lam=1.0)
LAM_E = dict(omega0=10.0, lam=1.0, E=0.05)
POINT = dict(k=10.0, c=3.0, F=0.001, spec=SPEC)
GEOMETRY = dict(h=1.0, d=0.3)
NOT_A_MOTION = {"forcing": "sin"}

TABLE = {
    "single_axis.amplitude": Row(
        {**ONE_SIDE, "gamma": 3.0, "F": 1.0}, ("omega0", "lam", "F"), ("gamma",)
    ),
    "single_axis.phase": Row({**ONE_SIDE, "gamma": 3.0}, ("omega0", "lam"), ("gamma",)),
    "single_axis.resonance": Row(ONE_SIDE, ("omega0", "lam")),
    "single_axis.steady_state": Row(
        {**ONE_SIDE, "gamma": 3.0, "t": T, "F": 1.0}, ("omega0", "lam", "gamma", "F"), ("t",)
    ),
    "single_axis.response": Row(
        {**ONE_SIDE, "gamma": 3.0, "t": T, "F": 1.0}, ("omega0", "lam", "gamma", "F"), ("t",)
    ),
    "single_axis.simulate": Row(
        {**ONE_SIDE, "forcing": F1, "t": T, "rtol": 1e-8, "atol": 1e-10},
        ("omega0", "lam", "rtol", "atol"),
        ("t",),
        NOT_A_MOTION,
    ),
    "single_axis.simulate_many": Row(
        {"omega0": [10.0], "lam": [1.0], "forcing": [F1], "t": T, "rtol": 1e-8, "atol": 1e-10},
        ("rtol", "atol"),
        ("omega0", "lam", "t"),
        {"forcing": ["sin"]},
    ),
    "single_axis.transfer_function": Row({**ONE_SIDE, "gamma": 3.0}, ("omega0", "lam"), ("gamma",)),
    "single_axis.group_delay": Row({**ONE_SIDE, "gamma": 3.0}, ("omega0", "lam"), ("gamma",)),
    "single_axis.gain_db": Row({**ONE_SIDE, "gamma": 3.0}, ("omega0", "lam"), ("gamma",)),
    "single_axis.gain_crossing": Row({"zeta": 0.1, "gain_db": 3.0}, ("gain_db",), ("zeta",)),
    "single_axis.damping_for_gain_crossing": Row({"x": 0.6, "gain_db": 3.0}, ("x", "gain_db")),
    "single_axis.damping_for_gain": Row({"x": 0.6, "gain_db": -3.0}, ("x", "gain_db")),
    "single_axis.step_error": Row({**ONE_SIDE, "t": T}, ("omega0", "lam"), ("t",)),
    "single_axis.settling_time": Row({**ONE_SIDE, "tol": 0.02}, ("omega0", "lam", "tol")),
    "single_axis.fastest_settling": Row(
        {"tol": 0.02, "zeta_range": (0.5, 1.0), "n": 20, "xtol": 1e-6},
        ("tol", "n", "xtol"),
        ("zeta_range",),
    ),
    "forcing.Forcing": Row({"label": "f", "expr": forcing.t**2}, others={"label": 1, "expr": "t"}),
    "forcing.sinusoidal": Row({"F": 1.0, "gamma": 2.0}, ("F", "gamma")),
    "forcing.polynomial": Row({"A": 1.0, "tau": 2.0}, ("A", "tau")),
    "fidelity.reading": Row(
        {**ONE_SIDE, "forcing": F1, "t": T}, ("omega0", "lam"), ("t",), NOT_A_MOTION
    ),
    "fidelity.reading_error": Row(
        {**ONE_SIDE, "forcing": F1, "t": T, "delay": 0.1},
        ("omega0", "lam", "delay"),
        ("t",),
        NOT_A_MOTION,
    ),
    "fidelity.best_delay": Row(
        {**ONE_SIDE, "forcing": F1, "t": T}, ("omega0", "lam"), ("t",), NOT_A_MOTION
    ),
    "fidelity.omega0_for_error": Row(
        {
            "zeta": 0.5,
            "forcing": F1,
            "t": T,
            "target": 0.05,
            "omega0_start": 1e3,
            "factor": 1.5,
            "delay_compensated": False,
        },
        ("zeta", "target", "omega0_start", "factor"),
        ("t",),
        {**NOT_A_MOTION, "delay_compensated": "yes"},
    ),
    "fidelity.duhamel": Row(
        {**ONE_SIDE, "fddot": F1.fddot_scalar, "t": T[:3], "epsabs": 1e-10, "epsrel": 1e-9},
        ("omega0", "lam", "epsabs", "epsrel"),
        ("t",),
        {"fddot": 1.0},
    ),
    "noise.brownian_acceleration": Row(
        {"m": 2e-9, "omega0": 7.5e4, "Q": 3.0, "T": 300.0}, ("m", "omega0", "Q", "T")
    ),
    "linearity.validate": Row(LAM_E, arrays=("omega0", "lam", "E")),
    "linearity.response_ratio": Row({"gamma": 3.0, **ONE_SIDE}, arrays=("gamma", "omega0", "lam")),
    "linearity.peak_ratio": Row({"zeta": 0.3}, arrays=("zeta",)),
    "linearity.gamma_max_exact": Row(
        {**LAM_E, "return_side": False}, arrays=("omega0", "lam", "E"), others={"return_side": "no"}
    ),
    "linearity.binding_side": Row(LAM_E, arrays=("omega0", "lam", "E")),
    "linearity.gamma_max_series": Row(LAM_E, arrays=("omega0", "lam", "E")),
    "linearity.gamma_max_small_damping": Row({"omega0": 10.0, "E": 0.05}, arrays=("omega0", "E")),
    "linearity.optimal_damping_ratio_closed_form": Row({"E": 0.05}, arrays=("E",)),
    "linearity.optimal_damping_ratio": Row({"E": 0.05, "xtol": 1e-6}, ("xtol",), ("E",)),
    "linearity.log_slope_damping": Row({"zeta": 0.3, "E": 0.05}, arrays=("zeta", "E")),
    "device.corner_radius": Row({"h": 1.0}, ("h",)),
    "device.rest_length": Row(GEOMETRY, ("h", "d")),
    "device.inertia": Row({"m": 1.0, "d": 0.3}, ("m", "d")),
    "device.translational_frequency": Row({"k": 10.0, "m": 1.0}, ("k", "m")),
    "device.springs": Row({"k": 10.0}, arrays=("k",)),
    "device.parameters": Row(
        {"k": 10.0, "m": 1.0, **GEOMETRY, "c": 0.5}, ("m", "h", "d", "c"), ("k",)
    ),
    "device.geometry": Row(
        {"q": np.zeros(3), "r": np.zeros(9), **GEOMETRY}, ("h", "d"), ("q", "r")
    ),
    "device.diagnostics": Row(
        {"q": np.zeros((3, 2)), "r": np.zeros((9, 2)), **GEOMETRY}, ("h", "d"), ("q", "r")
    ),
    "device.vertices_at": Row(
        {"q": np.zeros(3), "packaging": np.zeros(3), **GEOMETRY}, ("h", "d"), ("q", "packaging")
    ),
    "device.DualAxisDevice": Row(
        {"k": 10.0, "m": 1.0, **GEOMETRY, "c": 0.5}, ("m", "h", "d", "c"), ("k",)
    ),
    "packaging.PackagingMotion": Row(
        {"motion": "revolving", "gamma": 1.0, "F": 1.0, "spin": 0.2},
        ("gamma", "F", "spin"),
        others={"motion": "spinning"},
    ),
    "records.Tolerances": Row({"rtol": 1e-8, "atol": 1e-10}, ("rtol",), ("atol",)),
    "dual_axis.InitialState": Row(
        {"q0": (0.0, 0.0, 0.0), "qdot0": (0.1, 0.0, 0.0)}, (), ("q0", "qdot0")
    ),
    "fidelity.ErrorScan": Row(
        {"omega0_start": 1e3, "factor": 1.5, "delay_compensated": False},
        ("omega0_start", "factor"),
        others={"delay_compensated": "yes"},
    ),
    "fidelity.Quadrature": Row({"epsabs": 1e-10, "epsrel": 1e-9}, ("epsabs", "epsrel")),
    "dual_axis.use_generated": Row({"model": None}, others={"model": NOT_A_MODEL}),
    "packaging.kinematics": Row(
        {"motion": "revolving", "gamma": 1.0, "F": 1.0, "spin": 0.2},
        ("gamma", "F", "spin"),
        others={"motion": 1},
    ),
    "dual_axis.numpy_rhs": Row(
        {
            "t": 0.5,
            "x": np.zeros(6),
            "p": device.parameters(),
            "motion": "revolving",
            "gamma": 1.0,
            "F": 1.0,
        },
        ("gamma", "F"),
        ("t", "x", "p"),
        {"motion": "spinning"},
    ),
    "dual_axis.make_rhs": Row(
        {"motion": "revolving", "gamma": 1.0, "backend": "numpy", "F": 1.0, "spin": 0.2},
        ("gamma", "F", "spin"),
        others={"motion": "spinning", "backend": "fortran"},
    ),
    "dual_axis.simulate": Row(
        {
            "motion": "revolving",
            "t": T[:3],
            "q0": (0.0, 0.0, 0.0),
            "qdot0": (0.0, 0.0, 0.0),
            "gamma": 1.0,
            "k": 10.0,
            "m": 1.0,
            **GEOMETRY,
            "c": 0.5,
            "rtol": 1e-8,
            "atol": 1e-10,
            "F": 0.01,
            "spin": 0.2,
        },
        ("gamma", "m", "h", "d", "c", "rtol", "atol", "F", "spin"),
        ("t", "q0", "qdot0", "k"),
        {"motion": "spinning"},
    ),
    "dual_axis.energy": Row({"result": RESULT}, others={"result": "run"}),
    "dual_axis.stiffness_matrix": Row({"k": 10.0, "m": 1.0, **GEOMETRY}, ("m", "h", "d"), ("k",)),
    "dual_axis.natural_frequencies": Row(
        {"k": 10.0, "m": 1.0, **GEOMETRY}, ("m", "h", "d"), ("k",)
    ),
    "dual_axis.vertices": Row({"result": RESULT, "index": 1}, ("index",), others={"result": "run"}),
    "sweep.orbit_ratio": Row(
        {"gamma": 0.5, **POINT, "m": 1.0, **GEOMETRY},
        ("gamma", "k", "c", "F", "m", "h", "d"),
        others={"spec": [("E", 0.05)]},
    ),
    "sweep.gamma_max": Row(
        {**POINT, "m": 1.0, **GEOMETRY}, ("k", "c", "F", "m", "h", "d"), others={"spec": None}
    ),
    "sweep.run_point": Row(
        {**POINT, "m": 1.0, **GEOMETRY},
        ("k", "c", "F", "m", "h", "d"),
        others={"spec": "E=0.05"},
    ),
}


def test_every_public_callable_is_in_the_table():
    public = set(public_callables())
    exempt = RECORDS | NO_ARGUMENTS | FILE_ARGUMENTS | CALL_HELPERS
    assert public - exempt == set(TABLE), (
        f"not in the table: {sorted(public - exempt - set(TABLE))}; "
        f"in the table but not public: {sorted(set(TABLE) - public)}"
    )
    assert exempt <= public  # the exemptions name real callables
    # The enumeration does see the model: a sample of names it must find.
    assert {"single_axis.transfer_function", "sweep.run_point", "device.parameters"} <= public


def _named_parameters(function):
    """The parameters of `function` a call can name: its *args and **kwargs left out."""
    variadic = (inspect.Parameter.VAR_POSITIONAL, inspect.Parameter.VAR_KEYWORD)
    return {
        name
        for name, parameter in inspect.signature(function).parameters.items()
        if parameter.kind not in variadic
    }


@pytest.mark.parametrize("name", sorted(TABLE))
def test_every_argument_of_a_function_is_in_its_row(name):
    row = TABLE[name]
    parameters = _named_parameters(public_callables()[name])
    named = [*row.scalars, *row.arrays, *row.others]
    assert len(named) == len(set(named)), "an argument listed twice"
    assert set(named) == set(row.valid)
    # A row may give a record's fields (the old keywords) in place of the record.
    records_of = RECORDS_OF.get(name, {})
    fields = {f.name for kind in records_of.values() for f in dataclasses.fields(kind)}
    assert set(row.valid) - parameters <= fields
    assert parameters - set(row.valid) <= set(records_of)
    assert set(row.valid) & parameters | set(records_of) == parameters


@pytest.mark.parametrize("name", sorted(TABLE))
def test_the_valid_call_of_each_row_succeeds(name):
    """The rows' valid calls run: a refusal below is caused by the one bad argument."""
    valid = dict(TABLE[name].valid)
    if name == "dual_axis.use_generated":
        valid["model"] = dual_axis.numeric()  # what the workflow hands over
    public_callables()[name](**valid)


def _bad_values():
    """(function, argument, bad value) for every numeric argument of every row."""
    for function, row in sorted(TABLE.items()):
        for arg in (*row.scalars, *row.arrays):
            good = row.valid[arg]
            text = str(np.asarray(good).ravel()[0])  # the valid number, as text: "10.0"
            bads = [text, text.encode(), math.nan, math.inf, -math.inf, True]
            if arg in row.arrays:
                bads += [[text, text], np.array([np.asarray(good).ravel()[0], math.nan])]
            yield from ((function, arg, bad) for bad in bads)


def _refusal(function, kwargs):
    with pytest.raises((ValueError, TypeError)) as caught:
        public_callables()[function](**kwargs)
    return str(caught.value)


@pytest.mark.parametrize("function, arg, bad", list(_bad_values()), ids=repr)
def test_a_bad_number_is_refused_naming_the_argument(function, arg, bad):
    message = _refusal(function, {**TABLE[function].valid, arg: bad})
    assert f"`{arg}`" in message, message


OTHERS = [(f, arg, bad) for f, row in sorted(TABLE.items()) for arg, bad in row.others.items()]


@pytest.mark.parametrize("function, arg, bad", OTHERS, ids=repr)
def test_an_argument_of_the_wrong_kind_is_refused_naming_it(function, arg, bad):
    message = _refusal(function, {**TABLE[function].valid, arg: bad})
    assert f"`{arg}`" in message, message


@pytest.mark.parametrize("function", sorted(SPEC_USERS))
def test_a_spec_that_lacks_a_key_it_reads_is_refused_naming_the_key(function):
    needed = []
    for key in SPEC:
        spec = {k: v for k, v in SPEC.items() if k != key}
        try:
            public_callables()[function](**{**TABLE[function].valid, "spec": spec})
        except ValueError as error:
            assert str(error).startswith(f"`spec` lacks key {key!r}"), str(error)
            needed.append(key)
    # Keys a function does not read may be absent; those it reads must all be named.
    assert set(needed) == SPEC_USERS[function]


@pytest.mark.parametrize("key", sorted(SPEC))
@pytest.mark.parametrize("bad", ["1", math.nan, math.inf, -1])
def test_a_bad_value_in_spec_is_refused_naming_its_key(key, bad):
    message = _refusal("sweep.run_point", {**POINT, "spec": {**SPEC, key: bad}})
    assert f"`spec['{key}']`" in message, message


# --- the cases the review found not clearly refused --------------------------------------


def _refused(call, name):
    with pytest.raises((ValueError, TypeError)) as caught:
        call()
    assert f"`{name}`" in str(caught.value), str(caught.value)


def test_a_number_as_text_is_refused_by_brownian_acceleration():
    _refused(lambda: noise.brownian_acceleration("2e-9", 7.5e4, 3.0), "m")


def test_a_number_as_text_is_refused_by_transfer_function():
    _refused(lambda: single_axis.transfer_function(100.0, 1.0, "1000"), "gamma")
    _refused(lambda: single_axis.transfer_function("1000", 1.0, 3.0), "omega0")


def test_a_mass_as_text_is_refused_by_the_dual_axis_simulation():
    _refused(lambda: dual_axis.simulate("stationary", T[:3], m="2e-9"), "m")


def test_a_nan_frequency_is_refused():
    for call in (
        lambda: single_axis.amplitude(10.0, 1.0, math.nan),
        lambda: single_axis.transfer_function(10.0, 1.0, [1.0, math.nan]),
        lambda: linearity.response_ratio(math.nan, 10.0, 1.0),
        lambda: forcing.sinusoidal(1.0, math.nan),
    ):
        _refused(call, "gamma")


def test_a_percentage_as_text_is_refused_by_gamma_max_exact():
    _refused(lambda: linearity.gamma_max_exact(10.0, 1.0, "5%"), "E")


def test_a_string_for_the_forcing_is_refused_by_the_single_axis_simulation():
    _refused(lambda: single_axis.simulate(10.0, 1.0, "sin", T), "forcing")


def test_an_empty_spec_is_refused_naming_the_first_missing_key():
    with pytest.raises(ValueError, match=r"^`spec` lacks key 'settle_periods'"):
        sweep.run_point(10, 1, 0.01, {})


def test_valid_numbers_pass_unchanged():
    """Validation converts, it does not round: the same float comes out, bit for bit."""
    from mems_accel import _validate

    x = 0.1 + 0.2  # not 0.3
    assert _validate.positive("x", np.float64(x)) == x
    array = np.array([x, 1e-300, 7.0])
    assert _validate.positive_array("x", array) is array  # no copy of a float array
    assert _validate.real_array("x", [sm.Float(0.5)]).tolist() == [0.5]  # SymPy numbers are real


# --- the parameterisation ----------------------------------------------------------------

# Each argument of the dynamics, and the symbol its docstring's parameterisation names it by.
DYNAMICS = {"omega0": "ω₀", "lam": "λ", "zeta": "ζ", "Q": "Q", "c": "c"}


@pytest.mark.parametrize("name", sorted(TABLE))
def test_a_function_of_the_dynamics_states_its_parameterisation(name):
    """The README: each docstring says which of ω₀, λ, ζ (or Q, c) its function takes."""
    function = public_callables()[name]
    taken = DYNAMICS.keys() & inspect.signature(function).parameters
    if not taken:
        return
    doc = inspect.getdoc(function)
    assert "Parameterisation:" in doc, name
    stated = doc[doc.index("Parameterisation:") :].split("\n\n")[0]
    named = [arg for arg in taken if re.search(rf"(?<!\w){DYNAMICS[arg]}(?!\w)", stated)]
    assert sorted(named) == sorted(taken), (name, stated)


def test_the_generated_code_is_loaded_from_a_path_and_a_flag_only(tmp_path):
    with pytest.raises(TypeError, match="`path`"):
        dual_axis.load_generated(5, required=True)
    with pytest.raises(TypeError, match="`required`"):
        dual_axis.load_generated(tmp_path / "numeric.json", required="yes")
    with pytest.raises(codegen.StaleCache, match="does not exist"):
        dual_axis.load_generated(tmp_path / "numeric.json", required=True)
