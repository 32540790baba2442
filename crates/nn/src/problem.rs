//! The least-squares problems LM solves: series-parallel (teacher-forced) and parallel
//! (closed-loop) prediction over segments of a record, with the Jacobian by back-propagation
//! and, in parallel mode, real-time recurrent derivatives through the output taps.

use faer::reborrow::ReborrowMut;
use faer::{MatMut, MatRef};
use mrdamp_optim::dense::syrk_lower;

use crate::mlp::{Mlp, MlpScratch};

/// Splits `segs` at a segment boundary into two parts with about equal residual counts.
fn halves(segs: &[Segment]) -> (&[Segment], &[Segment]) {
    let total: usize = segs.iter().map(|s| s.len).sum();
    let mut acc = 0;
    let mut cut = segs.len();
    for (i, s) in segs.iter().enumerate() {
        acc += s.len;
        if 2 * acc >= total {
            cut = i + 1;
            break;
        }
    }
    segs.split_at(cut.clamp(1, segs.len().saturating_sub(1).max(1)))
}

/// Jacobian rows per block accumulated into `JᵀJ` at once (512 × 595 × 8 B ≈ 2.4 MB).
pub(crate) const BLOCK_ROWS: usize = 512;

/// A run of consecutive predictions: from the true state at sample `start`, predict
/// `y[start+1] … y[start+len]`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct Segment {
    pub start: usize,
    pub len: usize,
}

/// Normalised training signals.
#[derive(Clone, Debug)]
pub(crate) struct NormData {
    pub e0: Vec<f64>,
    pub x: Vec<f64>,
    /// Targets.
    pub y: Vec<f64>,
    /// Fed-back "true" output of series-parallel mode (`y` plus optional injected noise).
    pub y_fb: Vec<f64>,
    /// Which targets enter the error: the residual predicting `y[k]` counts only when
    /// `scored[k]` (e.g. not a saturated sample). `None` scores every sample. The network
    /// still runs through unscored samples (closed loop included); only their residuals, and
    /// so their Jacobian rows, are left out of the SSE, `JᵀJ` and `Jᵀe`.
    pub scored: Option<Vec<bool>>,
}

impl NormData {
    /// Whether the target `y[k]` is scored.
    pub fn is_scored(&self, k: usize) -> bool {
        self.scored.as_ref().is_none_or(|s| s[k])
    }
}

/// Teacher-forced (series-parallel) or closed-loop (parallel).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Mode {
    SeriesParallel,
    Parallel,
}

pub(crate) struct Problem<'a> {
    pub n_exo: usize,
    pub n_out: usize,
    pub data: &'a NormData,
    pub train: Vec<Segment>,
    pub val: Vec<Segment>,
    pub mode: Mode,
    /// Threads (1 or 2). Results depend only on whether it is 1 or more, not on scheduling.
    pub threads: usize,
}

struct Work {
    scratch: MlpScratch,
    p: Vec<f64>,
    gw: Vec<f64>,
    gp: Vec<f64>,
    /// Ring of the total derivatives `dŷ/dw` of the output taps (parallel mode).
    ring: Vec<f64>,
    head: usize,
    /// `true` for taps holding predictions (whose derivatives are non-zero).
    live: Vec<bool>,
}

