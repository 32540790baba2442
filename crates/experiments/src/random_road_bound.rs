//! The random-road bound (SPEC §8): for the linear conventional passive quarter car (Table 6.1,
//! 980 N·s/m) on any road `ẋ_r + a·x_r = w` (`w` white), the stationary ratios
//! `RMS(BA)/RMS(SWS)` and `RMS(DTL)/RMS(SWS)` depend on the corner `a` (1/s) only — not on the
//! intensity — so their minimum over `a` bounds what any reading of eq 6.23 can give.
//!
//! The covariance `P` of the state `[x_b, ẋ_b, x_w, ẋ_w, x_r]` (with the seat of §7.2 on the
//! body: `[…, x_s, ẋ_s]`) solves `A·P + P·Aᵀ + B·W·Bᵀ = 0` (`mrdamp_optim::dense::lyapunov`);
//! each output `y = c·x` has variance `c·P·cᵀ`.

use mrdamp_bouc_wen::LinearViscous;
use mrdamp_core::Error;
use mrdamp_plants::{QuarterCarParams, SeatParams};
use serde::{Deserialize, Serialize};

/// Number of states: quarter car (4), road (1), seat (2).
const N: usize = 7;

/// Stationary RMS values (SI) of the passive car and seat on the road `ẋ_r + a·x_r = w`
/// scaled so that the road's variance is `sigma2` (m²).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct StationaryRms {
    /// The road's corner `a` (1/s).
    pub corner: f64,
    /// RMS suspension working space (m).
    pub sws: f64,
    /// RMS body acceleration (m/s²).
    pub body_acceleration: f64,
    /// RMS dynamic tyre load (N).
    pub dynamic_tyre_load: f64,
    /// RMS seat travel `x_s − x_b` (m).
    pub seat_travel: f64,
    /// RMS seat acceleration (m/s²).
    pub seat_acceleration: f64,
}

impl StationaryRms {
    /// `RMS(BA)/RMS(SWS)` (1/s²).
    pub fn ba_per_sws(&self) -> f64 {
        self.body_acceleration / self.sws
    }
    /// `RMS(DTL)/RMS(SWS)` (N/m).
    pub fn dtl_per_sws(&self) -> f64 {
        self.dynamic_tyre_load / self.sws
    }
    /// `RMS(seat acceleration)/RMS(seat travel)` (1/s²).
    pub fn seat_acc_per_travel(&self) -> f64 {
        self.seat_acceleration / self.seat_travel
    }
}

/// The linear passive models: Table 6.1 with the 980 N·s/m damper, and the §7.2 seat with
/// its 830 N·s/m damper on the body.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct PassiveModels {
    /// Quarter car.
    pub quarter_car: QuarterCarParams,
    /// Its damper (N·s/m).
    pub c_s: f64,
    /// Seat.
    pub seat: SeatParams,
    /// The seat's damper (N·s/m).
    pub seat_c: f64,
}

impl Default for PassiveModels {
    fn default() -> Self {
        Self {
            quarter_car: QuarterCarParams::table_6_1(),
            c_s: LinearViscous::table_6_1().c,
            seat: SeatParams::section_7_2(),
            seat_c: LinearViscous::seat_section_7_2().c,
        }
    }
}

fn quad(c: &[f64; N], p: &[f64]) -> f64 {
    (0..N).map(|i| (0..N).map(|j| c[i] * p[i * N + j] * c[j]).sum::<f64>()).sum()
}

impl PassiveModels {
    /// The stationary RMS values for corner `a` (1/s, > 0) and road variance `sigma2` (m²):
    /// the white noise has intensity `2·sigma2·a`.
    ///
    /// # Errors
    /// [`Error::InvalidParameter`] for a non-positive `a` or `sigma2`; [`Error::Data`] when
    /// the Lyapunov equation is singular.
    pub fn stationary(&self, a: f64, sigma2: f64) -> Result<StationaryRms, Error> {
        mrdamp_core::ensure_positive("corner", a, "1/s")?;
        mrdamp_core::ensure_positive("sigma2", sigma2, "m^2")?;
        let q = self.quarter_car;
        let (mb, mw, ks, kt, cs) = (q.m_b, q.m_w, q.k_s, q.k_t, self.c_s);
        let (ms, kss, css) = (self.seat.m_s, self.seat.k_s, self.seat_c);
        #[rustfmt::skip]
        let a_mat: [f64; N * N] = [
            0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0,
            -ks / mb, -cs / mb, ks / mb, cs / mb, 0.0, 0.0, 0.0,
            0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0,
            ks / mw, cs / mw, -(ks + kt) / mw, -cs / mw, kt / mw, 0.0, 0.0,
            0.0, 0.0, 0.0, 0.0, -a, 0.0, 0.0,
            0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0,
            kss / ms, css / ms, 0.0, 0.0, 0.0, -kss / ms, -css / ms,
        ];
        let mut w = [0.0; N * N];
        w[4 * N + 4] = 2.0 * sigma2 * a;
        let p = mrdamp_optim::dense::lyapunov(&a_mat, &w, N).ok_or_else(|| {
            Error::data("random-road bound", format!("singular Lyapunov equation at a = {a}"))
        })?;
        let sws = [1.0, 0.0, -1.0, 0.0, 0.0, 0.0, 0.0];
        let ba = [-ks / mb, -cs / mb, ks / mb, cs / mb, 0.0, 0.0, 0.0];
        let dtl = [0.0, 0.0, kt, 0.0, -kt, 0.0, 0.0];
        let travel = [-1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0];
        let seat_acc = [kss / ms, css / ms, 0.0, 0.0, 0.0, -kss / ms, -css / ms];
        Ok(StationaryRms {
            corner: a,
            sws: quad(&sws, &p).sqrt(),
            body_acceleration: quad(&ba, &p).sqrt(),
            dynamic_tyre_load: quad(&dtl, &p).sqrt(),
            seat_travel: quad(&travel, &p).sqrt(),
            seat_acceleration: quad(&seat_acc, &p).sqrt(),
        })
    }
}

