"""Tests of :mod:`exactcap.arithmetic`."""