impl Problem<'_> {
    /// Scored residuals of the training segments.
    pub fn n_train(&self) -> usize {
        self.scored_in(&self.train)
    }

    /// Scored residuals of the validation segments.
    pub fn n_val(&self) -> usize {
        self.scored_in(&self.val)
    }

    fn scored_in(&self, segs: &[Segment]) -> usize {
        match &self.data.scored {
            None => segs.iter().map(|s| s.len).sum(),
            Some(m) => {
                segs.iter().map(|s| m[s.start + 1..=s.start + s.len].iter().filter(|&&k| k).count()).sum()
            }
        }
    }

    fn work(&self, mlp: &Mlp) -> Work {
        let nw = mlp.len();
        Work {
            scratch: mlp.scratch(),
            p: vec![0.0; mlp.inputs()],
            gw: vec![0.0; nw],
            gp: vec![0.0; mlp.inputs()],
            ring: vec![0.0; self.n_out * nw],
            head: 0,
            live: vec![false; self.n_out],
        }
    }

    /// The regressor at sample `k` from the data (zeros before the record starts).
    fn init_regressor(&self, k: usize, p: &mut [f64]) {
        let d = self.data;
        let (ne, no) = (self.n_exo, self.n_out);
        for i in 0..ne {
            let (a, b) = if k >= i { (d.e0[k - i], d.x[k - i]) } else { (0.0, 0.0) };
            p[i] = a;
            p[ne + i] = b;
        }
        for i in 0..no {
            p[2 * ne + i] = if k >= i { d.y_fb[k - i] } else { 0.0 };
        }
    }

    /// Sum of squared residuals over `segs` for the weights of `mlp`. With 2 threads the
    /// segments are split in two fixed halves and the partial sums added in a fixed order,
    /// so the result does not depend on scheduling.
    pub fn sse(&self, mlp: &Mlp, segs: &[Segment]) -> f64 {
        if self.threads >= 2 && segs.len() >= 2 {
            let (a, b) = halves(segs);
            let (sa, sb) = rayon::join(|| self.sse_seq(mlp, a), || self.sse_seq(mlp, b));
            return sa + sb;
        }
        self.sse_seq(mlp, segs)
    }

    fn sse_seq(&self, mlp: &Mlp, segs: &[Segment]) -> f64 {
        let mut w = self.work(mlp);
        let mut sse = 0.0;
        self.for_each_residual(mlp, segs, &mut w, false, |e, _| sse += e * e);
        sse
    }

    /// Accumulates the lower triangle of `JᵀJ` and `Jᵀe` over the training segments, with
    /// `J = ∂ŷ/∂w` and `e = y − ŷ`; returns the training SSE. `jtj` must be `nw × nw`.
    ///
    /// With 2 threads each thread takes one fixed half of the segments and accumulates its
    /// own `JᵀJ`, `Jᵀe`; the halves are then added in a fixed order (bit-reproducible).
    pub fn normal_equations(&self, mlp: &Mlp, mut jtj: MatMut<'_, f64>, jte: &mut [f64]) -> f64 {
        let segs = &self.train[..];
        if self.threads < 2 || segs.len() < 2 {
            return self.accumulate(mlp, segs, jtj, jte);
        }
        let nw = mlp.len();
        let (a, b) = halves(segs);
        let mut jtj_b = faer::Mat::<f64>::zeros(nw, nw);
        let mut jte_b = vec![0.0; nw];
        let (sa, sb) = rayon::join(
            || self.accumulate(mlp, a, jtj.rb_mut(), jte),
            || self.accumulate(mlp, b, jtj_b.as_mut(), &mut jte_b),
        );
        for j in 0..nw {
            for i in j..nw {
                jtj[(i, j)] += jtj_b[(i, j)];
            }
        }
        jte.iter_mut().zip(&jte_b).for_each(|(x, y)| *x += y);
        sa + sb
    }

    fn accumulate(&self, mlp: &Mlp, segs: &[Segment], mut jtj: MatMut<'_, f64>, jte: &mut [f64]) -> f64 {
        let nw = mlp.len();
        let mut w = self.work(mlp);
        let mut block = vec![0.0; nw * BLOCK_ROWS];
        let mut rows = 0usize;
        let mut sse = 0.0;
        jtj.fill(0.0);
        jte.iter_mut().for_each(|v| *v = 0.0);
        let flush = |block: &[f64], rows: usize, jtj: &mut MatMut<'_, f64>| {
            if rows > 0 {
                let jt = MatRef::from_column_major_slice(&block[..nw * rows], nw, rows);
                syrk_lower(jtj.rb_mut(), jt);
            }
        };
        self.for_each_residual(mlp, segs, &mut w, true, |e, row| {
            sse += e * e;
            for (j, r) in jte.iter_mut().zip(row) {
                *j += e * r;
            }
            block[rows * nw..(rows + 1) * nw].copy_from_slice(row);
            rows += 1;
            if rows == BLOCK_ROWS {
                flush(&block, rows, &mut jtj);
                rows = 0;
            }
        });
        flush(&block, rows, &mut jtj);
        sse
    }

    /// Runs every segment, calling `f(e, row)` for each scored residual `e = y − ŷ` with its
    /// Jacobian row `dŷ/dw` (empty unless `jac`).
    fn for_each_residual(
        &self,
        mlp: &Mlp,
        segs: &[Segment],
        w: &mut Work,
        jac: bool,
        mut f: impl FnMut(f64, &[f64]),
    ) {
        let d = self.data;
        let nw = mlp.len();
        let (ne, no) = (self.n_exo, self.n_out);
        let parallel = self.mode == Mode::Parallel;
        let mut row = vec![0.0; if jac { nw } else { 0 }];
        for seg in segs {
            self.init_regressor(seg.start, &mut w.p);
            w.live.iter_mut().for_each(|l| *l = false);
            for j in 0..seg.len {
                let k = seg.start + j;
                let yhat = mlp.forward(&w.p, &mut w.scratch);
                let e = d.y[k + 1] - yhat;
                let scored = d.is_scored(k + 1);
                // A closed-loop prediction's derivative feeds the later rows through the
                // taps, so it is needed even when its own residual is not scored.
                if jac && (scored || parallel) {
                    mlp.backward(&mut w.scratch, &mut w.gw, &mut w.gp);
                    row.copy_from_slice(&w.gw);
                    if parallel {
                        for i in 0..no {
                            if !w.live[i] {
                                continue;
                            }
                            let g = w.gp[2 * ne + i];
                            let slot = (w.head + i) % no;
                            let dr = &w.ring[slot * nw..(slot + 1) * nw];
                            for (r, v) in row.iter_mut().zip(dr) {
                                *r += g * v;
                            }
                        }
                        // Push this prediction's total derivative as the newest tap.
                        w.head = (w.head + no - 1) % no;
                        w.ring[w.head * nw..(w.head + 1) * nw].copy_from_slice(&row);
                    }
                }
                if scored {
                    f(e, &row);
                }
                // Advance the delay lines to sample k + 1.
                if j + 1 < seg.len {
                    let k1 = k + 1;
                    crate::narx::shift_in(&mut w.p[..ne], d.e0[k1]);
                    crate::narx::shift_in(&mut w.p[ne..2 * ne], d.x[k1]);
                    let fed = if parallel { yhat } else { d.y_fb[k1] };
                    crate::narx::shift_in(&mut w.p[2 * ne..], fed);
                    if parallel {
                        w.live.copy_within(..no - 1, 1);
                        w.live[0] = true;
                    }
                }
            }
        }
    }
}

