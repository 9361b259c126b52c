"""Mechanical models of planar single- and dual-axis MEMS accelerometers.

The package has three layers; a module imports only from its own layer or the ones above it
in this list (``tests/test_imports.py`` holds the package to it):

1. The model and its derivations.
   ``derivation`` (SymPy: ``lagrange``, ``single_axis``, ``dual_axis``, ``comoving``,
   ``linearity``, ``presentation``, ``printing``) derives the equations; the numerical models
   use them: ``single_axis``, ``forcing``, ``fidelity``, ``noise``, ``linearity`` and
   ``linearity_analysis``, ``device``, ``packaging``, ``dual_axis`` and ``dual_axis_analysis``,
   ``sweep``; ``codegen`` keeps the dual-axis code the derivation generates.  Shared
   helpers: ``records`` (the records of arguments that travel together, and their old
   keywords), ``_validate`` (argument errors), ``require`` (build gates), ``formatting``
   (numbers and tables as the report prints them), ``files`` (atomic writes).
2. What reads the model: ``checks`` (the source report's errata and the computations behind
   them) and ``figures`` (``style``, ``plotting``, ``schematics``, ``device_marks``, ``dag``,
   ``explorer``).
3. The workflow, ``pipeline``: paths, config, the step registry, the notebook runner, results,
   the report and its guard, checksums, warm starts and benchmarks.

Parameterisation
----------------
One parameterisation runs through the package: the undamped natural frequency ω₀ [rad/s]
(argument ``omega0``) and the damping coefficient λ = c/(2m) [1/s] (``lam``), as in
q̈ + 2λq̇ + ω₀²q = −f̈.  Where a result depends on damping only through the dimensionless
ratio, a function takes ζ = λ/ω₀ [1] (``zeta``) instead, and says so; the quality factor
Q = 1/(2ζ) appears only in :mod:`mems_accel.noise`, where the literature writes it, and in
the configuration's ``device`` section, which the workflow turns into ζ as it reads it
(:mod:`mems_accel.pipeline.device_spec`).  Each public function of the model modules
``single_axis``, ``dual_axis``, ``linearity``, ``forcing``, ``fidelity``, ``noise``, ``sweep``,
``device`` and ``packaging`` states which of these it takes, in a line of its docstring
beginning "Parameterisation:".

The dual axis is described by its physical constants instead: spring constant ``k`` [N/m],
proof mass ``m`` [kg], damping ``c`` [N s/m] of each spring, and the geometry ``h``, ``d`` [m],
together the record :class:`mems_accel.device.DualAxisDevice`.
Linearised, it is the single axis with ω₀ = ω_t = √(2k/m) and λ = c/m (two dampers act along
each axis).

Every public function of those modules, and of ``records``, checks its arguments: a number
must be a real number (not a string, not a bool), finite, and in its range; a mapping must
hold the keys it is read for; a motion or a callable must be one.  The error is a ValueError
or TypeError that names the argument in backticks.  The analysis modules
(``linearity_analysis``, ``dual_axis_analysis``), which the notebooks call with the model's
own values, do not check theirs.
"""

__version__ = "0.1.0"
