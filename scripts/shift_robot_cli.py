"""The command-line tool as the scripts run it (target/release/shift-robot): what it prints on
stdout, and when it refuses its input (a shifter or study file with the line at fault, a missing
file), its own message on stderr and its status, not a Python traceback around it."""

import pathlib
import subprocess
import sys

CLI = pathlib.Path(__file__).resolve().parent.parent / "target" / "release" / "shift-robot"

# The tool's exit status for a verdict against a spec that FAILS, its output written all the same
# (SPEC_FAILS in src/bin/shift-robot/main.rs); a script that judges a spec exits with it too.
SPEC_FAILS = 3


def run(args, cli=CLI, capture=True, judged=False):
    """Run the tool with `args`: its stdout as text when `capture` (else it goes to the script's
    stdout). Its stderr is the script's. When it fails, the script exits with its status; with
    `judged` (a command judging a spec), a FAIL verdict is the command's output and not a failure."""
    try:
        done = subprocess.run([str(cli), *map(str, args)], stdout=subprocess.PIPE if capture else None, text=True)
    except OSError as e:
        # no tool there, or not a program: in one line, not a traceback
        sys.exit(f"{cli}: {e.strerror} (bash scripts/build_cli.sh builds the tool)")
    if done.returncode != 0 and not (judged and done.returncode == SPEC_FAILS):
        sys.exit(done.returncode)
    return done.stdout
