"""Tests of :mod:`exactcap.grasps`."""
