"""`python -m strapcal.cli`: the same as the `strapcal` console script."""

import sys

from strapcal.cli.app import main

sys.exit(main())
