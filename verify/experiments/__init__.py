"""The paper's simulation section: the simulator (simulation), the experiments run
(sweep), their figures and summary, and the files of ``verify reproduce`` (reproduce).
Imports the model wing.
"""
