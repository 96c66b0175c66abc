//! The contact checks of a gliding motion's final level as `stats.problems` runs (scene format,
//! Extensions): `contact_lost`, a pose whose contact gap exceeds the solver's contact tolerance,
//! and `domain_edge`, a contact point on (or past) the edge of a bounded parameter range of the
//! fixed or the moving surface.

use super::Gliding;
use crate::scene::{problem_list, Problem, ProblemKind, Side};
use crate::surface::{ParamRange, Surface};
use nalgebra::Vector2;

/// The solver's contact tolerance: a pose has lost contact once its gap
/// `|Psi(a) - (R Phi(b) + t)|` exceeds this times `1 + |Psi(a)|` (restored contacts are exact to
/// about 1e-16).
pub const CONTACT_GAP_TOLERANCE: f64 = 1e-9;

/// A contact point counts as on the edge of a bounded closed parameter range `[min, max]` once it
/// lies within this times `max - min` of an end (or past it). Open ends (the ellipsoid's poles)
/// and periodic parameters have no edge.
pub const DOMAIN_EDGE_TOLERANCE: f64 = 1e-6;

/// How far `uv` lies inside the nearest edge of `surface`'s bounded closed ranges (negative:
/// past it), in parameter units, with the parameter's name; `None` without such a range.
fn edge_distance<S: Surface + ?Sized>(surface: &S, uv: Vector2<f64>) -> Option<(f64, f64, char)> {
    let d = surface.domain();
    [(d.u, uv.x, 'u'), (d.v, uv.y, 'v')]
        .into_iter()
        .filter_map(|(range, x, name)| match range {
            ParamRange::Bounded {
                min,
                max,
                open: false,
            } => Some((
                (x - min).min(max - x),
                DOMAIN_EDGE_TOLERANCE * (max - min),
                name,
            )),
            _ => None,
        })
        .min_by(|a, b| (a.0 / a.1).total_cmp(&(b.0 / b.1)))
}

