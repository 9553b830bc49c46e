"""Errors the user can act on.

Every error raised for bad input derives from :class:`InputError`; its message
says what is wrong and where (file, line, face, landmark, partition). The
command line prints it on one line and exits with status 2; the app shows it
in a dialog.
"""


class InputError(Exception):
    """Bad input: a file, a parameter or a set of landmarks the program cannot use."""


class MeshError(InputError):
    """A mesh file or mesh array that cannot be used."""


class ProjectError(InputError):
    """A project file that cannot be used."""


class FitError(InputError):
    """Landmarks from which no valid deformation can be fitted."""


def one_line(text: str) -> str:
    """``text`` with its control characters (a newline in a file name, a NUL byte, a
    lone surrogate) escaped: an error is one line whatever the paths it names hold."""
    return "".join(c if c.isprintable() else repr(c)[1:-1] for c in text)
