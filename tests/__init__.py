"""The test suite: one folder per subpackage of exactcap, shared oracles and helpers here."""
