#!/usr/bin/env python3
"""Compare suspension controllers on the quarter car: passive, skyhook + continuous-state
(CS) damper control, and sliding mode + CS, on the same random road. Prints the body
acceleration RMS and the ISO 2631-1 Wk comfort values, and plots the body-acceleration PSDs
(Welch, matplotlib's ``mlab.psd``).

    pip install ./crates/python matplotlib
    python examples/python/compare_controllers.py                  # a window
    python examples/python/compare_controllers.py --out psd.png    # headless, to a file

matplotlib is optional: without it the table is printed and the plot skipped.
"""

from __future__ import annotations

import argparse
import sys

import mrdamp

SUSPENSIONS = ["passive", "skyhook+cs", "smc+cs"]


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--road", default="random", help="any mrdamp simulate --road (default random)")
    parser.add_argument("--duration", type=float, default=20.0, help="simulated time (s), default 20")
    parser.add_argument("--seed", type=int, default=1, help="road seed (default 1)")
    parser.add_argument("--out", help="write the figure to this file (PNG, SVG, PDF) instead of a window")
    args = parser.parse_args()

    runs = {
        s: mrdamp.simulate(
            plant="quarter-car", road=args.road, suspension=s, duration=args.duration, seed=args.seed
        )
        for s in SUSPENSIONS
    }
    dt = runs["passive"]["scenario"]["sim"]["dt"]
    print(f"quarter car, road {args.road} (seed {args.seed}), {args.duration} s")
    print(f"{'suspension':<12} {'rms a_b (m/s^2)':>16} {'Wk a_w (m/s^2)':>15} {'VDV (m/s^1.75)':>15}")
    for s, run in runs.items():
        body = run["signals"]["body_acceleration"]
        c = mrdamp.comfort(body, dt, "wk")
        print(f"{s:<12} {run['metrics']['body_acceleration']['rms']:>16.4f} {c['a_w']:>15.4f} {c['vdv']:>15.4f}")

    try:
        import matplotlib

        if args.out:
            matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        from matplotlib import mlab
    except ImportError:
        print("matplotlib is not installed (pip install matplotlib): no plot", file=sys.stderr)
        return 0

    fig, ax = plt.subplots(figsize=(7, 4.5))
    nfft = 4096
    for s, run in runs.items():
        psd, freq = mlab.psd(
            run["signals"]["body_acceleration"], NFFT=nfft, Fs=1.0 / dt, noverlap=nfft // 2, detrend="mean"
        )
        ax.loglog(freq[1:], psd[1:], label=s)
    ax.set_xlim(0.3, 50.0)
    ax.set_xlabel("frequency (Hz)")
    ax.set_ylabel("body acceleration PSD ((m/s²)²/Hz)")
    ax.set_title(f"Quarter car, {args.road} road, {args.duration:g} s")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend()
    fig.tight_layout()
    if args.out:
        fig.savefig(args.out, dpi=120)
        print(f"wrote {args.out}")
    else:
        plt.show()
    return 0


if __name__ == "__main__":
    sys.exit(main())
