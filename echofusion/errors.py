"""The package's exceptions. Every error a user can cause derives from :class:`EchoFusionError`;
the command line turns it into one line on stderr and exit status 2."""


class EchoFusionError(Exception):
    """Base class of every EchoFusion error."""


class InputError(EchoFusionError):
    """A file, folder or array given by the user cannot be used (missing, unreadable, wrong shape, NaNs)."""


class SectorNotFoundError(InputError):
    """No ultrasound sector (two straight edges meeting at an apex) could be found in a volume."""


class ConfigError(EchoFusionError):
    """A configuration file or option is invalid."""


class WeightsError(EchoFusionError):
    """Model weights are missing, unsafe or do not match the network."""


class MissingDependencyError(EchoFusionError):
    """An optional dependency is not installed; the message says how to install it."""


class OutputError(EchoFusionError):
    """An output cannot be written (disk full, permission denied, OUT taken by another run, OUT
    exists and ``--overwrite`` was not given); nothing is left under the output's final name."""


class ResourceError(EchoFusionError):
    """A setting would need more memory (or another resource) than the machine has; the message
    says how much it would need."""
