"""python3 -m thom_analysis RESULT.h5 [-o DIR]: the same as analysis/thom_report."""

import sys

from .cli import main

sys.exit(main())
