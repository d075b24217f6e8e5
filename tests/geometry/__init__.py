"""Tests of :mod:`exactcap.geometry`."""
