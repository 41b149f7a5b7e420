"""Searches split into independent tasks: local worker processes, a Dask cluster, checkpoints and
resume. Imports the wings below it.
"""
