"""Partial-order planning in the style of Penberthy & Weld (1992)."""
