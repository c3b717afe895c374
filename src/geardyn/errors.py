"""One exception type per domain; every message names the parameter and its value."""


class GeardynError(Exception):
    """Base class of every error geardyn raises on purpose."""


class ConfigError(GeardynError, ValueError):
    """A configuration value is missing, mistyped or outside what is allowed."""


class GeometryError(GeardynError, ValueError):
    """The gear geometry is impossible (undercut, pointed tip, contact ratio < 1, ...)."""


class ConvergenceError(GeardynError, RuntimeError):
    """An iterative solver did not converge; the message names the operating point."""


class IntegrationError(GeardynError, RuntimeError):
    """A time integration diverged or produced non-finite values."""


class DatasetError(GeardynError, OSError):
    """A dataset cannot be read or fails its checksum; the message names the file."""


class OutputError(GeardynError, OSError):
    """An output cannot be written where asked (a device, a directory, a full or read-only
    file system, ...); the message names the path and the cause, and nothing was written."""
