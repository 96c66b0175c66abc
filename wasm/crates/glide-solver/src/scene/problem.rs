//! `stats.problems` (scene format, Extensions): what is wrong with the final level, as maximal
//! runs of consecutive entries of one kind, each with its worst value.

use serde::Serialize;

/// What a problem run is about.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum ProblemKind {
    /// The moving surface curves less than the fixed one at the contact (worst: the most
    /// negative relative normal curvature).
    Gouging,
    /// The tool body away from the contact penetrates the fixed surface (worst: the deepest
    /// penetration, in scene units).
    Collision,
    /// Contact could not be restored at a pose.
    ContactLost,
    /// The optimisation did not reach its tolerance.
    NotConverged,
    /// A contact point sits on the edge of a surface's domain.
    DomainEdge,
    /// The contact on the tool lies outside its cutting region `v'` in `[-pi/2, 0]` (worst: the
    /// largest angle from that region, radians).
    NonCuttingContact,
}

/// One run: entries `from` to `to` of the final level (inclusive; on a closed path `from > to`
/// wraps past the end).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Problem {
    pub kind: ProblemKind,
    pub from: usize,
    pub to: usize,
    pub worst: f64,
    pub message: String,
}

/// The maximal runs of the entries where `measure` is `Some`, as `(from, to, index of the
/// worst, worst)`, the worst being the smallest measure (`lower_is_worse`) or the largest. On a
/// closed path of `measure.len()` entries a run through the end continues at the start.
pub fn problem_runs(
    measure: &[Option<f64>],
    closed: bool,
    lower_is_worse: bool,
) -> Vec<(usize, usize, usize, f64)> {
    let worse = |a: f64, b: f64| if lower_is_worse { a < b } else { a > b };
    let mut runs: Vec<(usize, usize, usize, f64)> = Vec::new();
    for (i, m) in measure.iter().enumerate() {
        let Some(x) = *m else { continue };
        match runs.last_mut() {
            Some(run) if run.1 + 1 == i => {
                run.1 = i;
                if worse(x, run.3) {
                    (run.2, run.3) = (i, x);
                }
            }
            _ => runs.push((i, i, i, x)),
        }
    }
    let n = measure.len();
    if closed && runs.len() > 1 && runs[0].0 == 0 && runs[runs.len() - 1].1 == n - 1 {
        let first = runs.remove(0);
        let last = runs.last_mut().expect("two runs");
        last.1 = first.1;
        if worse(first.3, last.3) {
            (last.2, last.3) = (first.2, first.3);
        }
    }
    runs
}

/// `"final pose i"` or `"final poses i to j"` for a run.
pub fn describe_run(from: usize, to: usize, n: usize) -> String {
    if from == to {
        format!("final pose {from} (of {n})")
    } else {
        format!("final poses {from} to {to} (of {n})")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn runs_are_maximal_and_wrap_on_closed_paths() {
        let m = [Some(1.0), None, Some(-2.0), Some(-3.0), None, Some(0.5)];
        assert_eq!(
            problem_runs(&m, false, true),
            vec![(0, 0, 0, 1.0), (2, 3, 3, -3.0), (5, 5, 5, 0.5)]
        );
        assert_eq!(
            problem_runs(&m, true, true),
            vec![(2, 3, 3, -3.0), (5, 0, 5, 0.5)]
        );
        let all = [Some(1.0), Some(2.0)];
        assert_eq!(problem_runs(&all, true, false), vec![(0, 1, 1, 2.0)]);
    }

    #[test]
    fn kinds_serialize_in_snake_case() {
        let p = Problem {
            kind: ProblemKind::NonCuttingContact,
            from: 3,
            to: 1,
            worst: 0.5,
            message: "m".into(),
        };
        assert_eq!(
            serde_json::to_string(&p).unwrap(),
            r#"{"kind":"non_cutting_contact","from":3,"to":1,"worst":0.5,"message":"m"}"#
        );
    }
}
