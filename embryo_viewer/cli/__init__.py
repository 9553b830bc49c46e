"""The ``embryo-viewer`` command line.

Every command has ``--help``; long steps show a progress bar on a terminal;
exit status 0 on success, 2 on bad input with a one-line message on stderr
(the traceback only with ``--debug``).

:mod:`~embryo_viewer.cli.parser` assembles the parser and runs a command; each command
group lives in its own module (:mod:`~embryo_viewer.cli.build`,
:mod:`~embryo_viewer.cli.evaluate`, :mod:`~embryo_viewer.cli.figures`,
:mod:`~embryo_viewer.cli.video`, :mod:`~embryo_viewer.cli.models`,
:mod:`~embryo_viewer.cli.app`) with its parser beside it;
:mod:`~embryo_viewer.cli.common` holds what they share.
"""

from embryo_viewer.cli.parser import build_parser, main

__all__ = ["build_parser", "main"]
