"""`python3 -m mapfbench ARGS...` is the mapfbench command line (`mapfbench --help`): the CLI
binary built with the package (mapfbench/_bin/mapfbench), run in place of the interpreter, so
its exit codes, output and signals are exactly the CLI's."""

import os
import shutil
import sys


def cli_binary():
    """The CLI of this package: the bundled binary, else $MAPFBENCH_BINARY, else `mapfbench`
    on PATH; None when there is none."""
    bundled = os.path.join(os.path.dirname(os.path.abspath(__file__)), "_bin", "mapfbench")
    if os.path.isfile(bundled) and os.access(bundled, os.X_OK):
        return bundled
    env = os.environ.get("MAPFBENCH_BINARY")
    if env and os.path.isfile(env):
        return env
    return shutil.which("mapfbench")


def main(argv=None):
    argv = sys.argv[1:] if argv is None else list(argv)
    exe = cli_binary()
    if exe is None:
        print("error: the mapfbench CLI is not installed with this package (no "
              "mapfbench/_bin/mapfbench); build it (cmake --build build) or "
              "`pip install --no-build-isolation .`", file=sys.stderr)
        return 2
    sys.stdout.flush()
    sys.stderr.flush()
    os.execv(exe, ["python3 -m mapfbench"] + argv)
    return 2  # not reached


if __name__ == "__main__":
    sys.exit(main())
