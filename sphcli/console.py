"""The ``sphcli`` console script: the command line of cli.py, with Ctrl-C answered from
the first moment.

This module imports nothing heavy, so an interrupt while Python loads numba, pydantic
and the solver (the first half second), while a case loads, or anywhere else outside
a run's time loop ends sphcli with one line and exit status 130 instead of a
traceback or click's "Aborted!" (status 1). Inside the time loop the runner takes
SIGINT itself and stops after the step with a checkpoint (runner.py); a run
interrupted in its set-up says so in ``run.json``.
"""

import signal
import sys

EXIT_INTERRUPTED = 130


def main() -> None:
    """Run the command line; KeyboardInterrupt (and click's Abort, which wraps it)
    anywhere becomes one line on stderr and exit status 130. Once it ends, further
    Ctrl-C are ignored (Python takes a moment to shut numba's threads down)."""
    try:
        import click

        from sphcli.cli import main as command_line

        try:
            status = command_line.main(standalone_mode=False)
        except click.ClickException as exc:
            exc.show()
            sys.exit(exc.exit_code)
        except click.exceptions.Abort:
            raise KeyboardInterrupt from None
        sys.exit(status or 0)
    except KeyboardInterrupt:
        sys.stderr.write("\ninterrupted\n")
        sys.exit(EXIT_INTERRUPTED)
    finally:
        signal.signal(signal.SIGINT, signal.SIG_IGN)
