"""mrdamp: magnetorheological damper models, their identification, and suspension control.

The numerics are the Rust library's (this package is built from the workspace's
``crates/python`` with PyO3 and maturin); arrays go in and out as numpy arrays.

- :func:`simulate` -- one closed-loop run with ``mrdamp simulate``'s settings (same names,
  same defaults); ``scenario`` and ``metrics`` equal ``mrdamp simulate --format json``.
- :func:`sweep` -- a grid of such runs, locally or on any ``concurrent.futures.Executor``
  (e.g. Dask's distributed scheduler).
- :func:`road` -- a road of ``--road`` (bump, random, band-limited, ISO 8608 classes A-H or
  ``iso8608:gd=...,w=...``, CSV) sampled on a time grid.
- :func:`comfort`, :func:`weighted` -- ISO 2631-1 a_w, VDV, MTVV, crest factor (Wk, Wd, Wf).
- :func:`scenario_toml` -- a run's scenario as the TOML ``mrdamp simulate --scenario`` reads.
- :func:`damper_force` -- a damper model driven along a prescribed motion.
- :func:`identify`, :func:`evaluate` -- output-error fits and scores from arrays.
- :func:`load_network`, :func:`shipped_network`, :class:`NarxNetwork` -- the NARX networks.

Bad input raises ``ValueError`` with the CLI's message naming the keyword, an unreadable file ``OSError``, a
diverged simulation ``RuntimeError``.
"""

from ._mrdamp import (
    SHIPPED_NETWORKS,
    NarxNetwork,
    __version__,
    comfort,
    damper_force,
    evaluate,
    identify,
    load_network,
    road,
    scenario_toml,
    shipped_network,
    simulate,
    weighted,
)
from ._sweep import SIMULATE_SETTINGS, expand_grid, sweep

__all__ = [
    "SHIPPED_NETWORKS",
    "SIMULATE_SETTINGS",
    "NarxNetwork",
    "__version__",
    "comfort",
    "damper_force",
    "evaluate",
    "expand_grid",
    "identify",
    "load_network",
    "road",
    "scenario_toml",
    "shipped_network",
    "simulate",
    "sweep",
    "weighted",
]
