"""``python -m evtorque``: the command line (the same as the ``evtorque`` command)."""

import sys

from evtorque.pipeline.cli import main

sys.exit(main())
