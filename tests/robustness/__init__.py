"""Tests of :mod:`exactcap.robustness`."""
