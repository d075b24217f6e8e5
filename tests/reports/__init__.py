"""Tests of :mod:`exactcap.reports`."""