/// Tiles `[0, n_pred)` (predictions of samples 1..=n_pred) into training and validation
/// segments: blocks of `block` samples, a fraction `val_fraction` of them (evenly spread)
/// held out; each maximal run of same-kind blocks is cut into segments of at most `seg_len`.
pub(crate) fn split(
    n_pred: usize,
    block: usize,
    val_fraction: f64,
    seg_len: usize,
) -> (Vec<Segment>, Vec<Segment>) {
    let block = block.max(1);
    let nb = n_pred.div_ceil(block);
    let is_val = |b: usize| {
        val_fraction > 0.0 && ((b + 1) as f64 * val_fraction).floor() > (b as f64 * val_fraction).floor()
    };
    let (mut train, mut val) = (Vec::new(), Vec::new());
    let mut b = 0;
    while b < nb {
        let kind = is_val(b);
        let mut e = b;
        while e < nb && is_val(e) == kind {
            e += 1;
        }
        let (lo, hi) = (b * block, (e * block).min(n_pred));
        let out = if kind { &mut val } else { &mut train };
        let mut s = lo;
        while s < hi {
            let len = seg_len.max(1).min(hi - s);
            out.push(Segment { start: s, len });
            s += len;
        }
        b = e;
    }
    (train, val)
}

#[cfg(test)]
#[allow(clippy::needless_range_loop)]
mod tests {
    use super::*;
    use faer::Mat;

