"""Exudyn flexible-multibody model of the whole coilable mast deploying in local coil mode.

The command-line interface lives in :mod:`exudyn_mast.cli`; importing this package does not import Exudyn.
"""
