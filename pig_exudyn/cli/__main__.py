"""``python -m pig_exudyn.cli``: the same as the ``pig-exudyn`` command."""

import sys

from pig_exudyn.cli import main

sys.exit(main())
