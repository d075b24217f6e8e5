"""Layer 3, reading untrusted input exactly.

- :mod:`~exactcap.inputs.exact_json`: JSON whose numbers are read from their literal text.
- :mod:`~exactcap.inputs.limits`: bounds on every size and number a file can hold.
- :mod:`~exactcap.inputs.polygon_files`: polygon documents and files.

Output is :mod:`exactcap.reports`' job.
"""
