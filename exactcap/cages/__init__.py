"""Layer 4, the whole polygon: capture, convergence and release openings (``--global``).

- :mod:`~exactcap.cages.free_space`: the boxed free space cut into triangles.
- :mod:`~exactcap.cages.merge_tree`: an exact sublevel/superlevel merge sweep.
- :mod:`~exactcap.cages.capture`: capture and convergence openings of squeezing grasps.
- :mod:`~exactcap.cages.release`: release openings of stretching grasps.
- :mod:`~exactcap.cages.contact_space`: the contact-only search, for comparison.
- :mod:`~exactcap.cages.analysis`: all of them for one point-finger analysis.
- :mod:`~exactcap.cages.disc_chains`: certified rational polygons inside and around the
  grown polygon of disc fingers.
- :mod:`~exactcap.cages.disc_capture`, :mod:`~exactcap.cages.disc_convergence`,
  :mod:`~exactcap.cages.disc_release`: the disc fingers' capture, convergence and release
  brackets; :mod:`~exactcap.cages.disc_minima`: the candidate minima convergence needs.
"""
