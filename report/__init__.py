"""LaTeX/PDF report."""
