//! The linear passive car's eigenfrequencies: the finite-difference Jacobian of the plants'
//! derivative against the eigenproblem `M⁻¹K` assembled independently from the parameters.
#![allow(clippy::unwrap_used, clippy::expect_used)]

use faer::{Mat, Side};
use mrdamp_core::{Excitation, VehicleDynamics};
use mrdamp_plants::{FullCar, HalfCar, SeatMount, VehicleParams};

/// The undamped natural frequencies (Hz), ascending, from the eigenvalues `±iω` of the
/// Jacobian `∂ẏ/∂y` of the plant's derivative (damper forces 0) by central differences.
fn jacobian_frequencies<P, const N: usize, const D: usize>(plant: &P) -> Vec<f64>
where
    P: VehicleDynamics<N, State = ([f64; D], [f64; D])>,
{
    let road = [Excitation::default(); N];
    let flat = |s: &([f64; D], [f64; D])| s.0.iter().chain(&s.1).copied().collect::<Vec<f64>>();
    let n = 2 * D;
    let mut jac = Mat::<f64>::zeros(n, n);
    for j in 0..n {
        let h = 1e-6;
        let mut plus = ([0.0; D], [0.0; D]);
        let mut minus = plus;
        if j < D {
            plus.0[j] = h;
            minus.0[j] = -h;
        } else {
            plus.1[j - D] = h;
            minus.1[j - D] = -h;
        }
        let fp = flat(&plant.derivative(&plus, &road, &[0.0; N]));
        let fm = flat(&plant.derivative(&minus, &road, &[0.0; N]));
        for i in 0..n {
            jac[(i, j)] = (fp[i] - fm[i]) / (2.0 * h);
        }
    }
    let mut f: Vec<f64> = jac
        .eigenvalues()
        .unwrap()
        .iter()
        .filter(|z| z.im > 0.0)
        .map(|z| {
            assert!(z.re.abs() < 1e-6 * z.im, "undamped modes are purely imaginary: {z:?}");
            z.im / (2.0 * std::f64::consts::PI)
        })
        .collect();
    f.sort_by(f64::total_cmp);
    f
}

/// Natural frequencies (Hz) from `M^{-1/2} K M^{-1/2}` with `M` diagonal and `K` assembled
/// element by element: each suspension spring `k` between body point `g·q` and wheel adds
/// `k (g − e_w)(g − e_w)ᵀ`, each tyre `k_t e_w e_wᵀ`, the seat spring `k (e_s − g_s)(…)ᵀ`.
fn analytic_frequencies(mass: &[f64], springs: &[(f64, Vec<f64>)]) -> Vec<f64> {
    let n = mass.len();
    let mut k = Mat::<f64>::zeros(n, n);
    for (stiffness, g) in springs {
        for r in 0..n {
            for c in 0..n {
                k[(r, c)] += stiffness * g[r] * g[c];
            }
        }
    }
    let scaled = Mat::<f64>::from_fn(n, n, |r, c| k[(r, c)] / (mass[r] * mass[c]).sqrt());
    let mut f: Vec<f64> = scaled
        .self_adjoint_eigenvalues(Side::Lower)
        .unwrap()
        .iter()
        .map(|l| l.sqrt() / (2.0 * std::f64::consts::PI))
        .collect();
    f.sort_by(f64::total_cmp);
    f
}

fn unit(n: usize, entries: &[(usize, f64)]) -> Vec<f64> {
    let mut v = vec![0.0; n];
    for &(i, x) in entries {
        v[i] += x;
    }
    v
}

fn undamped_seat(p: &VehicleParams) -> VehicleParams {
    VehicleParams { seat: p.seat.map(|s| SeatMount { c: 0.0, ..s }), ..p.clone() }
}

fn assert_close(got: &[f64], expected: &[f64]) {
    assert_eq!(got.len(), expected.len());
    for (g, e) in got.iter().zip(expected) {
        assert!((g - e).abs() < 1e-6 * e, "{got:?} vs {expected:?}");
    }
}

