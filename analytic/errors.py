"""Exceptions of the project: each carries a one-line message meant for the user."""


class MastError(Exception):
    """Base class of every error the toolkit reports to a user (CLI: one line, exit 2)."""


class DesignError(MastError, ValueError):
    """A design field, preset, option or file is invalid; the message names it and its allowed range."""


class SolverError(MastError, RuntimeError):
    """A numerical method failed; the message says which, and what was computed before it stopped."""


class NoRootError(SolverError):
    """No admissible lanyard tension makes theta_1(t) = theta_deploy (Figure 10 iteration)."""
