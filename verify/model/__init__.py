"""The execution model: robots, views, rounds and ASYNC events, adversary choices, traces and their replay.

The lowest wing. Pactole's semantics as data: the (N,K) defected view (views), one round
or one event driven by explicit choices (semantics, asynchrony), the execution of a whole
trace (execution), lassos (loops), random and generated adversaries (adversary, generators),
trace files (trace, trace_reader) and users' robograms (user_robograms). Imports no other wing.
"""
