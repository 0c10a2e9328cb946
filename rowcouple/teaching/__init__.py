"""Layer 8, teaching: the notebooks' exercises and their checks.

May import every layer below it.
"""
