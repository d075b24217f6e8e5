"""Tests of the interfaces: the command line, batches, pictures, glyphs, interop, packaging."""
