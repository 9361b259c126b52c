"""Checks of the source report: its errata as data, each with the computation behind it."""
