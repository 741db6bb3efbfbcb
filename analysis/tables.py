#!/usr/bin/env python3
"""analysis/tables.py ARGS...: the tables (Markdown and/or LaTeX), the same as
`python3 -m mapfbench.analysis tables ARGS...` (its --help lists the arguments). A thin wrapper
that finds the package in python/ of this checkout, so it runs without installing anything."""

import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "python"))

from mapfbench.analysis.__main__ import main  # noqa: E402

if __name__ == "__main__":
    try:
        sys.exit(main(["tables"] + sys.argv[1:]))
    except BrokenPipeError:  # output piped into head
        sys.stderr.close()
        sys.exit(0)
