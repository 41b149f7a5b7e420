"""Searches for executions that break a claim: random, Hypothesis, exhaustive modulo similarity.

Each produces the same adversary-choice values the model replays (random_search,
hypothesis_search with its strategies, explore); findings are saved once, named by their
canonical form (findings). Imports the model and claims wings.
"""
