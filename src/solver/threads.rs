//! The solver's threads: jobs run on scoped threads, the first on the
//! caller's, each of the others on one of its own, or on the caller's
//! where a thread cannot be started.
#![forbid(unsafe_code)]

use std::sync::Mutex;

/// At most this many threads (`Options::threads`).
pub const MAX_THREADS: usize = 64;

/// One job of [`run_all`].
pub type Job<'a, T> = Box<dyn FnOnce() -> T + Send + 'a>;

/// The results of `jobs`, in order. A panic in a job is resumed on the
/// caller's thread.
pub fn run_all<'a, T: Send>(jobs: Vec<Job<'a, T>>) -> Vec<T> {
    let mut jobs: Vec<Mutex<Option<Job<'a, T>>>> = jobs.into_iter().map(|j| Mutex::new(Some(j))).collect();
    let take = |slot: &Mutex<Option<Job<'a, T>>>| slot.lock().unwrap_or_else(|e| e.into_inner()).take();
    let Some(first) = jobs.first_mut().and_then(|s| s.get_mut().unwrap_or_else(|e| e.into_inner()).take()) else {
        return Vec::new();
    };
    std::thread::scope(|scope| {
        let started: Vec<_> = jobs[1..]
            .iter()
            .map(|slot| std::thread::Builder::new().spawn_scoped(scope, move || take(slot).map(|job| job())).ok())
            .collect();
        let mut out = vec![first()];
        for (slot, handle) in jobs[1..].iter().zip(started) {
            let result = match handle {
                Some(h) => h.join().unwrap_or_else(|e| std::panic::resume_unwind(e)),
                None => None,
            };
            // A job whose thread did not start runs here.
            out.extend(result.or_else(|| take(slot).map(|job| job())));
        }
        out
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn runs_every_job_in_order() {
        let mut data = vec![0u64; 1000];
        let jobs: Vec<Job<'_, u64>> = data
            .chunks_mut(300)
            .enumerate()
            .map(|(j, chunk)| {
                Box::new(move || {
                    chunk.iter_mut().for_each(|v| *v = j as u64 + 1);
                    chunk.len() as u64
                }) as Job<'_, u64>
            })
            .collect();
        assert_eq!(run_all(jobs), vec![300, 300, 300, 100]);
        assert!(data.iter().enumerate().all(|(i, &v)| v == (i / 300) as u64 + 1));
    }
}