    /// A small random problem: 2 exogenous taps, 3 output taps, 5-5 hidden.
    fn setup(mode: Mode) -> (Mlp, NormData, Vec<Segment>) {
        let sizes = [7, 5, 5, 1];
        let mut mlp = Mlp::zeros(&sizes).unwrap();
        crate::nguyen_widrow(&mut mlp, 3);
        let n = 120;
        let e0: Vec<f64> = (0..n).map(|k| (0.13 * k as f64).sin()).collect();
        let x: Vec<f64> = (0..n).map(|k| (0.07 * k as f64).cos()).collect();
        let y: Vec<f64> = (0..n).map(|k| (0.05 * k as f64).sin() * 0.8).collect();
        let data = NormData { y_fb: y.clone(), e0, x, y, scored: None };
        let segs = vec![Segment { start: 0, len: 50 }, Segment { start: 60, len: 59 }];
        let _ = mode;
        (mlp, data, segs)
    }

    #[test]
    fn jte_is_minus_half_the_sse_gradient_in_both_modes() {
        for mode in [Mode::SeriesParallel, Mode::Parallel] {
            let (mlp, data, segs) = setup(mode);
            let p = Problem {
                n_exo: 2,
                n_out: 3,
                data: &data,
                train: segs.clone(),
                val: vec![],
                mode,
                threads: 1,
            };
            let nw = mlp.len();
            let mut jtj = Mat::<f64>::zeros(nw, nw);
            let mut jte = vec![0.0; nw];
            let sse = p.normal_equations(&mlp, jtj.as_mut(), &mut jte);
            assert!((sse - p.sse(&mlp, &segs)).abs() < 1e-12 * sse.max(1.0));
            // d(SSE)/dw = −2 Jᵀe. Central differences, h = 1e-6: truncation ~1e-12·|f'''|,
            // round-off ~1e-16·SSE/h ≈ 1e-9; the tolerance 1e-6·(1+|g|) is far below any
            // error from a missing recurrent term (which changes parallel-mode gradients at
            // the 1e-2 level for these weights).
            let h = 1e-6;
            for i in (0..nw).step_by(3) {
                let (mut a, mut b) = (mlp.clone(), mlp.clone());
                a.weights[i] += h;
                b.weights[i] -= h;
                let g = (p.sse(&a, &segs) - p.sse(&b, &segs)) / (2.0 * h);
                assert!(
                    (g + 2.0 * jte[i]).abs() < 1e-6 * (1.0 + g.abs()),
                    "{mode:?} w[{i}]: {g} vs {}",
                    -2.0 * jte[i]
                );
            }
            // The lower triangle's diagonal is Σ row², positive.
            assert!((0..nw).all(|i| jtj[(i, i)] >= 0.0));
        }
    }

