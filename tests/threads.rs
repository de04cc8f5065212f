//! Instances in concurrent threads give bit-identical results to the same runs in sequence.

mod api;

use api::*;

#[test]
fn eight_threads_match_sequential_runs() {
    let log = Log::new();
    let sequential: Vec<Vec<f64>> = (0..8)
        .map(|i| launch(&log, &format!("seq{i}"), 1.0, 1e-3))
        .collect();
    let parallel: Vec<Vec<f64>> = std::thread::scope(|s| {
        let handles: Vec<_> = (0..8)
            .map(|i| {
                s.spawn(move || {
                    let log = Log::new();
                    launch(&log, &format!("par{i}"), 1.0, 1e-3)
                })
            })
            .collect();
        handles
            .into_iter()
            .map(|h| h.join().expect("thread"))
            .collect()
    });
    for (a, b) in sequential.iter().zip(&parallel) {
        assert_eq!(a.len(), b.len());
        assert!(
            a.iter().zip(b).all(|(x, y)| x.to_bits() == y.to_bits()),
            "results differ"
        );
    }
    println!(
        "8 concurrent instances: {} values each, bit-identical to sequential runs",
        sequential[0].len()
    );
}
