"""Type stubs of the native module ``mrdamp._mrdamp`` (re-exported by ``mrdamp``)."""

import os
from typing import Any, Mapping, Sequence, TypedDict, Union

import numpy as np
import numpy.typing as npt

_Array = npt.NDArray[np.float64]
_ArrayLike = Union[npt.ArrayLike, Sequence[float]]
_Path = Union[str, "os.PathLike[str]"]
#: ``None`` (the model's preset), a parameter file's path, a dict of some parameter values
#: (over the preset), or a whole parameter file's dict (``{"model", "parameters"}``, e.g.
#: what :func:`identify` returns).
_Params = Union[None, _Path, Mapping[str, Any]]

SHIPPED_NETWORKS: list[str]
"""The networks built into the package (``inverse-rnn`` is the default ``network`` of
:func:`simulate`, shown as ``inverse-rnn (shipped)`` in a scenario); see
:func:`shipped_network`."""

__version__: str

class Metrics(TypedDict):
    """Peak-to-peak, RMS and max |.| of a signal, in its SI unit."""

    ptp: float
    rms: float
    max_abs: float

class WeightedSummary(TypedDict):
    """ISO 2631-1 weighted RMS ``a_w`` (m/s^2) and VDV (m/s^1.75)."""

    a_w: float
    vdv: float

class RunComfort(TypedDict, total=False):
    """The ``comfort`` object of ``mrdamp simulate --format json`` (Wk weighting)."""

    body: WeightedSummary | None
    seat: WeightedSummary
    weighting: str

class SimulateResult(TypedDict, total=False):
    """``scenario``, ``metrics`` and ``comfort`` as ``mrdamp simulate --format json``
    (``comfort`` None when dt > 2.5 ms); ``signals`` the time series (``t`` in s first, then
    each reported signal in SI units)."""

    scenario: dict[str, Any]
    metrics: dict[str, Metrics]
    comfort: RunComfort | None
    signals: dict[str, _Array]

def simulate(
    *,
    plant: str | None = None,
    road: str | None = None,
    suspension: str | None = None,
    speed: float | None = None,
    seed: int | None = None,
    duration: float | None = None,
    dt: float | None = None,
    substeps: int | None = None,
    base: str | None = None,
    damper_params: _Path | None = None,
    network: _Path | None = None,
    vehicle_params: _Path | None = None,
    controller_params: _Path | None = None,
    smc_lambda: float | None = None,
    smc_mu: float | None = None,
    smc_phi: float | None = None,
    smc_boundary: float | None = None,
    smc_c_ref: float | None = None,
    smc_k_ref: float | None = None,
    smc_m0: float | None = None,
    smc_m_ref: float | None = None,
    scenario: _Path | Mapping[str, Any] | None = None,
    signals: bool = True,
) -> SimulateResult:
    """One closed-loop run with the settings of ``mrdamp simulate`` (same names as its
    flags, same defaults, resolved by the same Rust function).

    plant: ``quarter-car``, ``seat``, ``half-car`` or ``full-car``. road: ``bump``,
    ``random``, ``band-limited``, ``csv:PATH`` (a ``t,x`` profile in s and m),
    ``iso8608:CLASS`` (A-H) or ``iso8608:gd=G,w=W[,n_min=,n_max=,length=,tracks=]``.
    suspension: ``passive``, ``mr-passive`` or ``SYSTEM+DAMPER`` (SYSTEM one of smc,
    skyhook, groundhook, hybrid, modal-skyhook (cars); DAMPER one of cs, hsf, sfm,
    inverse-rnn). speed: m/s, for bump (default 0.856), random and iso8608 (default 20); on a
    car also the forward speed on other roads. seed: of the random, band-limited and iso8608
    roads (default 1). duration: s; default 5 (bump), 10 (random, band-limited, iso8608), the
    profile's length (csv). dt: controller sample interval (s, default 1e-3). substeps: RK4
    sub-steps per sample (default 10). base: for the seat, the quarter car's suspension
    beneath it (default passive). damper_params: the MR damper's parameter file instead of
    Table 4.1. network: the inverse network file of ``+inverse-rnn`` (default the shipped
    ``inverse-rnn``). vehicle_params: a car's parameter file instead of the shipped sedan.
    controller_params: a JSON file of controller settings (``mrdamp simulate --controller-params``).
    smc_*: the sliding mode's settings (Table 6.2 by default). scenario: a base scenario (a
    TOML/JSON file's path as ``mrdamp simulate --scenario``, or the ``scenario`` dict of a
    result) that the other keywords given override. signals: also return the time series.

    Raises ValueError (bad input, the CLI's message naming the keyword), OSError (a file that cannot be
    read), RuntimeError (the simulation diverged). Runs with the GIL released.
    """

def scenario_toml(scenario: Mapping[str, Any]) -> str:
    """The TOML text of a result's ``scenario`` (what ``mrdamp simulate --save-scenario``
    writes); rerun it with ``simulate(scenario=PATH)`` or ``mrdamp simulate --scenario``."""

class ComfortMetrics(TypedDict):
    """ISO 2631-1 evaluation values: a_w, MTVV, RMS in m/s^2, VDV in m/s^1.75."""

    a_w: float
    vdv: float
    mtvv: float
    crest_factor: float
    rms: float

