//! The actuator head's motion over one sample interval.

/// The head's motion over one sample interval of length `dt` starting at `θ = 0`.
///
/// The command ramps linearly (first-order hold) from `from` to `to` over the interval,
/// `x_c(θ) = from + s·θ` with `s = (to − from)/dt`, and the head follows it through the
/// first-order lag `τ·ẋ_h = x_c − x_h`. With `e = x_h − x_c` (its value `e0` at `θ = 0`) the
/// exact solution is
///
/// ```text
/// e(θ)   = −s·τ + (e0 + s·τ)·exp(−θ/τ)
/// x_h(θ) = x_c(θ) + e(θ),        ẋ_h(θ) = s − (e0/τ + s)·exp(−θ/τ)
/// ```
///
/// so the head is evaluated in closed form at every RK4 stage (no integration error). With
/// `τ = 0` the head is the command itself (`e ≡ 0`, `ẋ_h = s`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct HeadSegment {
    from: f64,
    to: f64,
    dt: f64,
    slope: f64,
    e0: f64,
    tau: f64,
}

impl HeadSegment {
    /// The segment from the lag error `e0 = x_h − from` (m) at its start.
    pub(crate) fn new(from: f64, to: f64, e0: f64, dt: f64, tau: f64) -> Self {
        let e0 = if tau > 0.0 { e0 } else { 0.0 };
        Self { from, to, dt, slope: (to - from) / dt, e0, tau }
    }

    /// Head position (m) and velocity (m/s) at `θ` (s) into the interval.
    #[inline]
    pub(crate) fn at(&self, theta: f64) -> (f64, f64) {
        let decay = if self.tau > 0.0 { (-theta / self.tau).exp() } else { 0.0 };
        self.at_with_decay(theta, decay)
    }

    /// As [`HeadSegment::at`], given `decay = exp(−θ/τ)` (precomputed: the stage times are
    /// the same in every interval).
    #[inline]
    pub(crate) fn at_with_decay(&self, theta: f64, decay: f64) -> (f64, f64) {
        let xc = self.command(theta);
        if self.tau > 0.0 {
            let st = self.slope * self.tau;
            let e = -st + (self.e0 + st) * decay;
            (xc + e, self.slope - (self.e0 / self.tau + self.slope) * decay)
        } else {
            (xc, self.slope)
        }
    }

    /// The command (m) at `θ` (s); exactly `to` at the end of the interval.
    #[inline]
    pub(crate) fn command(&self, theta: f64) -> f64 {
        if theta == self.dt { self.to } else { self.from + self.slope * theta }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn closed_form_satisfies_the_lag_equation() {
        // Central difference of x_h against the closed-form velocity, and τ·ẋ_h = x_c − x_h.
        let seg = HeadSegment::new(0.01, 0.012, -0.0003, 1e-3, 5e-3);
        for i in 0..=10 {
            let th = i as f64 * 1e-4;
            let (x, v) = seg.at(th);
            let h = 1e-7;
            let fd = (seg.at(th + h).0 - seg.at(th - h).0) / (2.0 * h);
            assert!((fd - v).abs() < 1e-6, "{fd} {v}");
            assert!((5e-3 * v - (seg.command(th) - x)).abs() < 1e-15);
        }
        assert!((seg.at(0.0).0 - (0.01 - 0.0003)).abs() < 1e-15);
        let th = 3.7e-4;
        assert_eq!(seg.at(th), seg.at_with_decay(th, (-th / 5e-3f64).exp()));
        let ideal = HeadSegment::new(0.0, 0.002, 0.5, 1e-3, 0.0);
        assert_eq!(ideal.at(1e-3), (0.002, 2.0));
    }
}
