//! Differential evolution (DE/rand/1/bin with dither), seeded.
//!
//! Storn & Price (1997): for each member `x_i`, a mutant `a + F·(b − c)` from three other
//! distinct members, binomial crossover with rate `CR` (one coordinate always from the
//! mutant), greedy selection. `F` is drawn per generation from `[F_lo, F_hi]` (dither). A
//! coordinate that leaves the box is bounced back between the bound and the parent's value.
//! Trial vectors are drawn sequentially from one seeded stream and evaluated in parallel, so
//! the result does not depend on the number of threads.

use rand::Rng;
use rayon::prelude::*;
use serde::{Deserialize, Serialize};

/// Settings of the global stage.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct DeConfig {
    /// Population size (≥ 4).
    pub population: usize,
    /// Generations after the initial population.
    pub generations: usize,
    /// Dither range of the differential weight `F`.
    pub f_range: (f64, f64),
    /// Crossover rate `CR`.
    pub crossover: f64,
    /// Mutation strategy.
    pub strategy: Strategy,
}

/// How a mutant is formed from the population.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Strategy {
    /// DE/rand/1: `a + F·(b − c)`; explores, converges slowly.
    RandOne,
    /// DE/current-to-best/1: `x_i + F·(best − x_i) + F·(b − c)`; converges fast, and a
    /// local stage polishes the result.
    CurrentToBest,
}

impl Default for DeConfig {
    fn default() -> Self {
        Self {
            population: 60,
            generations: 120,
            f_range: (0.5, 1.0),
            crossover: 0.9,
            strategy: Strategy::RandOne,
        }
    }
}

/// What [`minimise_observed`] reports after each generation.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GenerationReport {
    /// Generation number (0 for the initial population).
    pub generation: usize,
    /// The generation cap.
    pub generations: usize,
    /// The best cost so far.
    pub best_cost: f64,
    /// Cost evaluations so far.
    pub evaluations: usize,
}

/// The final population, best first.
#[derive(Clone, Debug)]
pub struct DeResult {
    /// Members, sorted by cost (best first).
    pub members: Vec<Vec<f64>>,
    /// Their costs.
    pub costs: Vec<f64>,
    /// Cost evaluations made.
    pub evaluations: usize,
}

fn uniform<R: Rng + ?Sized>(rng: &mut R) -> f64 {
    (rng.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
}

fn index<R: Rng + ?Sized>(rng: &mut R, n: usize) -> usize {
    ((uniform(rng) * n as f64) as usize).min(n - 1)
}

/// Minimises `cost` over the box `[lo, hi]` (a non-finite cost counts as +∞).
pub fn minimise<F, R>(cost: F, lo: &[f64], hi: &[f64], cfg: &DeConfig, rng: &mut R) -> DeResult
where
    F: Fn(&[f64]) -> f64 + Sync,
    R: Rng + ?Sized,
{
    minimise_observed(cost, lo, hi, cfg, rng, &mut |_| {})
}

/// [`minimise`], calling `observer` after the initial population and after every generation.
pub fn minimise_observed<F, R>(
    cost: F,
    lo: &[f64],
    hi: &[f64],
    cfg: &DeConfig,
    rng: &mut R,
    observer: &mut dyn FnMut(&GenerationReport),
) -> DeResult
where
    F: Fn(&[f64]) -> f64 + Sync,
    R: Rng + ?Sized,
{
    let d = lo.len();
    let np = cfg.population.max(4);
    let eval = |pop: &[Vec<f64>]| -> Vec<f64> {
        pop.par_iter().map(|x| cost(x)).map(|c| if c.is_finite() { c } else { f64::INFINITY }).collect()
    };
    let mut pop: Vec<Vec<f64>> =
        (0..np).map(|_| (0..d).map(|j| lo[j] + uniform(rng) * (hi[j] - lo[j])).collect()).collect();
    let mut costs = eval(&pop);
    let mut evaluations = np;
    let report = |generation: usize, costs: &[f64], evaluations: usize| GenerationReport {
        generation,
        generations: cfg.generations,
        best_cost: costs.iter().copied().fold(f64::INFINITY, f64::min),
        evaluations,
    };
    observer(&report(0, &costs, evaluations));
    for generation in 1..=cfg.generations {
        let f = cfg.f_range.0 + uniform(rng) * (cfg.f_range.1 - cfg.f_range.0);
        let best = (0..np).min_by(|&a, &b| costs[a].total_cmp(&costs[b])).unwrap_or(0);
        let trials: Vec<Vec<f64>> = (0..np)
            .map(|i| {
                let mut pick = |excl: &[usize]| loop {
                    let r = index(rng, np);
                    if !excl.contains(&r) {
                        break r;
                    }
                };
                let a = pick(&[i]);
                let b = pick(&[i, a]);
                let c = pick(&[i, a, b]);
                let jr = index(rng, d);
                (0..d)
                    .map(|j| {
                        let x = pop[i][j];
                        if j != jr && uniform(rng) >= cfg.crossover {
                            return x;
                        }
                        let v = match cfg.strategy {
                            Strategy::RandOne => pop[a][j] + f * (pop[b][j] - pop[c][j]),
                            Strategy::CurrentToBest => {
                                x + f * (pop[best][j] - x) + f * (pop[b][j] - pop[c][j])
                            }
                        };
                        if v < lo[j] {
                            lo[j] + uniform(rng) * (x - lo[j])
                        } else if v > hi[j] {
                            hi[j] - uniform(rng) * (hi[j] - x)
                        } else {
                            v
                        }
                    })
                    .collect()
            })
            .collect();
        let tc = eval(&trials);
        evaluations += np;
        for (i, (t, c)) in trials.into_iter().zip(tc).enumerate() {
            if c <= costs[i] {
                pop[i] = t;
                costs[i] = c;
            }
        }
        observer(&report(generation, &costs, evaluations));
    }
    let mut order: Vec<usize> = (0..np).collect();
    order.sort_by(|&a, &b| costs[a].total_cmp(&costs[b]));
    DeResult {
        members: order.iter().map(|&i| pop[i].clone()).collect(),
        costs: order.iter().map(|&i| costs[i]).collect(),
        evaluations,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn finds_the_rosenbrock_valley_floor_reproducibly() {
        let rosen = |x: &[f64]| (1.0 - x[0]).powi(2) + 100.0 * (x[1] - x[0] * x[0]).powi(2);
        let cfg = DeConfig { population: 30, generations: 200, ..Default::default() };
        let run =
            || minimise(rosen, &[-2.0, -2.0], &[2.0, 2.0], &cfg, &mut mrdamp_signal::stream(7, "de-test"));
        let (r1, r2) = (run(), run());
        assert_eq!(r1.members[0], r2.members[0]);
        // The same on one thread as on the default pool.
        let pool = rayon::ThreadPoolBuilder::new().num_threads(1).build().unwrap();
        let r3 = pool.install(run);
        assert_eq!(r1.members, r3.members);
        let mut seen = Vec::new();
        minimise_observed(
            rosen,
            &[-2.0, -2.0],
            &[2.0, 2.0],
            &cfg,
            &mut mrdamp_signal::stream(7, "de-test"),
            &mut |g| seen.push(g.generation),
        );
        assert_eq!(seen, (0..=200).collect::<Vec<_>>());
        assert!(r1.costs[0] < 1e-6, "{:?}", r1.costs[0]);
        assert!(r1.costs.windows(2).all(|w| w[0] <= w[1]));
    }
}
