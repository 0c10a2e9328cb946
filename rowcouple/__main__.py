"""``python -m rowcouple``: the same as the ``rowcouple`` command."""

import sys

from rowcouple.cli import main

sys.exit(main())
