"""``python -m robsim.cli``: the ``robsim`` script."""

import sys

from robsim.cli import main

sys.exit(main())
