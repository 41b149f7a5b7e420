"""The paper's claims as exact checks of executions, and the verdicts on them.

The registry of claims (registry), the checker of each over an executed trace (properties),
the readings of the model the paper leaves open (readings), whether an execution breaks a
claim (breaks), replay with every claim checked (replay) and the verdict values (verdict).
Imports only the model wing.
"""
