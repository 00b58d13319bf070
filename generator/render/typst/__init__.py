"""Typst: escaping of service-file strings, math from SymPy, templates, compilation."""
