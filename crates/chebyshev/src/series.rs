//! The truncated Chebyshev series of eq 4.8 in one, two or three variables, and its fast
//! evaluation.

use mrdamp_core::{Error, Result};
use serde::{Deserialize, Serialize};

use crate::Range;
use crate::basis::{basis, clenshaw};

/// Largest number of terms per variable a series may hold.
pub const MAX_TERMS: usize = 256;

/// Names of the variables in order, used in error messages: displacement, velocity, voltage.
pub(crate) const AXIS_NAMES: [&str; 3] = ["displacement", "velocity", "voltage"];

/// `F̂(x, ẋ, v) = Σ_{k,l,z} C_klz·T_k(η)·T_l(ω)·T_z(ψ)` (eq 4.8) with `η, ω, ψ` the variables
/// normalised by eq 4.11, in 1, 2 or 3 variables.
///
/// `terms[d]` is the number of terms in variable `d` (the truncation order plus one: "20 × 20
/// terms" is `terms = [20, 20]`, `K = L = 19`). Coefficients are stored row-major, the first
/// variable's index slowest: `C_klz = coeffs[(k·L + l)·Z + z]`. The force unit is that of the
/// fitted data (N). Serialises to JSON as `{"ranges", "terms", "coefficients"}` and is
/// validated when read back.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "SeriesData", into = "SeriesData")]
pub struct ChebyshevSeries {
    ranges: Vec<Range>,
    terms: Vec<usize>,
    coeffs: Vec<f64>,
}

/// The serialised form of a [`ChebyshevSeries`].
#[derive(Clone, Debug, Serialize, Deserialize)]
struct SeriesData {
    ranges: Vec<Range>,
    terms: Vec<usize>,
    coefficients: Vec<f64>,
}

impl TryFrom<SeriesData> for ChebyshevSeries {
    type Error = Error;
    fn try_from(d: SeriesData) -> Result<Self> {
        Self::new(d.ranges, d.terms, d.coefficients)
    }
}

impl From<ChebyshevSeries> for SeriesData {
    fn from(s: ChebyshevSeries) -> Self {
        Self { ranges: s.ranges, terms: s.terms, coefficients: s.coeffs }
    }
}

pub(crate) fn validate_shape(ranges: &[Range], terms: &[usize]) -> Result<()> {
    if !(1..=3).contains(&ranges.len()) {
        return Err(Error::invalid("ranges.len", ranges.len(), "must be 1, 2 or 3 (variables)"));
    }
    if terms.len() != ranges.len() {
        return Err(Error::invalid(
            "terms.len",
            terms.len(),
            format!("must equal the number of variables, {}", ranges.len()),
        ));
    }
    for (d, (r, &t)) in ranges.iter().zip(terms).enumerate() {
        r.validate(AXIS_NAMES[d])?;
        if !(1..=MAX_TERMS).contains(&t) {
            return Err(Error::invalid(format!("terms[{d}]"), t, format!("must be within [1, {MAX_TERMS}]")));
        }
    }
    Ok(())
}

impl ChebyshevSeries {
    /// A validated series: 1 to 3 variables, each with a valid [`Range`] and 1 to
    /// [`MAX_TERMS`] terms, `coeffs.len()` equal to the product of `terms`, every coefficient
    /// finite.
    pub fn new(ranges: Vec<Range>, terms: Vec<usize>, coeffs: Vec<f64>) -> Result<Self> {
        validate_shape(&ranges, &terms)?;
        let n: usize = terms.iter().product();
        if coeffs.len() != n {
            return Err(Error::invalid("coefficients.len", coeffs.len(), format!("must be {n} = Π terms")));
        }
        if let Some(i) = coeffs.iter().position(|c| !c.is_finite()) {
            return Err(Error::invalid(format!("coefficients[{i}]"), coeffs[i], "must be finite"));
        }
        Ok(Self { ranges, terms, coeffs })
    }

