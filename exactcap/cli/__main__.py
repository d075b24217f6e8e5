"""``python -m exactcap.cli``: the command line."""

import sys

from exactcap.cli import main

sys.exit(main())
