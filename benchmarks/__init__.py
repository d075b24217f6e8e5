"""Benchmark scripts: each prints numbers and ratios; none asserts a timing."""