/// The ratio curves over a logarithmic range of corners and their extremes.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct RoadBound {
    /// The models.
    pub models: PassiveModels,
    /// The road variance used for the absolute values (m²; the ratios do not depend on it).
    pub sigma2: f64,
    /// One entry per corner, ascending.
    pub curve: Vec<StationaryRms>,
    /// The thesis's corner `ρV = 0.45·20 = 9 1/s` (SPEC §6 reading).
    pub thesis: StationaryRms,
}

/// Smallest and largest value of `f` along the curve, with the corners (1/s) where they occur.
pub fn extremes(curve: &[StationaryRms], f: impl Fn(&StationaryRms) -> f64) -> ((f64, f64), (f64, f64)) {
    let mut lo = (f64::INFINITY, f64::NAN);
    let mut hi = (f64::NEG_INFINITY, f64::NAN);
    for s in curve {
        let v = f(s);
        if v < lo.0 {
            lo = (v, s.corner);
        }
        if v > hi.0 {
            hi = (v, s.corner);
        }
    }
    (lo, hi)
}

/// The curves for `points` corners logarithmically spaced over `[a_min, a_max]` (1/s), with
/// the thesis road's σ² = 300 mm².
///
/// # Errors
/// A bad range (`0 < a_min < a_max`, `points ≥ 2`), or as [`PassiveModels::stationary`].
pub fn road_bound(a_min: f64, a_max: f64, points: usize) -> Result<RoadBound, Error> {
    mrdamp_core::ensure_positive("a_min", a_min, "1/s")?;
    if !(a_max.is_finite() && a_max > a_min) {
        return Err(Error::invalid("a_max", a_max, format!("must be finite and > a_min = {a_min} (1/s)")));
    }
    if points < 2 {
        return Err(Error::invalid("points", points, "must be >= 2"));
    }
    let models = PassiveModels::default();
    let sigma2 = 300e-6;
    let step = (a_max / a_min).ln() / (points - 1) as f64;
    let curve = (0..points)
        .map(|i| models.stationary(a_min * (step * i as f64).exp(), sigma2))
        .collect::<Result<Vec<_>, _>>()?;
    Ok(RoadBound { models, sigma2, curve, thesis: models.stationary(0.45 * 20.0, sigma2)? })
}

#[cfg(test)]
mod tests {
    use mrdamp_plants::QuarterCar;
    use mrdamp_road::{RandomRoad, RandomRoadConfig};
    use mrdamp_scenario::{ControllerSpec, Hardware, Suspension, Target};
    use mrdamp_sim::SimConfig;

    use super::*;

    /// The Lyapunov solution against a long simulation of the same linear car on the exact
    /// AR(1) road of eq 6.23 (a = 9 1/s): 3 × 200 s, the first 2 s dropped. The RMS
    /// estimates' sampling error is about 1–2 % (body mode correlation time ≈ 0.5 s), so
    /// 5 % separates a wrong covariance from noise.
    #[test]
    fn lyapunov_matches_a_long_simulation() {
        let models = PassiveModels::default();
        let want = models.stationary(9.0, 300e-6).unwrap();
        let (dur, dt) = (200.0, 1e-3);
        let mut sums = [0.0; 3];
        let mut n = 0.0;
        for seed in 1..=3 {
            let road = RandomRoad::new(RandomRoadConfig::thesis(seed, dur), dt).unwrap();
            let plant = QuarterCar::new(models.quarter_car).unwrap();
            let damper = LinearViscous { c: models.c_s };
            let hardware = Hardware::one_damper(plant, road, damper, damper);
            let mut r = mrdamp_sim::Record::default();
            let sim = SimConfig { duration: dur, ..SimConfig::default() };
            ControllerSpec::new(Suspension::Passive, Target::Vehicle).run(hardware, &sim, &mut r).unwrap();
            for (k, name) in ["sws", "body_acceleration", "dynamic_tyre_load"].iter().enumerate() {
                let c = &r.column(name).unwrap()[2000..];
                sums[k] += c.iter().map(|x| x * x).sum::<f64>();
                if k == 0 {
                    n += c.len() as f64;
                }
            }
        }
        let got = sums.map(|s| (s / n).sqrt());
        let rel = |a: f64, b: f64| (a - b).abs() / b;
        assert!(rel(got[0], want.sws) < 0.05, "sws {} vs {}", got[0], want.sws);
        assert!(rel(got[1], want.body_acceleration) < 0.05, "ba {} vs {}", got[1], want.body_acceleration);
        assert!(rel(got[2], want.dynamic_tyre_load) < 0.05, "dtl {} vs {}", got[2], want.dynamic_tyre_load);
        assert!(rel(got[1] / got[0], want.ba_per_sws()) < 0.05);
    }

    #[test]
    fn ratios_do_not_depend_on_the_intensity() {
        let m = PassiveModels::default();
        let (a, b) = (m.stationary(3.0, 1e-6).unwrap(), m.stationary(3.0, 1.0).unwrap());
        assert!((a.ba_per_sws() - b.ba_per_sws()).abs() < 1e-9 * a.ba_per_sws());
        assert!((b.sws / a.sws - 1000.0).abs() < 1e-6);
        assert!(road_bound(1.0, 0.5, 10).is_err() && m.stationary(0.0, 1.0).is_err());
    }
}
