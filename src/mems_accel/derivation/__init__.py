"""Symbolic derivations (SymPy): the equations every numerical model and the report use."""
