"""The version of exactcap, written into every JSON document and certificate."""

__version__ = "0.1.0"
