"""`python3 -m mapfbench.analysis COMMAND ARGS...`: figures, tables or compare (each with
--help). The same as analysis/figures.py, analysis/tables.py and analysis/compare.py."""

import sys

COMMANDS = {
    "figures": "figures (PNG and PDF) per map: TNBE ratio, SOC/SOC_LB, TNBE, step times",
    "tables": "the same numbers as Markdown and/or LaTeX tables",
    "compare": "the nightly check: two result sets run by run",
}


def usage(out):
    out.write("usage: python3 -m mapfbench.analysis {%s} ARGS... (--help on each)\n\n"
              % ",".join(COMMANDS))
    for name, doc in COMMANDS.items():
        out.write("  %-8s %s\n" % (name, doc))


def main(argv=None):
    argv = sys.argv[1:] if argv is None else list(argv)
    if not argv or argv[0] in ("-h", "--help"):
        usage(sys.stdout if argv else sys.stderr)
        return 0 if argv else 2
    command, rest = argv[0], argv[1:]
    if command not in COMMANDS:
        sys.stderr.write("error: unknown command '%s'; available: %s\n"
                         % (command, ", ".join(COMMANDS)))
        return 2
    try:
        from mapfbench.analysis import _require
        _require()
        if command == "figures":
            from mapfbench.analysis.figures import main as run
        elif command == "tables":
            from mapfbench.analysis.tables import main as run
        else:
            from mapfbench.analysis.compare import main as run
    except ImportError as e:  # pandas/scipy/matplotlib missing: one line, exit 2
        sys.stderr.write("error: %s\n" % e)
        return 2
    return run(rest)


if __name__ == "__main__":
    try:
        sys.exit(main())
    except BrokenPipeError:  # output piped into head
        sys.stderr.close()
        sys.exit(0)
