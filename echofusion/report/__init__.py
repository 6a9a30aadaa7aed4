"""Figures and reports: orthogonal slices of volumes (``slices``), run figures and the HTML report."""
