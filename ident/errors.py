"""Exceptions of the identification package.

Every message is one line that names the argument (or dataset, or file) and the field, says what
came and what was expected.
"""


class IdentError(ValueError):
    """Bad argument or data given to an identification function or estimator."""


class NotFittedError(IdentError):
    """A model was used (simulate, predict, save, export) before ``fit`` was called."""


class ModelFormatError(IdentError):
    """A model directory is missing, incomplete or written by another format version."""


class ExportError(IdentError):
    """An export could not be built: its output folder is missing, or no (or a failing) C compiler."""