    /// Number of variables (1, 2 or 3).
    pub fn dim(&self) -> usize {
        self.terms.len()
    }

    /// Terms per variable.
    pub fn terms(&self) -> &[usize] {
        &self.terms
    }

    /// Normalisation limits per variable (eq 4.11).
    pub fn ranges(&self) -> &[Range] {
        &self.ranges
    }

    /// The coefficients `C_klz`, row-major (see the type's documentation).
    pub fn coefficients(&self) -> &[f64] {
        &self.coeffs
    }

    /// The series keeping only the first `terms[d]` terms of each variable (a lower
    /// truncation order, e.g. 18 × 18 × 8 from a 20 × 20 × 10 fit).
    ///
    /// # Errors
    /// When `terms` has the wrong length or asks for more terms than the series has.
    pub fn truncated(&self, terms: &[usize]) -> Result<Self> {
        validate_shape(&self.ranges, terms)?;
        for (d, (&t, &have)) in terms.iter().zip(&self.terms).enumerate() {
            if t > have {
                return Err(Error::invalid(
                    format!("terms[{d}]"),
                    t,
                    format!("must be <= {have}, the fit's terms"),
                ));
            }
        }
        let mut coeffs = Vec::with_capacity(terms.iter().product());
        let strides = strides(&self.terms);
        let mut idx = vec![0usize; terms.len()];
        loop {
            let flat: usize = idx.iter().zip(&strides).map(|(i, s)| i * s).sum();
            coeffs.push(self.coeffs[flat]);
            // Odometer increment, last index fastest.
            let mut d = terms.len();
            loop {
                if d == 0 {
                    return Self::new(self.ranges.clone(), terms.to_vec(), coeffs);
                }
                d -= 1;
                idx[d] += 1;
                if idx[d] < terms[d] {
                    break;
                }
                idx[d] = 0;
            }
        }
    }

    /// A reusable evaluator (its scratch buffers are allocated once).
    pub fn evaluator(&self) -> Evaluator<'_> {
        Evaluator::new(self)
    }

    /// `F̂` at the physical point `p` (`p.len()` = [`ChebyshevSeries::dim`]; displacement m,
    /// velocity m/s, voltage V); `NaN` when `p` has the wrong length. Allocates scratch;
    /// use [`ChebyshevSeries::evaluator`] in loops.
    pub fn eval(&self, p: &[f64]) -> f64 {
        self.evaluator().eval(p)
    }

    /// `F̂` at `p` by nested Clenshaw sums (innermost variable first). Mathematically equal
    /// to [`ChebyshevSeries::eval`]; kept as an independent reference and for callers that
    /// want Clenshaw's summation. `NaN` when `p` has the wrong length.
    pub fn eval_clenshaw(&self, p: &[f64]) -> f64 {
        if p.len() != self.dim() {
            return f64::NAN;
        }
        let xi: Vec<f64> = p.iter().zip(&self.ranges).map(|(x, r)| r.normalise(*x)).collect();
        // Reduce the last variable with Clenshaw, then the next, …
        let mut level = self.coeffs.clone();
        for d in (0..self.dim()).rev() {
            let n = self.terms[d];
            level = level.chunks_exact(n).map(|c| clenshaw(c, xi[d])).collect();
        }
        level.first().copied().unwrap_or(f64::NAN)
    }
}

/// Row-major strides of a shape (last index fastest).
pub(crate) fn strides(shape: &[usize]) -> Vec<usize> {
    let mut s = vec![1usize; shape.len()];
    for d in (0..shape.len().saturating_sub(1)).rev() {
        s[d] = s[d + 1] * shape[d + 1];
    }
    s
}

/// Evaluates a [`ChebyshevSeries`] without allocating: the basis values `T_n` of each
/// variable by the recurrence of Appendix A, then the tensor contraction
/// `Σ_k T_k(η) [Σ_l T_l(ω) [Σ_z T_z(ψ) C_klz]]` done outermost variable first, as
/// vectorisable `plane += T_k·C_k` updates (≈ one multiply-add per coefficient).
#[derive(Clone, Debug)]
pub struct Evaluator<'a> {
    s: &'a ChebyshevSeries,
    t: [Vec<f64>; 3],
    plane: Vec<f64>,
    line: Vec<f64>,
}

