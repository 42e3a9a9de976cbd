"""``cotmon`` entry point. Each command lives in its own module with a ``register(app)`` function."""

from __future__ import annotations

import importlib
import sqlite3
import sys
from typing import Annotated

import typer

from cotmon.errors import CotmonError

app = typer.Typer(
    name="cotmon",
    help="Check whether a driving VLA's trajectory does what its chain-of-thought says.",
    no_args_is_help=True,
    add_completion=False,
    pretty_exceptions_enable=False,
)


def _print_version(value: bool) -> None:
    if value:
        from cotmon import __version__

        print(f"cotmon {__version__}")
        raise typer.Exit(0)


@app.callback()
def _root(
    version: Annotated[
        bool, typer.Option("--version", is_eager=True, callback=_print_version, help="Print the version and exit")
    ] = False,
) -> None:
    """Check whether a driving VLA's trajectory does what its chain-of-thought says."""


# One module per command group; each defines register(app).
COMMAND_MODULES = [
    "cotmon.cli.data_cmds",
    "cotmon.cli.evidence_cmd",
    "cotmon.cli.claims_cmd",
    "cotmon.cli.eval_cmd",
    "cotmon.cli.check_cmd",
    "cotmon.cli.bench_cmd",
    "cotmon.cli.demo_cmd",
    "cotmon.cli.annotate_cmd",
    "cotmon.cli.analyze_cmd",
    "cotmon.cli.report_cmd",
    "cotmon.cli.plot_cmd",
    "cotmon.cli.serve_cmd",
    "cotmon.cli.stream_cmd",
]

for _mod in COMMAND_MODULES:
    importlib.import_module(_mod).register(app)


def main(argv: list[str] | None = None) -> int:
    """Run the CLI; bad input exits 2 with a one-line reason on stderr."""
    try:
        rv = app(args=argv, standalone_mode=False)  # a command's typer.Exit(code) comes back as rv
    except CotmonError as exc:
        print(f"cotmon: error: {exc}", file=sys.stderr)
        return 2
    except typer.Exit as exc:
        return exc.exit_code
    except typer.Abort:
        print("cotmon: aborted", file=sys.stderr)
        return 130
    except OSError as exc:  # a path that cannot be read or written: say which and why, not a traceback
        where = " -> ".join(str(f) for f in (exc.filename, exc.filename2) if f is not None)
        print(f"cotmon: error: {where + ': ' if where else ''}{exc.strerror or exc}", file=sys.stderr)
        return 2
    except (UnicodeDecodeError, RecursionError) as exc:  # binary or absurdly nested input, wherever it was read
        print(
            f"cotmon: error: an input file is not readable as JSON text ({type(exc).__name__}: {str(exc)[:120]})",
            file=sys.stderr,
        )
        return 2
    except sqlite3.Error as exc:
        print(f"cotmon: error: the database could not be used: {exc}", file=sys.stderr)
        return 2
    except Exception as exc:
        # click's usage errors (typer may ship its own click copy, so match by interface, not class)
        if hasattr(exc, "format_message") and isinstance(getattr(exc, "exit_code", None), int):
            print(f"cotmon: error: {exc.format_message()}", file=sys.stderr)
            return exc.exit_code
        raise
    return rv if isinstance(rv, int) else 0


if __name__ == "__main__":
    sys.exit(main())
