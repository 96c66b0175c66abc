//! The stable-toolchain fuzz harness: a target run over its committed seeds, then over random
//! mutations of them for a bounded time, in a worker thread watched for hangs. A panic or an
//! input that takes longer than the hang limit is a [`Failure`] holding the exact input (saved
//! to a file for a regression test). Without coverage feedback it finds less than libFuzzer in
//! the same time; it needs no C++ compiler and no instrumented build (docs/testing.md, Fuzzing).

use crate::mutate::{dictionary, mutate, Rng};
use crate::Target;
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::mpsc;
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

/// The longest input the mutations make (libFuzzer's default `-max_len` is similar).
pub const MAX_LEN: usize = 8192;

/// Seed files larger than this are skipped (the corpora are small; a test data file may not be).
pub const MAX_SEED_LEN: u64 = 1 << 20;

/// What a run did.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Report {
    /// The target.
    pub target: &'static str,
    /// Seeds run.
    pub seeds: usize,
    /// Mutated inputs run.
    pub mutants: usize,
}

/// An input that made the target panic or hang.
#[derive(Clone, Debug)]
pub struct Failure {
    /// The target.
    pub target: &'static str,
    /// The input, exactly.
    pub input: Vec<u8>,
    /// The panic's message, or that it hung.
    pub message: String,
    /// Where the input was saved.
    pub saved: Option<PathBuf>,
}

impl std::fmt::Display for Failure {
    fn fmt(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        let shown: String = self
            .input
            .iter()
            .take(2000)
            .flat_map(|b| std::ascii::escape_default(*b))
            .map(char::from)
            .collect();
        write!(
            f,
            "fuzz target {}: {} ({} bytes, saved to {:?}): b\"{shown}\"",
            self.target,
            self.message,
            self.input.len(),
            self.saved
        )
    }
}

/// The seeds of target `name` in the cargo-fuzz folder `fuzz_dir`: the files of
/// `seeds/NAME/` and of the folders listed in `seeds/NAME.dirs` (relative to `fuzz_dir`, one a
/// line, searched recursively; a line's second word keeps only the names ending in it), sorted
/// by path; and the tokens of `NAME.dict` if there is one.
pub fn seeds(fuzz_dir: &Path, name: &str) -> (Vec<Vec<u8>>, Vec<Vec<u8>>) {
    let mut dirs = vec![(fuzz_dir.join("seeds").join(name), String::new())];
    if let Ok(list) = std::fs::read_to_string(fuzz_dir.join("seeds").join(format!("{name}.dirs"))) {
        for line in list.lines() {
            let mut words = line.split_whitespace();
            if let Some(d) = words.next() {
                dirs.push((
                    fuzz_dir.join(d),
                    words.next().unwrap_or_default().to_string(),
                ));
            }
        }
    }
    let mut files = Vec::new();
    for (d, suffix) in dirs {
        let start = files.len();
        walk(&d, &mut files);
        let kept: Vec<PathBuf> = files
            .drain(start..)
            .filter(|f| f.to_string_lossy().ends_with(&suffix))
            .collect();
        files.extend(kept);
    }
    files.sort();
    let inputs = files.iter().filter_map(|f| std::fs::read(f).ok()).collect();
    let dict = std::fs::read_to_string(fuzz_dir.join(format!("{name}.dict")))
        .map(|t| dictionary(&t))
        .unwrap_or_default();
    (inputs, dict)
}

fn walk(dir: &Path, out: &mut Vec<PathBuf>) {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return;
    };
    for e in entries.flatten() {
        let p = e.path();
        match e.metadata() {
            Ok(m) if m.is_dir() => walk(&p, out),
            Ok(m) if m.is_file() && m.len() <= MAX_SEED_LEN => out.push(p),
            _ => {}
        }
    }
}

enum Outcome {
    Done(Report),
    Panicked(Vec<u8>, String),
}

