"""Symbolic mathematics (SymPy, python-flint): the sound proof methods. Never imports numeric."""
