//! The closed-loop quarter car with `smc+inverse-rnn` on the modified Bouc-Wen damper, 10 s
//! simulated, in control steps per second, and a 64-seed random-road sweep on one and on two
//! threads (`sweep_64_seeds`). The inverse network is the shipped one when present, otherwise
//! a zero-weight network of the thesis's size (the same cost per step). Run with
//! `cargo bench -p mrdamp-experiments --bench closed_loop`.
use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use mrdamp_experiments::vehicle::{VehicleConfig, random_sweep, run_quarter_car};
use mrdamp_nn::{Narx, NarxSpec, NetworkKind, Normalisation};
use mrdamp_road::{RandomRoad, RandomRoadConfig};
use mrdamp_scenario::Suspension;
use mrdamp_sim::SimConfig;

/// The repository's `fixtures/networks/` (benches, like tests, may find fixtures from here).
fn shipped_networks() -> std::path::PathBuf {
    std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../fixtures/networks")
}

fn network(dir: &std::path::Path) -> std::path::PathBuf {
    let shipped = shipped_networks().join("inverse-rnn.json");
    if shipped.exists() {
        return shipped;
    }
    let path = dir.join("inverse-rnn-zero.json");
    let norm = Normalisation { mean: [0.0; 3], std: [1.0; 3] };
    if let Ok(net) = Narx::zeros(NarxSpec::thesis(NetworkKind::InverseRnn), norm)
        && let Ok(text) = net.to_json()
    {
        let _ = std::fs::write(&path, text);
    }
    path
}

fn bench(c: &mut Criterion) {
    let dir = std::env::temp_dir();
    let net = network(&dir);
    let sim = SimConfig { duration: 10.0, ..SimConfig::default() };
    let mut g = c.benchmark_group("closed_loop");
    g.sample_size(10);
    g.throughput(Throughput::Elements(sim.samples() as u64));
    g.bench_function("smc_inverse_rnn_quarter_car_random_10s", |b| {
        b.iter(|| {
            let road = RandomRoad::new(RandomRoadConfig::thesis(1, 10.0), 1e-3).ok()?;
            run_quarter_car(road, Suspension::SMC_RNN, &net, &sim).ok().map(|r| r.len())
        })
    });
    g.finish();

    let cfg = VehicleConfig {
        random_duration: 2.0,
        inverse_network: net.clone(),
        ..VehicleConfig::standard(&shipped_networks())
    };
    let seeds: Vec<u64> = (1..=64).collect();
    let mut g = c.benchmark_group("sweep_64_seeds");
    g.sample_size(10);
    for threads in [1, 2] {
        g.bench_function(format!("mr_passive_2s_threads_{threads}"), |b| {
            b.iter(|| random_sweep(&cfg, Suspension::MrPassive, &seeds, threads).map(|v| v.len()))
        });
    }
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
