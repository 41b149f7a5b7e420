"""Verdicts on claims: each claim decided by the procedures and searches it admits.

check (the dispatcher of ``verify check``), search (``verify search``), clock (the
wall-clock cap of ``--budget`` and what it cut short), proved (decision procedures),
exhaustive and bounded (bounded searches), evidence (committed findings, new findings
confirmed and saved), every_reading (each reading of the model), simulation_claims (the
simulation statements) and report (paper_checks.md). Imports the wings below it.
"""
