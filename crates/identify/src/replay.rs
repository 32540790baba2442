//! Replaying a damper model over a record: the "simulate" half of the output-error fit,
//! by the one prescribed-motion driver [`mrdamp_sim::prescribed`].
//!
//! Between samples `k` and `k+1` the displacement is the cubic Hermite interpolant of
//! `(x_k, ẋ_k)` and `(x_{k+1}, ẋ_{k+1})` (so `x(t)` and `ẋ(t)` are consistent and exact for
//! cubics), the command voltage is held at `v_k` (zero-order hold, as the rig and a DAQ
//! apply it), and the model's states are integrated by classical RK4 with `substeps` equal
//! steps ([`mrdamp_sim::integrate::rk4`]). The force of sample `k` is the model's output at `t_k` with the sample's own
//! `x_k`, `ẋ_k`, `v_k`. A record with [`mrdamp_records::Motion::Linear`] ramps linearly instead, at
//! `(x_{k+1} − x_k)/dt` (the virtual rig's head without actuator lag).

use mrdamp_core::{Damper, Error};
use mrdamp_records::DamperRecord;
use mrdamp_sim::{integrate, prescribed};

/// Largest state magnitude (SI) accepted before a replay counts as diverged.
pub const DIVERGENCE_LIMIT: f64 = 1e6;

/// The number of RK4 sub-steps per sample that keeps `h·λ ≤ h_lambda` for the damper's rate
/// bound at 1.2 × the record's largest speed, within `[min, max]`
/// ([`integrate::substeps`], with `h_lambda` as the accuracy target).
pub fn substeps_for<D: Damper>(d: &D, rec: &DamperRecord, h_lambda: f64, min: usize, max: usize) -> usize {
    let (_, vs, _, _) = rec.scales();
    integrate::substeps(rec.dt, d.max_rate(integrate::replay_speed(vs)), h_lambda, min, max)
}

/// The model's force at every sample of `rec`, from the state `s0` at the first sample;
/// returns the forces and the state at the last sample ([`prescribed::drive_record`]).
///
/// # Errors
/// [`Error::Diverged`] when the force or a state becomes non-finite or a state exceeds
/// [`DIVERGENCE_LIMIT`]; [`Error::InvalidParameter`] when `substeps` is 0.
pub fn replay_from<D: Damper>(
    d: &D,
    rec: &DamperRecord,
    substeps: usize,
    s0: D::State,
) -> Result<(Vec<f64>, D::State), Error> {
    let out = prescribed::drive_record(d, rec, substeps, DIVERGENCE_LIMIT, s0)?;
    Ok((out.force, out.state))
}

/// [`replay_from`] starting at rest: the damper's [`Damper::rest_state`] at the first
/// sample's displacement and voltage.
///
/// # Errors
/// As [`replay_from`].
pub fn replay<D: Damper>(d: &D, rec: &DamperRecord, substeps: usize) -> Result<Vec<f64>, Error> {
    let s0 = d.rest_state(rec.x[0], rec.voltage[0]);
    replay_from(d, rec, substeps, s0).map(|(f, _)| f)
}

#[cfg(test)]
mod tests {
    use super::*;
    use mrdamp_bouc_wen::{LinearViscous, ModifiedBoucWen};

    #[test]
    fn viscous_force_is_c_times_velocity_and_halving_converges() {
        let dt = 1e-3;
        let n = 2000;
        let x: Vec<f64> =
            (0..n).map(|k| 0.01 * (2.0 * std::f64::consts::PI * 2.0 * k as f64 * dt).sin()).collect();
        let rec = DamperRecord::new(dt, 0.0, x, None, vec![1.0; n], vec![0.0; n]).unwrap();
        let f = replay(&LinearViscous { c: 980.0 }, &rec, 1).unwrap();
        assert!(f.iter().zip(&rec.xdot).all(|(f, v)| (f - 980.0 * v).abs() < 1e-9));
        // Step halving on the stiff modified model: the difference between 8 and 16 sub-steps
        // is far below the difference between 4 and 8 (RK4, fourth order: ratio ≈ 16), and
        // under 0.01 N, ≈ 10⁻⁵ of this record's peak force (≈ 600 N at up to 0.25 m/s, 1 V).
        let d = ModifiedBoucWen::table_4_1();
        let [a, b, c] = [4, 8, 16].map(|s| replay(&d, &rec, s).unwrap());
        let diff = |p: &[f64], q: &[f64]| p.iter().zip(q).fold(0.0f64, |m, (p, q)| m.max((p - q).abs()));
        let (d1, d2) = (diff(&a, &b), diff(&b, &c));
        assert!(d2 < d1 / 4.0 && d2 < 1e-2, "{d1} {d2}");
    }
}
