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

SHIPPED_NETWORK: str
"""The shipped inverse network of the repository the module was built from (the default
of ``network``, as of ``mrdamp simulate``)."""

__version__: str

class Metrics(TypedDict):
    """Peak-to-peak, RMS and max |.| of a signal, in its SI unit."""

    ptp: float
    rms: float
    max_abs: float

class SimulateResult(TypedDict, total=False):
    """``scenario`` and ``metrics`` as ``mrdamp simulate --format json``; ``signals`` the
    time series (``t`` in s first, then each reported signal in SI units)."""

    scenario: dict[str, Any]
    metrics: dict[str, Metrics]
    signals: dict[str, _Array]

def simulate(
    *,
    plant: str,
    road: str,
    suspension: str,
    speed: float | None = None,
    seed: int = 1,
    duration: float | None = None,
    dt: float = 1e-3,
    substeps: int = 10,
    base: str | None = None,
    damper_params: _Path | None = None,
    network: _Path | None = None,
    signals: bool = True,
) -> SimulateResult:
    """One closed-loop run with the settings of ``mrdamp simulate`` (same names, same
    defaults).

    plant: ``quarter-car`` or ``seat``. road: ``bump``, ``random``, ``band-limited`` or
    ``csv:PATH`` (a ``t,x`` profile in s and m). suspension: ``passive``, ``mr-passive`` or
    ``SYSTEM+DAMPER`` (SYSTEM one of smc, skyhook, groundhook, hybrid; DAMPER one of cs,
    hsf, sfm, inverse-rnn). speed: m/s, for bump (default 0.856) and random (default 20).
    seed: of the random and band-limited roads. duration: s; default 5 (bump), 10 (random,
    band-limited), the profile's length (csv). dt: controller sample interval (s).
    substeps: RK4 sub-steps per sample. base: for the seat, the quarter car's suspension
    beneath it (default passive). damper_params: the MR damper's parameter file instead of
    Table 4.1. network: the inverse network of ``+inverse-rnn`` (default
    :data:`SHIPPED_NETWORK`). signals: also return the time series.

    Raises ValueError (bad input, with the CLI's message), OSError (a file that cannot be
    read), RuntimeError (the simulation diverged). Runs with the GIL released.
    """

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
    seed: int = 1,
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
    """NRMSE (a fraction) and the number of samples scored."""

    nrmse: float
    samples: int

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
) -> Score:
    """The NRMSE of a model's force against the record's after ``warmup`` s, as
    ``mrdamp evaluate``; ``model``/``params`` as in :func:`damper_force`."""

class NarxNetwork:
    """A NARX network (thesis sections 5.4-5.5) from a network file. A direct network maps
    voltage (V) and displacement (m) to force (N); an inverse one force (N) and displacement
    (m) to voltage (V)."""

    @staticmethod
    def load(path: _Path) -> NarxNetwork:
        """Reads and validates a network file (OSError when it cannot be read)."""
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
