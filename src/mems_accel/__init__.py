"""Mechanical models of planar single- and dual-axis MEMS accelerometers.

The package keeps the symbolic derivations (``mems_accel.derivation``) apart from the
numerical models that use them (``single_axis``, ``dual_axis``, ``linearity``), and holds the
few pieces of workflow glue the notebooks and the Snakefile share (``paths``, ``config``,
``notebook``, ``results``, ``report``, ``style``).
"""

__version__ = "0.1.0"
