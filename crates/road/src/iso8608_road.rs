//! Generating an ISO 8608 road in space and driving it at a speed.
//!
//! Spatial frequency `n` in **cycles/m**, distance `s` in m, elevation in m (see
//! [`crate::Iso8608Profile`]).
//!
//! **Method (sum of cosines with random phases, by inverse FFT).** A road of length `L` (m)
//! is one period of `z(s) = Σ_k A_k cos(2π n_k s + φ_k)` on the lines `n_k = k/L`. Line `k`
//! stands for the interval `[n_k − 1/(2L), n_k + 1/(2L)]` clipped to the band
//! `[n_min, n_max]`; its amplitude is `A_k = sqrt(2 ∫ G_d(n) dn)` over that interval
//! (analytically), so `Var z = Σ A_k²/2` is exactly the integral of `G_d` over the band and a
//! line outside the band has no energy. The phases `φ_k` are uniform on `[0, 2π)`, drawn in
//! line order from `mrdamp_signal::stream(seed, "iso8608-left")` (and `"iso8608-right"` for
//! an independent right track). `z`, `dz/ds` and `d²z/ds²` are synthesised exactly on a grid
//! of `N` points (`N` the power of two ≥ `16·n_max·L`, at least 16 points per shortest
//! wavelength) by `mrdamp_signal::cosine_series`, and interpolated between grid points by
//! the cubic Hermite rule of [`BaseMotion`] (distance in place of time). The road depends on
//! the profile and the seed only — never on the speed or the time step — so one road serves
//! every speed, and a vehicle at speed `V` sees `x_r(t) = z(V t)`, `ẋ_r = V z'`, `ẍ_r = V² z''`.
//! Interpolation errors at the shortest wavelength (16 points): elevation and slope
//! `(2π/16)⁴/384 ≈ 6e-5` of their amplitude, curvature (linear) `(2π/16)²/8 ≈ 2 %`.

use std::f64::consts::PI;
use std::sync::Arc;

use mrdamp_core::{Error, Excitation, Result, Road, ensure_non_negative, ensure_positive};
use mrdamp_signal::{cosine_series, stream, uniform};

use crate::{BaseMotion, Iso8608Profile, MAX_SAMPLES, Tracks};

/// A wheel track: the left or the right one.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Side {
    /// The left track (the one a quarter car drives).
    Left,
    /// The right track.
    Right,
}

/// The elevation of a track at a distance, with its first two derivatives in distance.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct TrackPoint {
    /// Elevation `z` (m).
    pub elevation: f64,
    /// Slope `dz/ds` (m/m).
    pub slope: f64,
    /// Curvature `d²z/ds²` (1/m).
    pub curvature: f64,
}

/// One track of an ISO 8608 road in space: periodic with the road's length.
#[derive(Clone, Debug, PartialEq)]
pub struct SpatialTrack {
    /// `z, z', z''` on the grid, distance in place of time, the first point repeated at `s = L`.
    grid: BaseMotion,
    length: f64,
}

impl SpatialTrack {
    /// The road length (m), the period of the track.
    pub fn length(&self) -> f64 {
        self.length
    }

    /// The grid spacing (m) of the synthesised samples.
    pub fn spacing(&self) -> f64 {
        self.grid.dt()
    }

    /// The elevation (m) at `distance` (m), taken modulo the road length.
    pub fn elevation_at(&self, distance: f64) -> f64 {
        self.at(distance).elevation
    }

    /// Elevation (m), slope (m/m) and curvature (1/m) at `distance` (m), modulo the length.
    pub fn at(&self, distance: f64) -> TrackPoint {
        let s = distance.rem_euclid(self.length);
        let e = self.grid.excitation(s);
        TrackPoint { elevation: e.displacement, slope: e.velocity, curvature: e.acceleration }
    }

    /// The synthesised elevations (m) at `s_j = j·spacing`, `j = 0..N` (one period, the
    /// end point `s = L` excluded).
    pub fn samples(&self) -> Vec<f64> {
        let n = self.grid.len() - 1;
        (0..n).map(|j| self.grid.excitation(j as f64 * self.spacing()).displacement).collect()
    }
}

/// An ISO 8608 road generated in space: a left and a right [`SpatialTrack`].
#[derive(Clone, Debug, PartialEq)]
pub struct Iso8608Road {
    profile: Iso8608Profile,
    seed: u64,
    left: Arc<SpatialTrack>,
    right: Arc<SpatialTrack>,
}

