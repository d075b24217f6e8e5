"""Tests of :mod:`exactcap.discs`."""