fn message(payload: &(dyn std::any::Any + Send)) -> String {
    payload
        .downcast_ref::<&str>()
        .map(|s| (*s).to_string())
        .or_else(|| payload.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "a panic".into())
}

/// Runs `target` on every seed, then on mutations of them (with the tokens `dict`) until
/// `seconds` have passed since the seeds were done, from the fixed random seed `rng_seed`.
/// An input that runs longer than `hang` is a failure, as is a panic; failing inputs are saved
/// to `save_dir`.
pub fn fuzz(
    target: Target,
    seeds: Vec<Vec<u8>>,
    dict: Vec<Vec<u8>>,
    seconds: f64,
    hang: Duration,
    rng_seed: u64,
    save_dir: &Path,
) -> Result<Report, Failure> {
    let current = Arc::new(Mutex::new(Vec::new()));
    let progress = Arc::new(AtomicUsize::new(0));
    let (tx, rx) = mpsc::channel();
    let (cur, prog) = (Arc::clone(&current), Arc::clone(&progress));
    let name = target.name;
    std::thread::Builder::new()
        .name(format!("fuzz-{name}"))
        .spawn(move || {
            let one = |input: &[u8]| -> Result<(), String> {
                input.clone_into(&mut cur.lock().expect("not poisoned"));
                prog.fetch_add(1, Ordering::SeqCst);
                catch_unwind(AssertUnwindSafe(|| (target.run)(input))).map_err(|p| message(&*p))
            };
            for s in &seeds {
                if let Err(m) = one(s) {
                    let _ = tx.send(Outcome::Panicked(s.clone(), m));
                    return;
                }
            }
            let mut rng = Rng::new(rng_seed);
            let start = Instant::now();
            let mut mutants = 0;
            let empty = [Vec::new()];
            let pool: &[Vec<u8>] = if seeds.is_empty() { &empty } else { &seeds };
            while start.elapsed().as_secs_f64() < seconds {
                let base = &pool[rng.below(pool.len())];
                let input = mutate(&mut rng, base, pool, &dict, MAX_LEN);
                if let Err(m) = one(&input) {
                    let _ = tx.send(Outcome::Panicked(input, m));
                    return;
                }
                mutants += 1;
            }
            let _ = tx.send(Outcome::Done(Report {
                target: name,
                seeds: seeds.len(),
                mutants,
            }));
        })
        .expect("a worker thread");
    let mut seen = (0, Instant::now());
    let fail = |input: Vec<u8>, message: String| {
        let saved = save(save_dir, name, &input);
        Failure {
            target: name,
            input,
            message,
            saved,
        }
    };
    loop {
        match rx.recv_timeout(Duration::from_millis(50)) {
            Ok(Outcome::Done(r)) => return Ok(r),
            Ok(Outcome::Panicked(input, m)) => return Err(fail(input, m)),
            Err(mpsc::RecvTimeoutError::Disconnected) => {
                return Err(fail(
                    Vec::new(),
                    "the worker thread ended without a report".into(),
                ))
            }
            Err(mpsc::RecvTimeoutError::Timeout) => {
                let now = progress.load(Ordering::SeqCst);
                if now != seen.0 {
                    seen = (now, Instant::now());
                } else if seen.1.elapsed() > hang {
                    let input = current.lock().map(|c| c.clone()).unwrap_or_default();
                    return Err(fail(input, format!("an input ran longer than {hang:?}")));
                }
            }
        }
    }
}

/// Saves a failing input as `SAVE_DIR/crash-NAME-HASH`.
fn save(dir: &Path, name: &str, input: &[u8]) -> Option<PathBuf> {
    // FNV-1a: a stable name for the same input.
    let hash = input.iter().fold(0xcbf2_9ce4_8422_2325u64, |h, b| {
        (h ^ u64::from(*b)).wrapping_mul(0x0100_0000_01b3)
    });
    std::fs::create_dir_all(dir).ok()?;
    let path = dir.join(format!("crash-{name}-{hash:016x}"));
    std::fs::write(&path, input).ok()?;
    Some(path)
}
