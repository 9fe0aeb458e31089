"""Campaigns and studies: grid sweeps, Sobol sensitivity, Monte Carlo uncertainty, design inversion.

Every study is a :class:`~campaigns.campaign.Campaign` (a model plus a list of points) run into a
resumable folder store (:mod:`campaigns.store`) on an executor (:mod:`campaigns.executors`: this process,
a local process pool, or a Dask cluster). Python API::

    import campaigns
    campaigns.sweep(["coil_radius_m=0.06:0.09:7"], out="out/sweep")
    campaigns.sobol({"coil_radius_m": (0.07, 0.08)}, samples=256, out="out/sobol")
    campaigns.monte_carlo({"coil_radius_m": "normal:0.5e-3"}, samples=1000, out="out/mc")
    campaigns.invert(12.0, "coil_radius_m", bounds=(0.05, 0.1))

See ``docs/campaigns.md``.
"""

from campaigns.campaign import Campaign
from campaigns.engine import CampaignResult, run_campaign
from campaigns.executors import DaskExecutor, InlineExecutor, LocalExecutor, make_executor
from campaigns.inversion import InversionResult, OutOfReachError, invert
from campaigns.sensitivity import SobolResult, sobol
from campaigns.store import CampaignFolderError, Store
from campaigns.sweep import sweep
from campaigns.uncertainty import MonteCarloResult, Tolerance, monte_carlo

__all__ = ["Campaign", "CampaignResult", "run_campaign", "DaskExecutor", "InlineExecutor", "LocalExecutor",
           "make_executor", "InversionResult", "OutOfReachError", "invert", "SobolResult", "sobol",
           "CampaignFolderError", "Store", "sweep", "MonteCarloResult", "Tolerance", "monte_carlo"]