    /// A clipped (unscored) target changes neither the SSE nor `JᵀJ`, `Jᵀe` when it is
    /// masked, in both modes, while it does when it is scored; and `Jᵀe` stays the gradient
    /// of the masked SSE (the closed-loop derivatives run through the unscored samples).
    #[test]
    fn unscored_targets_do_not_enter_the_error_or_the_jacobian() {
        for mode in [Mode::SeriesParallel, Mode::Parallel] {
            let (mlp, data, segs) = setup(mode);
            let mut mask = vec![true; data.y.len()];
            mask[20..35].iter_mut().for_each(|m| *m = false); // targets of segment 0
            let clip = |d: &NormData| {
                let mut c = d.clone();
                c.y[20..35].iter_mut().for_each(|y| *y = 0.8);
                c
            };
            let masked = NormData { scored: Some(mask), ..data.clone() };
            let problem = |d| Problem {
                n_exo: 2,
                n_out: 3,
                data: d,
                train: segs.clone(),
                val: vec![],
                mode,
                threads: 1,
            };
            let nw = mlp.len();
            let normal = |p: &Problem<'_>| {
                let mut jtj = Mat::<f64>::zeros(nw, nw);
                let mut jte = vec![0.0; nw];
                let sse = p.normal_equations(&mlp, jtj.as_mut(), &mut jte);
                (sse, jtj, jte)
            };
            let (masked_clipped, clipped) = (clip(&masked), clip(&data));
            let (a, b) = (problem(&masked), problem(&masked_clipped));
            assert_eq!(a.n_train(), problem(&data).n_train() - 15);
            let (sa, ja, ea) = normal(&a);
            let (sb, jb, eb) = normal(&b);
            assert_eq!((sa.to_bits(), &ea), (sb.to_bits(), &eb), "{mode:?}");
            assert!(ja == jb, "{mode:?}");
            let (s_full, _, _) = normal(&problem(&data));
            let (s_clip, _, _) = normal(&problem(&clipped));
            assert!(s_full != s_clip && sa < s_full, "{mode:?}: the clipped targets count when scored");
            let h = 1e-6;
            for i in (0..nw).step_by(5) {
                let (mut p, mut m) = (mlp.clone(), mlp.clone());
                p.weights[i] += h;
                m.weights[i] -= h;
                let g = (a.sse(&p, &segs) - a.sse(&m, &segs)) / (2.0 * h);
                assert!(
                    (g + 2.0 * ea[i]).abs() < 1e-6 * (1.0 + g.abs()),
                    "{mode:?} w[{i}]: {g} vs {}",
                    -2.0 * ea[i]
                );
            }
        }
    }

    #[test]
    fn blocked_jtj_equals_dense() {
        let (mlp, _, _) = setup(Mode::Parallel);
        // 700 residuals > BLOCK_ROWS so at least two blocks are flushed.
        let n = 800;
        let data = NormData {
            e0: (0..n).map(|k| (0.01 * k as f64).sin()).collect(),
            x: (0..n).map(|k| (0.02 * k as f64).cos()).collect(),
            y: (0..n).map(|k| (0.03 * k as f64).sin()).collect(),
            y_fb: (0..n).map(|k| (0.03 * k as f64).sin()).collect(),
            scored: None,
        };
        let _ = data.e0.len();
        let segs = vec![Segment { start: 10, len: 700 }];
        let p = Problem {
            n_exo: 2,
            n_out: 3,
            data: &data,
            train: segs,
            val: vec![],
            mode: Mode::Parallel,
            threads: 2,
        };
        let nw = mlp.len();
        let mut jtj = Mat::<f64>::zeros(nw, nw);
        let mut jte = vec![0.0; nw];
        p.normal_equations(&mlp, jtj.as_mut(), &mut jte);
        let mut rows = Vec::new();
        let mut w = p.work(&mlp);
        p.for_each_residual(&mlp, &p.train, &mut w, true, |_, r| rows.push(r.to_vec()));
        for i in 0..nw {
            for j in 0..=i {
                let d: f64 = rows.iter().map(|r| r[i] * r[j]).sum();
                assert!((d - jtj[(i, j)]).abs() < 1e-9 * (1.0 + d.abs()), "({i},{j})");
            }
        }
    }

    #[test]
    fn split_covers_every_prediction_once() {
        let (t, v) = split(10_001, 1000, 0.15, 300);
        let mut seen = vec![0u8; 10_001];
        for s in t.iter().chain(&v) {
            assert!(s.len <= 300);
            for k in s.start..s.start + s.len {
                seen[k] += 1;
            }
        }
        assert!(seen.iter().all(|&c| c == 1));
        let nv: usize = v.iter().map(|s| s.len).sum();
        // 11 blocks, fraction 0.15: floor((b+1)·0.15) steps at b = 6 only → one block held out.
        assert_eq!(nv, 1000);
    }
}
