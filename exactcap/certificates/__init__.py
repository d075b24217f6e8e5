"""Layer 5, certificates for safety reviews.

- :mod:`~exactcap.certificates.claims`: the grasp list, read and checked.
- :mod:`~exactcap.certificates.certify`: claimed grasps checked exactly, with every witness;
  :mod:`~exactcap.certificates.discs` for disc fingers, :mod:`~exactcap.certificates.cages`
  for whole-polygon cages (``--global``).
- :mod:`~exactcap.certificates.verify`: the independent verifier, ONE module that imports
  only the standard library, so that a reviewer can read all of it (``python -m
  exactcap.verify``).
- ``schemas/``: JSON Schemas of the grasp list and of the certificate.
"""