def comfort(acceleration: _ArrayLike, dt: float, weighting: str = "wk") -> ComfortMetrics:
    """ISO 2631-1 a_w, VDV, MTVV (1 s), crest factor and unweighted RMS of ``acceleration``
    (m/s^2, every ``dt`` s) under ``weighting`` (``wk`` vertical, ``wd`` horizontal, ``wf``
    motion sickness), as ``mrdamp comfort --format json``."""

def weighted(acceleration: _ArrayLike, dt: float, weighting: str = "wk") -> _Array:
    """``acceleration`` through the ISO 2631-1 frequency weighting (filter from rest)."""

class RoadSamples(TypedDict):
    """A road sampled every ``dt``: its spec as in a scenario, and the excitation."""

    spec: dict[str, Any]
    t: _Array
    displacement: _Array
    velocity: _Array
    acceleration: _Array

def road(
    road: str,
    *,
    speed: float | None = None,
    seed: int | None = None,
    duration: float | None = None,
    dt: float = 1e-3,
) -> RoadSamples:
    """The road of ``mrdamp simulate --road`` (same ``speed``, ``seed``, ``duration`` and
    defaults) sampled every ``dt`` s from 0 to ``duration``: t (s), displacement (m),
    velocity (m/s), acceleration (m/s^2)."""

def damper_force(
    model: str | None,
    x: _ArrayLike,
    xdot: _ArrayLike,
    voltage: _ArrayLike | float,
    dt: float,
    params: _Params = None,
    *,
    substeps: int = 10,
) -> _Array:
    """The force (N, positive resisting extension) of a damper model driven from rest along
    the displacement ``x`` (m) and velocity ``xdot`` (m/s) sampled every ``dt`` s (cubic
    Hermite motion between samples), with the command ``voltage`` (V, an array or a number)
    held over each interval, integrated with ``substeps`` RK4 steps per sample.

    model: ``modified-bouc-wen`` (Table 4.1), ``bouc-wen`` or ``bingham`` (derived from it),
    or None when ``params`` is a parameter file."""

def identify(
    model: str,
    x: _ArrayLike,
    voltage: _ArrayLike | float,
    force: _ArrayLike,
    dt: float,
    *,
    xdot: _ArrayLike | None = None,
    t0: float = 0.0,
    holdout: float = 0.2,
    seed: int = 1,
    warmup: float = 0.0,
    motion: str = "hermite",
    a_gauge: float = 58.0,
    fit_n: bool = False,
    generations: int = 100,
    population: int = 48,
) -> dict[str, Any]:
    """Fits ``model`` to a test record (x in m, voltage in V, force in N, every ``dt`` s) as
    ``mrdamp identify`` does, with its settings and defaults; returns the dict of its
    ``--out`` file (``model``, ``parameters``, ``standard_errors``, ``nrmse_fit``,
    ``nrmse_holdout``, ...), itself a parameter file. Without ``xdot`` the velocity is
    differentiated from ``x``; ``motion`` is ``hermite`` or ``linear``."""

class Score(TypedDict):
    """NRMSE (a fraction), the number of samples scored, and the record's sensor defects."""

    nrmse: float
    samples: int
    data_quality: dict[str, Any]

def evaluate(
    model: str | None,
    x: _ArrayLike,
    voltage: _ArrayLike | float,
    force: _ArrayLike,
    dt: float,
    params: _Params = None,
    *,
    xdot: _ArrayLike | None = None,
    t0: float = 0.0,
    warmup: float = 0.0,
    motion: str = "hermite",
    keep_saturated: bool = False,
) -> Score:
    """The NRMSE of a model's force against the record's after ``warmup`` s, as
    ``mrdamp evaluate`` (saturated samples left out unless ``keep_saturated``; the record's
    ``data_quality`` beside it); ``model``/``params`` as in :func:`damper_force`."""

class NarxNetwork:
    """A NARX network (thesis sections 5.4-5.5) from a network file. A direct network maps
    voltage (V) and displacement (m) to force (N); an inverse one force (N) and displacement
    (m) to voltage (V)."""

    @staticmethod
    def load(path: _Path) -> NarxNetwork:
        """Reads and validates a network file (OSError when it cannot be read)."""
    @staticmethod
    def shipped(name: str) -> NarxNetwork:
        """A network built into the package (one of :data:`SHIPPED_NETWORKS`)."""
    @property
    def spec(self) -> dict[str, Any]:
        """The structure: direction, feedback, taps, hidden layers, dt."""
    @property
    def dt(self) -> float:
        """The sample interval (s) it was trained at."""
    @property
    def recurrent(self) -> bool:
        """True for a recurrent (free-running) network."""
    def free_run(self, e0: _ArrayLike, x: _ArrayLike) -> _Array:
        """Free-run prediction: ``out[0]`` the initial condition, ``out[k+1]`` from
        ``(e0[k], x[k])`` and the network's own past outputs."""
    def one_step(self, e0: _ArrayLike, x: _ArrayLike, y: _ArrayLike) -> _Array:
        """One-step-ahead prediction with the measured outputs ``y`` in the output taps."""
    def predict(self, e0: _ArrayLike, x: _ArrayLike, y: _ArrayLike | None = None) -> _Array:
        """The network's own mode: one-step (needs ``y``) or free-run (recurrent)."""
    def to_json(self) -> str:
        """The network file's JSON text."""

def load_network(path: _Path) -> NarxNetwork:
    """Reads the network file at ``path`` (see :class:`NarxNetwork`)."""

def shipped_network(name: str) -> NarxNetwork:
    """A network built into the package (one of :data:`SHIPPED_NETWORKS`)."""
