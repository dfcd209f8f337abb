use kneesim::ligament::LigamentSet;
use kneesim::scenario::Scenario;
use kneesim::solver::problems;
use kneesim::study::minimum_activations;
use std::time::Instant;
fn main() {
    let s = Scenario::load(std::path::Path::new("scenarios/substitute.toml")).unwrap();
    let loads = s.loads();
    for _ in 0..3 {
        let t = Instant::now();
        for cut in [LigamentSet::EMPTY, LigamentSet::ACL] {
            let p = problems(&s.model, &loads, cut);
            std::hint::black_box(minimum_activations(&p));
        }
        let tm = t.elapsed();
        let pool = rayon::ThreadPoolBuilder::new().num_threads(1).build().unwrap();
        let t = Instant::now();
        pool.install(|| std::hint::black_box(s.run_study()));
        println!("min activations (2 knees): {:?}; whole study: {:?}", tm, t.elapsed());
    }
}