impl<'a> Evaluator<'a> {
    fn new(s: &'a ChebyshevSeries) -> Self {
        let tn = |d: usize| vec![0.0; s.terms.get(d).copied().unwrap_or(0)];
        let plane = if s.dim() == 3 { s.terms[1] * s.terms[2] } else { 0 };
        let line = if s.dim() >= 2 { s.terms[s.dim() - 1] } else { 0 };
        Self { s, t: [tn(0), tn(1), tn(2)], plane: vec![0.0; plane], line: vec![0.0; line] }
    }

    /// `F̂` at the physical point `p`; `NaN` when `p.len()` differs from the series' dimension.
    #[inline]
    pub fn eval(&mut self, p: &[f64]) -> f64 {
        match *p {
            [x] if self.s.dim() == 1 => self.eval1(x),
            [x, v] if self.s.dim() == 2 => self.eval2(x, v),
            [x, v, u] if self.s.dim() == 3 => self.eval3(x, v, u),
            _ => f64::NAN,
        }
    }

    /// One variable: `Σ_k C_k T_k(η)` by Clenshaw. `NaN` for a series of another dimension.
    #[inline]
    pub fn eval1(&mut self, x: f64) -> f64 {
        if self.s.dim() != 1 {
            return f64::NAN;
        }
        clenshaw(&self.s.coeffs, self.s.ranges[0].normalise(x))
    }

    /// Two variables (displacement m, velocity m/s). `NaN` for a series of another dimension.
    #[inline]
    pub fn eval2(&mut self, x: f64, v: f64) -> f64 {
        if self.s.dim() != 2 {
            return f64::NAN;
        }
        let [t0, t1, _] = &mut self.t;
        basis(self.s.ranges[0].normalise(x), t0);
        basis(self.s.ranges[1].normalise(v), t1);
        contract(&self.s.coeffs, t0, &mut self.line);
        dot(&self.line, t1)
    }

    /// Three variables (displacement m, velocity m/s, voltage V). `NaN` for a series of
    /// another dimension.
    #[inline]
    pub fn eval3(&mut self, x: f64, v: f64, u: f64) -> f64 {
        if self.s.dim() != 3 {
            return f64::NAN;
        }
        let [t0, t1, t2] = &mut self.t;
        basis(self.s.ranges[0].normalise(x), t0);
        basis(self.s.ranges[1].normalise(v), t1);
        basis(self.s.ranges[2].normalise(u), t2);
        contract(&self.s.coeffs, t0, &mut self.plane);
        contract(&self.plane, t1, &mut self.line);
        dot(&self.line, t2)
    }
}

/// Width of the register blocks of [`contract`].
const BLOCK: usize = 8;

/// `out = Σ_k t[k]·c[k·n .. (k+1)·n]` with `n = out.len()` (`c.len() = t.len()·n`).
///
/// Done in register blocks of [`BLOCK`] outputs: each block accumulates over every `k` in
/// registers before it is stored, so each coefficient costs one load and one multiply-add.
#[inline(always)]
fn contract(c: &[f64], t: &[f64], out: &mut [f64]) {
    let n = out.len();
    let full = n / BLOCK * BLOCK;
    for j in (0..full).step_by(BLOCK) {
        let mut acc = [0.0f64; BLOCK];
        for (row, &tk) in c.chunks_exact(n).zip(t) {
            if let Ok(r) = <&[f64; BLOCK]>::try_from(&row[j..j + BLOCK]) {
                for e in 0..BLOCK {
                    acc[e] += tk * r[e];
                }
            }
        }
        out[j..j + BLOCK].copy_from_slice(&acc);
    }
    if full < n {
        contract_rows(c, t, out, full);
    }
}

