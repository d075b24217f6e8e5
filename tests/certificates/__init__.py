"""Tests of :mod:`exactcap.certificates`."""
