"""``simulate(design, config)``: the stowed mast is relaxed, then the slider deploys it (issue 3).

Time 0 of the reported series is the moment the slider starts; the relaxation before it is left out.
The run is split into chunks of one output period; after each chunk the sampled quantities are stored,
so a solver failure keeps everything computed up to the time it reached.
"""

from __future__ import annotations

import sys
import time
import warnings

import numpy as np

from analytic.design import MastDesign
from analytic.errors import SolverError
from exudyn_mast.assembly import MastModel, build_mast
from exudyn_mast.config import SimulationConfig
from exudyn_mast.energy import energy_state
from exudyn_mast.monitor import StepMonitor
from exudyn_mast.relaxation import relax
from exudyn_mast.results import SimulationResult, Series
from exudyn_mast.rotations import rotation_coordinate_indices, wrap_rotation_vectors
from exudyn_mast.sampling import bay_heights_m, classify_bays, node_angles_deg, transition_hinges
from exudyn_mast.solver_settings import dynamic_settings
from exudyn_mast.top_plate import start_slider


def default_duration_s(design: MastDesign, config: SimulationConfig) -> float:
    """Slider time to 99 % of the full travel N (t - h1) (the last 1 % pulls on a straight mast)."""
    return 0.99 * design.number_of_bays * design.travel_per_bay_m / config.speed_m_per_s + 0.5 * config.ramp_time_s


def _sample(model: MastModel, series: Series, t: float, t0: float, monitor: StepMonitor) -> None:
    import exudyn as exu

    mbs, ov = model.mbs, exu.OutputVariableType
    heights = bay_heights_m(model)
    coiled, deployed = classify_bays(model, heights)
    hinge_deg = node_angles_deg(model, model.hinge_nodes[0])
    levels = transition_hinges(model, hinge_deg)
    theta5 = [float(hinge_deg[k]) if levels is not None and k >= 0 else float("nan")
              for k in (levels or [-1] * (model.design.transition_segments + 1))]
    e = energy_state(model)
    series.append(
        time_s=t - t0,
        lanyard_tension_N=float(mbs.GetObjectOutput(model.slider, ov.ForceLocal)[2]),
        top_plate_position_m=float(mbs.GetNodeOutput(model.plate_node, ov.Position)[2]),
        deployed_length_m=float(np.sum(heights[deployed])),
        theta=theta5, strain=e.strain_J, kinetic=e.kinetic_J, dissipated=monitor.dissipated_J,
        coiled_bays=int(coiled.sum()), deployed_bays=int(deployed.sum()),
        node_angles=node_angles_deg(model, model.longerons[0].nodes), first_level=levels)


def simulate(design: MastDesign, config: SimulationConfig | None = None, command: str = "") -> SimulationResult:
    """Deploy ``design`` from its stowed state; raises SolverError (with ``.result``) if the solver fails."""
    import exudyn as exu

    config = config or SimulationConfig()
    wall0 = time.time()
    warnings.filterwarnings("ignore", category=DeprecationWarning, module="exudyn")
    model = build_mast(design, config)
    lie = [n for n in range(model.mbs.systemData.NumberOfNodes())
           if model.mbs.GetNode(n)["nodeType"] == "RigidBodyRotVecLG"]
    rot_idx, rot_ref = rotation_coordinate_indices(model.mbs, lie)

    def wrap() -> None:
        if len(lie):
            wrap_rotation_vectors(model.mbs, rot_idx, rot_ref)

    t0 = relax(model, wrap)
    monitor = StepMonitor(model)
    model.mbs.SetPostStepUserFunction(monitor)
    start_slider(model.mbs, model.slider, t0, config.speed_m_per_s, config.ramp_time_s)
    duration = config.duration_s if config.duration_s is not None else default_duration_s(design, config)
    series = Series(design.transition_segments + 1)
    monitor.active = True
    monitor(model.mbs, t0)  # the relaxed state: the first step starts from it
    _sample(model, series, t0, t0, monitor)
    bar = _progress(config, duration)
    stop_request: list[str] = []
    previous = _install_stop_handlers(stop_request)
    failure, t, dt = None, t0, config.output_period_s
    n_chunks = int(round(duration / dt))
    tail = config.phase_c_duration_s
    stop_at = None
    for i in range(n_chunks):
        if stop_at is None and series.cols["coiled_bays"][-1] <= 1:
            stop_at = t + tail  # phase C: the coil is used up (see phases.py)
        if stop_at is not None and t >= stop_at - 1e-9:
            break
        t_next = t0 + (i + 1) * dt
        try:
            ok = model.mbs.SolveDynamic(dynamic_settings(config, t, t_next, continuing=True),
                                        updateInitialValues=True)
        except Exception as exc:  # exudyn raises SolverError or RuntimeError on a failed step
            ok, cause = False, str(exc).strip().splitlines()[-1] if str(exc).strip() else type(exc).__name__
        else:
            cause = "Newton did not converge at the minimum step size"
        if not ok:
            reached = model.mbs.systemData.GetTime() - t0
            failure = f"solver failed at t = {reached:.4f} s after the slider start (of {duration:.3f} s): {cause}"
            break
        t = t_next
        wrap()
        if stop_request:
            failure = f"stopped by {stop_request[0]} at t = {t - t0:.4f} s after the slider start (of {duration:.3f} s)"
        _sample(model, series, t, t0, monitor)
        if bar is not None:
            bar.update(dt)
        if failure:
            break
    _restore_handlers(previous)
    if bar is not None:
        bar.close()
    result = SimulationResult(design=design, config=config, series=series, monitor=monitor, t0=t0,
                              wall_time_s=time.time() - wall0, command=command, failure=failure)
    if failure:
        err = SolverError(failure)
        err.result = result  # type: ignore[attr-defined]
        raise err
    return result


def _install_stop_handlers(stop_request: list[str]) -> dict:
    """SIGTERM / SIGINT end the run after the current chunk, keeping (and writing) the series."""
    import signal
    import threading

    if threading.current_thread() is not threading.main_thread():
        return {}

    def handler(signum, frame):  # noqa: ARG001
        stop_request.append(signal.Signals(signum).name)

    return {sig: signal.signal(sig, handler) for sig in (signal.SIGTERM, signal.SIGINT)}


def _restore_handlers(previous: dict) -> None:
    import signal

    for sig, h in previous.items():
        signal.signal(sig, h)


def _progress(config: SimulationConfig, duration: float):
    if not config.progress:
        return None
    from tqdm import tqdm

    return tqdm(total=round(duration, 6), unit="s", desc="simulated", mininterval=2.0, file=sys.stderr,
                bar_format="{desc} {n:.2f}/{total:.2f} s |{bar}| wall {elapsed} < left {remaining}")
