//! Many runs on a rayon thread pool, their outcomes handed on in order whatever the order
//! of completion, so that what is made of them does not depend on the thread count.

use std::collections::BTreeMap;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::mpsc;

use mrdamp_core::Error;

/// Computes `work(0), …, work(count − 1)` on `threads` threads (0: one per core) and hands
/// each outcome to `deliver` in index order, on the calling thread, as soon as it and every
/// earlier one are done.
///
/// Workers take the next index from a shared counter, so at most about `threads` outcomes
/// wait for an earlier one: an interrupted sweep has lost at most that many finished runs.
/// When `deliver` fails, no new work starts and its error is returned once the runs in
/// progress end.
///
/// # Errors
/// [`Error::InvalidParameter`] (`threads`) when the pool cannot be built; `deliver`'s error.
pub fn run_in_order<T, E, W, D>(count: usize, threads: usize, work: W, mut deliver: D) -> Result<(), E>
where
    T: Send,
    E: From<Error>,
    W: Fn(usize) -> T + Sync,
    D: FnMut(usize, T) -> Result<(), E>,
{
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .thread_name(|i| format!("sweep-{i}"))
        .build()
        .map_err(|e| Error::invalid("threads", threads, format!("cannot start the thread pool: {e}")))?;
    let next = AtomicUsize::new(0);
    let stop = AtomicBool::new(false);
    let (sender, receiver) = mpsc::channel::<(usize, T)>();
    std::thread::scope(|scope| {
        let (next, stop, work, pool) = (&next, &stop, &work, &pool);
        scope.spawn(move || {
            pool.broadcast(|_| {
                let sender = sender.clone();
                while !stop.load(Ordering::Relaxed) {
                    let index = next.fetch_add(1, Ordering::Relaxed);
                    if index >= count || sender.send((index, work(index))).is_err() {
                        break;
                    }
                }
            });
            // `sender` drops here: the receiver below ends once every worker has.
        });
        let mut waiting = BTreeMap::new();
        let mut due = 0;
        for (index, outcome) in receiver.iter() {
            waiting.insert(index, outcome);
            while let Some(outcome) = waiting.remove(&due) {
                if let Err(e) = deliver(due, outcome) {
                    stop.store(true, Ordering::Relaxed);
                    return Err(e);
                }
                due += 1;
            }
        }
        Ok(())
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn outcomes_arrive_in_order_for_any_thread_count() {
        for threads in [1, 2, 3] {
            let mut seen = Vec::new();
            let result: Result<(), Error> = run_in_order(
                50,
                threads,
                |i| {
                    // Later indices finish first.
                    std::thread::sleep(std::time::Duration::from_micros(((50 - i) * 20) as u64));
                    i * i
                },
                |i, v| {
                    seen.push((i, v));
                    Ok(())
                },
            );
            assert!(result.is_ok());
            assert_eq!(seen, (0..50).map(|i| (i, i * i)).collect::<Vec<_>>(), "threads = {threads}");
        }
    }

    #[test]
    fn a_failing_delivery_stops_new_work() {
        let started = AtomicUsize::new(0);
        let result = run_in_order(
            10_000,
            2,
            |i| {
                started.fetch_add(1, Ordering::Relaxed);
                std::thread::sleep(std::time::Duration::from_micros(100));
                i
            },
            |i, _| if i == 3 { Err(Error::invalid("index", i, "stop here")) } else { Ok(()) },
        );
        assert!(matches!(result, Err(Error::InvalidParameter { .. })));
        assert!(started.load(Ordering::Relaxed) < 10_000);
    }
}
