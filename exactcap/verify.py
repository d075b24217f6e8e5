"""Public path of the standalone verifier: ``python -m exactcap.verify CERT.json``.

The verifier is :mod:`exactcap.certificates.verify`, one module that imports only the
standard library, so a reviewer can read all of it; this module only re-exports it.
"""

import sys

from exactcap.certificates.verify import FORMAT, VerificationError, main, verify

__all__ = ["FORMAT", "VerificationError", "main", "verify"]

if __name__ == "__main__":
    sys.exit(main())
