"""Decision procedures: exhaustive enumeration, z3 case splits, symbolic execution, z3 synthesis.

Imports the model and claims wings.
"""
