"""Benchmarks run by ``toolwise bench NAME``: ratios against peers measured in the same run."""