#[test]
fn full_car_modes_match_the_assembled_eigenproblem() {
    let p = undamped_seat(&VehicleParams::SEDAN);
    let car = FullCar::new(&p).unwrap();
    let got = jacobian_frequencies::<_, 4, 8>(&car);
    let s = p.seat.unwrap();
    let (f, r) = (p.front, p.rear);
    // DOFs: z, θ, φ, wheels fl fr rl rr, seat.
    let corners = [(p.a, 0.5 * f.track, f.k_s, f.k_t), (p.a, -0.5 * f.track, f.k_s, f.k_t)]
        .into_iter()
        .chain([(-p.b, 0.5 * r.track, r.k_s, r.k_t), (-p.b, -0.5 * r.track, r.k_s, r.k_t)]);
    let mut springs = Vec::new();
    for (i, (x, y, k_s, k_t)) in corners.enumerate() {
        springs.push((k_s, unit(8, &[(0, 1.0), (1, x), (2, y), (3 + i, -1.0)])));
        springs.push((k_t, unit(8, &[(3 + i, 1.0)])));
    }
    springs.push((s.k, unit(8, &[(7, 1.0), (0, -1.0), (1, -s.x), (2, -s.y)])));
    let mass = [p.m_s, p.i_pitch, p.i_roll, f.m_w, f.m_w, r.m_w, r.m_w, s.m];
    let expected = analytic_frequencies(&mass, &springs);
    assert_close(&got, &expected);
    // Seat, body (heave, pitch, roll) near 1–1.5 Hz, four wheel-hop modes near 10 Hz.
    println!("full car natural frequencies (Hz): {got:.3?}");
    assert!(got[..4].iter().all(|f| (0.9..2.0).contains(f)), "{got:?}");
    assert!(got[4..].iter().all(|f| (9.0..13.0).contains(f)), "{got:?}");
}

#[test]
fn half_car_modes_match_the_assembled_eigenproblem() {
    let p = undamped_seat(&VehicleParams::SEDAN).half_car();
    let car = HalfCar::new(&p).unwrap();
    let got = jacobian_frequencies::<_, 2, 5>(&car);
    let s = p.seat.unwrap();
    let springs = vec![
        (p.front.k_s, unit(5, &[(0, 1.0), (1, p.a), (2, -1.0)])),
        (p.rear.k_s, unit(5, &[(0, 1.0), (1, -p.b), (3, -1.0)])),
        (p.front.k_t, unit(5, &[(2, 1.0)])),
        (p.rear.k_t, unit(5, &[(3, 1.0)])),
        (s.k, unit(5, &[(4, 1.0), (0, -1.0), (1, -s.x)])),
    ];
    let expected = analytic_frequencies(&[p.m, p.i_pitch, p.front.m_w, p.rear.m_w, s.m], &springs);
    assert_close(&got, &expected);
    println!("half car natural frequencies (Hz): {got:.3?}");
    assert!(
        got[..3].iter().all(|f| (0.9..2.0).contains(f)) && got[3..].iter().all(|f| (9.0..13.0).contains(f))
    );
}

#[test]
fn the_equilibrium_balances_a_preload_at_every_corner() {
    let car = FullCar::new(&VehicleParams::SEDAN).unwrap();
    let road = [Excitation { displacement: 0.01, ..Default::default() }; 4];
    // A damper with a gas-spring preload, different front and rear.
    let force = |i: usize, x: f64| if i < 2 { 840.0 * x - 20.6 } else { 500.0 * x - 30.0 };
    let s = car.equilibrium(&road, &force).unwrap();
    let kin = car.damper_kinematics(&s, &road);
    let forces: [f64; 4] = std::array::from_fn(|i| force(i, kin[i].x));
    let d = car.derivative(&s, &road, &forces);
    assert!(d.0.iter().chain(&d.1).all(|v| v.abs() < 1e-8), "{d:?}");
    assert!(kin[0].x > 0.0 && (kin[0].x - kin[1].x).abs() < 1e-12);
}
