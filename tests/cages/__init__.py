"""Tests of :mod:`exactcap.cages`."""
