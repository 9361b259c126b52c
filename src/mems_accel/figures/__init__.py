"""Figures: the plot style, the plotting helpers, the model drawings and the workflow graph."""
