"""Shared vocabulary of every box: logic, states, traces and errors.

Nothing in ``core`` imports any other part of toolwise.
"""
