"""The apply model: the language-neutral description of how K is applied on board
(features, unknowns, channel subsets), built from the fits, evaluated here in Python as
the reference the generated C and Ada are tested against.
"""
