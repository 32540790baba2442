//! Property tests: polynomials within the truncation orders are reproduced to rounding, and
//! fits of smooth functions converge as the number of terms grows.
#![allow(clippy::unwrap_used)]

use mrdamp_chebyshev::{Grid, Range, fit_least_squares};
use proptest::prelude::*;

/// A polynomial in monomials of the normalised variables, `Σ a_ijk η^i ω^j ψ^k`, with
/// `i < deg[0]`, `j < deg[1]`, `k < deg[2]` (coefficients row-major).
fn monomial(a: &[f64], deg: &[usize], xi: &[f64]) -> f64 {
    let mut total = 0.0;
    let mut idx = vec![0usize; deg.len()];
    for c in a {
        let mut term = *c;
        for (d, &i) in idx.iter().enumerate() {
            term *= xi[d].powi(i as i32);
        }
        total += term;
        for d in (0..deg.len()).rev() {
            idx[d] += 1;
            if idx[d] < deg[d] {
                break;
            }
            idx[d] = 0;
        }
    }
    total
}

fn ranges(dim: usize) -> Vec<Range> {
    [Range { min: -0.01, max: 0.01 }, Range { min: -0.15, max: 0.1 }, Range { min: 0.5, max: 5.0 }][..dim]
        .to_vec()
}

/// Sample `f` (physical coordinates) on every node of `grid`, row-major.
fn sample(grid: &Grid, f: &dyn Fn(&[f64]) -> f64) -> Vec<f64> {
    let nodes: Vec<Vec<f64>> = (0..grid.points.len()).map(|d| grid.physical_nodes(d)).collect();
    let mut out = Vec::with_capacity(grid.len());
    let mut idx = vec![0usize; nodes.len()];
    for _ in 0..grid.len() {
        let p: Vec<f64> = idx.iter().enumerate().map(|(d, &i)| nodes[d][i]).collect();
        out.push(f(&p));
        for d in (0..nodes.len()).rev() {
            idx[d] += 1;
            if idx[d] < nodes[d].len() {
                break;
            }
            idx[d] = 0;
        }
    }
    out
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]

    /// A polynomial of degree `< terms[d]` in each variable, sampled on a grid with
    /// `Q_d ≥ terms[d]` nodes, is reproduced by the `terms` fit everywhere, including mild
    /// extrapolation to |ξ| ≤ 1.1. Tolerance: 1e-11 of the coefficient scale; the transform
    /// and the evaluation each add O(Π terms · ε) ≈ 1e-13.
    #[test]
    fn polynomials_within_the_orders_are_reproduced(
        dim in 1usize..=3,
        terms in proptest::collection::vec(1usize..=7, 3),
        extra in proptest::collection::vec(0usize..=3, 3),
        coeff in proptest::collection::vec(-1.0f64..1.0, 343),
        probe in proptest::collection::vec(-1.1f64..1.1, 30),
    ) {
        let terms = &terms[..dim];
        let points: Vec<usize> = terms.iter().zip(&extra).map(|(t, e)| t + e).collect();
        let n: usize = terms.iter().product();
        let a = &coeff[..n];
        let r = ranges(dim);
        let poly = |p: &[f64]| {
            let xi: Vec<f64> = p.iter().zip(&r).map(|(x, r)| r.normalise(*x)).collect();
            monomial(a, terms, &xi)
        };
        let grid = Grid::new(r.clone(), points).unwrap();
        let s = grid.fit(&sample(&grid, &poly), terms).unwrap();
        let scale: f64 = a.iter().map(|c| c.abs()).sum::<f64>().max(1e-3) * 1.1f64.powi(21);
        for q in probe.chunks_exact(dim).take(10) {
            let p: Vec<f64> = q.iter().zip(&r).map(|(xi, r)| r.denormalise(*xi)).collect();
            let (got, want) = (s.eval(&p), poly(&p));
            prop_assert!((got - want).abs() <= 1e-11 * scale, "{got} vs {want}");
            prop_assert!((s.eval_clenshaw(&p) - want).abs() <= 1e-11 * scale);
        }
    }

    /// The fit of a smooth (entire) function converges as the terms grow: on 200 probe points
    /// the largest error falls from 4 to 8 to 16 terms per variable, and at 16 terms is below
    /// 1e-7 of the function's scale (the Chebyshev coefficients of e^{aη}cos(bω) decay like
    /// (max(a, b)/2)^n/n!, so the 16-term error is ≈ 1e-13 at a, b ≤ 2).
    #[test]
    fn smooth_fits_converge(a in 0.5f64..2.0, b in 0.5f64..2.0, c in -1.0f64..1.0) {
        let r = ranges(2);
        let f = |p: &[f64]| {
            let (e, w) = (r[0].normalise(p[0]), r[1].normalise(p[1]));
            (a * e).exp() * (b * w + c).cos()
        };
        let mut errs = Vec::new();
        for n in [4usize, 8, 16] {
            let grid = Grid::new(r.clone(), vec![n, n]).unwrap();
            let s = grid.fit(&sample(&grid, &f), &[n, n]).unwrap();
            let mut worst = 0.0f64;
            for i in 0..200 {
                let (ue, uw) = ((i as f64 * 0.618_034).fract() * 2.0 - 1.0, (i as f64 * 0.414_214).fract() * 2.0 - 1.0);
                let p = [r[0].denormalise(ue), r[1].denormalise(uw)];
                worst = worst.max((s.eval(&p) - f(&p)).abs());
            }
            errs.push(worst);
        }
        prop_assert!(errs[1] < errs[0] && errs[2] < errs[1], "{errs:?}");
        prop_assert!(errs[2] < 1e-7 * a.exp(), "{errs:?}");
    }

    /// The least-squares fit of scattered samples of the same smooth function converges too.
    #[test]
    fn least_squares_fits_converge(a in 0.5f64..2.0, b in 0.5f64..2.0) {
        let r = ranges(2);
        let f = |p: &[f64]| (a * r[0].normalise(p[0])).exp() * (b * r[1].normalise(p[1])).sin();
        let mut pts = Vec::new();
        let mut vals = Vec::new();
        for i in 0..600 {
            let p = [r[0].denormalise((i as f64 * 0.754_877).fract() * 2.0 - 1.0),
                     r[1].denormalise((i as f64 * 0.569_840).fract() * 2.0 - 1.0)];
            vals.push(f(&p));
            pts.extend_from_slice(&p);
        }
        let mut errs = Vec::new();
        for n in [3usize, 6, 12] {
            let s = fit_least_squares(r.clone(), vec![n, n], &pts, &vals).unwrap();
            let worst = pts.chunks_exact(2).zip(&vals).map(|(p, v)| (s.eval(p) - v).abs()).fold(0.0, f64::max);
            errs.push(worst);
        }
        prop_assert!(errs[1] < errs[0] && errs[2] < errs[1], "{errs:?}");
        prop_assert!(errs[2] < 1e-6 * a.exp(), "{errs:?}");
    }
}