/// `out[j] = Σ_k t[k]·c[k·n + j]` for `j ≥ from`, row by row.
#[inline(always)]
fn contract_rows(c: &[f64], t: &[f64], out: &mut [f64], from: usize) {
    let n = out.len();
    let out = &mut out[from..];
    let mut rows = c.chunks_exact(n).map(|r| &r[from..]).zip(t);
    if let Some((row, &tk)) = rows.next() {
        for (o, r) in out.iter_mut().zip(row) {
            *o = tk * r;
        }
    }
    for (row, &tk) in rows {
        for (o, r) in out.iter_mut().zip(row) {
            *o += tk * r;
        }
    }
}

#[inline(always)]
fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    fn unit(n: usize) -> Vec<Range> {
        vec![Range { min: -1.0, max: 1.0 }; n]
    }

    #[test]
    fn single_coefficients_give_products_of_polynomials() {
        // C_{2,1,3} = 1: F̂ = T2(η)·T1(ω)·T3(ψ) = (2η² − 1)·ω·(4ψ³ − 3ψ).
        let mut c = vec![0.0; 4 * 3 * 5];
        c[(2 * 3 + 1) * 5 + 3] = 1.0;
        let s = ChebyshevSeries::new(unit(3), vec![4, 3, 5], c).unwrap();
        let (e, w, p) = (0.3, -0.8, 1.2);
        let want = (2.0 * e * e - 1.0) * w * (4.0 * p * p * p - 3.0 * p);
        assert!((s.eval(&[e, w, p]) - want).abs() < 1e-14);
        assert!((s.eval_clenshaw(&[e, w, p]) - want).abs() < 1e-14);
        assert!(s.eval(&[0.1, 0.2]).is_nan());
    }

    #[test]
    fn ranges_normalise_the_inputs() {
        // 1-D, x in [0, 4]: C = [0, 1] is T1(η) = η = (2x − 4)/4.
        let s = ChebyshevSeries::new(vec![Range { min: 0.0, max: 4.0 }], vec![2], vec![0.0, 1.0]).unwrap();
        assert!((s.eval(&[3.0]) - 0.5).abs() < 1e-15);
        // Extrapolation is the polynomial itself: x = 6 gives η = 2.
        assert!((s.eval(&[6.0]) - 2.0).abs() < 1e-15);
    }

    #[test]
    fn truncation_keeps_low_orders() {
        let c: Vec<f64> = (0..60).map(|i| i as f64).collect();
        let s = ChebyshevSeries::new(unit(3), vec![3, 4, 5], c).unwrap();
        let t = s.truncated(&[2, 2, 3]).unwrap();
        assert_eq!(t.terms(), &[2, 2, 3]);
        // (k, l, z) = (1, 1, 2) was at (1·4 + 1)·5 + 2 = 27.
        assert_eq!(t.coefficients()[(2 + 1) * 3 + 2], 27.0);
        assert!(s.truncated(&[4, 1, 1]).is_err());
    }

    #[test]
    fn validation_and_json_round_trip() {
        assert!(ChebyshevSeries::new(unit(2), vec![2, 2], vec![0.0; 3]).is_err());
        assert!(ChebyshevSeries::new(unit(4), vec![1; 4], vec![0.0]).is_err());
        assert!(ChebyshevSeries::new(unit(1), vec![1], vec![f64::NAN]).is_err());
        let s = ChebyshevSeries::new(unit(2), vec![2, 3], vec![1.0, 2.0, 3.0, 4.0, 5.0, 6.0]).unwrap();
        let j = serde_json::to_string(&s).unwrap();
        assert!(j.contains("\"coefficients\""));
        assert_eq!(serde_json::from_str::<ChebyshevSeries>(&j).unwrap(), s);
        let bad = j.replace("[2,3]", "[2,2]");
        assert!(serde_json::from_str::<ChebyshevSeries>(&bad).is_err());
    }
}