/// One track realisation of `profile` from the phase stream `name` of `seed`.
fn synthesise(profile: &Iso8608Profile, seed: u64, name: &str) -> Result<SpatialTrack> {
    let length = profile.length;
    let wanted = (16.0 * profile.n_max * length).ceil();
    if !(wanted.is_finite() && wanted < MAX_SAMPLES as f64) {
        return Err(Error::invalid(
            "length",
            length,
            format!(
                "with n_max = {} cycles/m needs {wanted} grid points, more than {MAX_SAMPLES}",
                profile.n_max
            ),
        ));
    }
    let n = (wanted as usize).next_power_of_two();
    let spacing = length / n as f64;
    let dn = 1.0 / length;
    let k_max = ((profile.n_max / dn + 0.5).floor() as usize).min(n.div_ceil(2) - 1);
    let mut rng = stream(seed, name);
    let (mut amp, mut phase) = (vec![0.0; k_max + 1], vec![0.0; k_max + 1]);
    for k in 1..=k_max {
        let centre = k as f64 * dn;
        let (a, b) = ((centre - 0.5 * dn).max(profile.n_min), (centre + 0.5 * dn).min(profile.n_max));
        if b > a {
            amp[k] = (2.0 * profile.psd_integral(a, b)).sqrt();
            phase[k] = 2.0 * PI * uniform(&mut rng);
        }
    }
    let omega = |k: usize| 2.0 * PI * k as f64 * dn;
    let slope_amp: Vec<f64> = amp.iter().enumerate().map(|(k, a)| a * omega(k)).collect();
    let curv_amp: Vec<f64> = amp.iter().enumerate().map(|(k, a)| a * omega(k) * omega(k)).collect();
    let shifted = |by: f64| phase.iter().map(|p| p + by).collect::<Vec<f64>>();
    let periodic = |mut v: Vec<f64>| {
        v.push(v[0]);
        v
    };
    let z = periodic(cosine_series(&amp, &phase, n)?);
    let dz = periodic(cosine_series(&slope_amp, &shifted(0.5 * PI), n)?);
    let ddz = periodic(cosine_series(&curv_amp, &shifted(PI), n)?);
    Ok(SpatialTrack { grid: BaseMotion::new(spacing, z, dz, ddz)?, length })
}

impl Iso8608Road {
    /// Generates the road `profile` for the experiment seed `seed` (see the module docs).
    ///
    /// # Errors
    /// [`Error::InvalidParameter`] for an invalid profile (see [`Iso8608Profile::validate`])
    /// or one needing more than [`MAX_SAMPLES`] grid points.
    pub fn new(profile: Iso8608Profile, seed: u64) -> Result<Self> {
        profile.validate()?;
        let left = Arc::new(synthesise(&profile, seed, "iso8608-left")?);
        let right = match profile.tracks {
            Tracks::Identical => Arc::clone(&left),
            Tracks::Independent => Arc::new(synthesise(&profile, seed, "iso8608-right")?),
        };
        Ok(Self { profile, seed, left, right })
    }

    /// The profile it was generated from.
    pub fn profile(&self) -> &Iso8608Profile {
        &self.profile
    }

    /// The experiment seed.
    pub fn seed(&self) -> u64 {
        self.seed
    }

    /// The track of `side` (the right one is the left one for [`Tracks::Identical`]).
    pub fn track(&self, side: Side) -> &SpatialTrack {
        match side {
            Side::Left => &self.left,
            Side::Right => &self.right,
        }
    }

    /// The elevation (m) of the track `side` at `distance` (m).
    pub fn elevation_at(&self, side: Side, distance: f64) -> f64 {
        self.track(side).elevation_at(distance)
    }

    /// The excitation of a wheel on the track `side` at `speed` (m/s) that reaches each point
    /// `delay` (s) after the distance origin passes under it: the wheel is at `V·(t − delay)`.
    /// A front wheel has `delay = 0`, a rear one [`rear_delay`]`(wheelbase, speed)`.
    ///
    /// # Errors
    /// [`Error::InvalidParameter`] when `speed` is not finite and > 0 or `delay` not finite
    /// and ≥ 0.
    pub fn wheel(&self, side: Side, speed: f64, delay: f64) -> Result<Iso8608Wheel> {
        crate::ensure_speed("speed", speed)?;
        ensure_non_negative("delay", delay, "s")?;
        let track = match side {
            Side::Left => Arc::clone(&self.left),
            Side::Right => Arc::clone(&self.right),
        };
        Ok(Iso8608Wheel { track, speed, delay })
    }
}

/// The time (s) by which a rear wheel follows the front one: `wheelbase / speed`.
///
/// # Errors
/// [`Error::InvalidParameter`] when `wheelbase` (m) or `speed` (m/s) is not finite and > 0.
pub fn rear_delay(wheelbase: f64, speed: f64) -> Result<f64> {
    ensure_positive("wheelbase", wheelbase, "m")?;
    crate::ensure_speed("speed", speed)?;
    Ok(wheelbase / speed)
}

/// One wheel driving an ISO 8608 track at a constant speed: a [`Road`] in time.
#[derive(Clone, Debug, PartialEq)]
pub struct Iso8608Wheel {
    track: Arc<SpatialTrack>,
    speed: f64,
    delay: f64,
}

impl Iso8608Wheel {
    /// The speed (m/s).
    pub fn speed(&self) -> f64 {
        self.speed
    }

    /// The delay (s) behind the distance origin.
    pub fn delay(&self) -> f64 {
        self.delay
    }

    /// The track it drives.
    pub fn track(&self) -> &SpatialTrack {
        &self.track
    }
}

impl Road for Iso8608Wheel {
    /// `x_r = z(s)`, `ẋ_r = V z'(s)`, `ẍ_r = V² z''(s)` at `s = V (t − delay)` (m, m/s, m/s²).
    #[inline]
    fn excitation(&self, t: f64) -> Excitation {
        let p = self.track.at(self.speed * (t - self.delay));
        Excitation {
            displacement: p.elevation,
            velocity: self.speed * p.slope,
            acceleration: self.speed * self.speed * p.curvature,
        }
    }

    fn name(&self) -> &str {
        "iso8608"
    }
}

#[cfg(test)]
#[path = "iso8608_tests.rs"]
mod tests;