/// The `contact_lost` and `domain_edge` problems of `motion`, the final level of a gliding
/// motion of `moving` on `fixed`, with the contact errors of its poses (`glide::contact_errors`).
/// `contact_lost`'s worst is the largest gap; `domain_edge`'s the smallest distance of a contact
/// parameter from its range's end (negative: past it).
pub fn contact_problems<F: Surface + ?Sized, M: Surface + ?Sized>(
    fixed: &F,
    moving: &M,
    motion: &Gliding,
    errors: &[(f64, f64)],
    closed: bool,
) -> Vec<Problem> {
    let gaps: Vec<_> = motion
        .jets
        .iter()
        .zip(errors)
        .map(|(j, &(gap, _))| {
            let tol = CONTACT_GAP_TOLERANCE * (1.0 + j.fixed.p.norm());
            // A non-finite gap is lost contact too.
            (gap.is_nan() || gap > tol).then_some(gap)
        })
        .collect();
    let mut out = problem_list(ProblemKind::ContactLost, &gaps, closed, false, |at, g| {
        format!(
            "contact lost: the moving surface is {g:.3e} away from the fixed one at pose {at} \
             (the solver keeps contact to {CONTACT_GAP_TOLERANCE:e} of the surface's size)"
        )
    });
    let edges: Vec<_> = motion
        .contacts
        .iter()
        .map(|c| {
            let sides = [
                edge_distance(fixed, c.fixed_uv).map(|(d, tol, p)| (d, tol, p, Side::Fixed)),
                edge_distance(moving, c.moving_uv).map(|(d, tol, p)| (d, tol, p, Side::Moving)),
            ];
            sides
                .into_iter()
                .flatten()
                .filter(|(d, tol, _, _)| d <= tol)
                .min_by(|a, b| a.0.total_cmp(&b.0))
        })
        .collect();
    let distance: Vec<_> = edges.iter().map(|e| e.map(|e| e.0)).collect();
    out.extend(problem_list(
        ProblemKind::DomainEdge,
        &distance,
        closed,
        true,
        |at, d| {
            let (param, side) = edges[at].map_or(('u', Side::Fixed), |e| (e.2, e.3));
            let prime = if side == Side::Moving { "'" } else { "" };
            let place = if d < 0.0 { "past" } else { "on" };
            format!(
                "domain edge: the contact point lies {place} the edge of the {side} surface's \
                 domain at pose {at} ({param}{prime} {:.3e} from its end): the motion cannot go on \
                 beyond it",
                d.abs()
            )
        },
    ));
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::glide::{contact_errors, contact_pose};
    use crate::scene::ContactParams;
    use crate::surface::{Torus, Wave};
    use nalgebra::{Translation3, Vector3};

    /// A gliding motion of the cutter on the wave through the given fixed parameters, in exact
    /// contact.
    fn motion(fixed_uv: &[[f64; 2]]) -> Gliding {
        let (w, c) = (Wave::default(), Torus::preset_cutter());
        let b = Vector2::new(0.0, -1.0);
        let contacts: Vec<_> = fixed_uv
            .iter()
            .map(|a| ContactParams {
                fixed_uv: Vector2::new(a[0], a[1]),
                moving_uv: b,
            })
            .collect();
        let poses = contacts
            .iter()
            .map(|c2| contact_pose(&w, &c, c2.fixed_uv, b, 0.0).unwrap())
            .collect();
        Gliding::new(&w, &c, poses, contacts)
    }

    #[test]
    fn exact_contact_away_from_the_edges_has_no_problems() {
        let m = motion(&[[-1.0, 0.0], [0.0, 0.5], [1.0, 1.0]]);
        let (w, c) = (Wave::default(), Torus::preset_cutter());
        assert!(contact_problems(&w, &c, &m, &contact_errors(&m), false).is_empty());
    }

    #[test]
    fn lifted_poses_lose_contact_in_one_run_wrapping_on_a_closed_path() {
        let mut m = motion(&[[-1.0, 0.0], [0.0, 0.5], [1.0, 1.0], [0.5, -1.0]]);
        let lift = |k: f64| Translation3::from(Vector3::new(0.0, 0.0, k));
        m.poses[3] = lift(1e-3) * m.poses[3];
        m.poses[0] = lift(2e-3) * m.poses[0];
        let (w, c) = (Wave::default(), Torus::preset_cutter());
        let open = contact_problems(&w, &c, &m, &contact_errors(&m), false);
        assert_eq!(open.len(), 2);
        assert!(open.iter().all(|p| p.kind == ProblemKind::ContactLost));
        assert_eq!((open[0].from, open[0].to), (0, 0));
        assert!((open[0].worst - 2e-3).abs() < 1e-12);
        let closed = contact_problems(&w, &c, &m, &contact_errors(&m), true);
        assert_eq!(closed.len(), 1);
        assert_eq!((closed[0].from, closed[0].to), (3, 0));
        assert!((closed[0].worst - 2e-3).abs() < 1e-12, "{:?}", closed[0]);
        assert!(
            closed[0].message.contains("contact lost"),
            "{}",
            closed[0].message
        );
    }

    #[test]
    fn contacts_on_the_wave_s_edge_are_a_domain_edge_run() {
        // The wave's domain is [-3, 3]^2: poses 2 and 3 sit on its edge u = 3, pose 4 inside.
        let m = motion(&[[1.0, 0.0], [2.5, 0.0], [3.0, 0.2], [3.0, 0.6], [2.9, 1.0]]);
        let (w, c) = (Wave::default(), Torus::preset_cutter());
        let p = contact_problems(&w, &c, &m, &contact_errors(&m), false);
        assert_eq!(p.len(), 1, "{p:?}");
        assert_eq!(p[0].kind, ProblemKind::DomainEdge);
        assert_eq!((p[0].from, p[0].to, p[0].worst), (2, 3, 0.0));
        assert!(
            p[0].message
                .contains("on the edge of the fixed surface's domain"),
            "{}",
            p[0].message
        );
        // Within the tolerance of the edge counts; a little more inside does not.
        let near = motion(&[[3.0 - 3e-6, 0.0], [3.0 - 1e-4, 0.0]]);
        let p = contact_problems(&w, &c, &near, &contact_errors(&near), false);
        assert_eq!(p.len(), 1);
        assert_eq!((p[0].from, p[0].to), (0, 0));
        assert!((p[0].worst - 3e-6).abs() < 1e-12);
    }

    #[test]
    fn periodic_and_open_ranges_have_no_edge() {
        let c = Torus::preset_cutter();
        assert!(edge_distance(&c, Vector2::new(0.0, 0.0)).is_none());
        let e = crate::surface::Ellipsoid::default();
        assert!(edge_distance(&e, Vector2::new(0.0, 1.4)).is_none());
        let w = Wave::default();
        let (d, tol, name) = edge_distance(&w, Vector2::new(0.5, -2.5)).unwrap();
        assert_eq!(name, 'v');
        assert!((d - 0.5).abs() < 1e-15 && (tol - 6e-6).abs() < 1e-18);
    }
}
