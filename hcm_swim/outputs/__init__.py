"""What a run leaves behind: JSON reports, plots, videos, rerun logs, the viewer, the
generated tables of the documentation and the force budget.
"""
