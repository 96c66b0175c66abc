//! The checks of a gliding motion's final level as `stats.problems` runs (scene format,
//! Extensions; `cam.md`): local `gouging`, and for a cutter `non_cutting_contact` and the
//! whole-tool `collision`.

use super::collision::collision;
use super::tool::{Tool, CUTTING_REGION_SLACK};
use crate::glide::Gliding;
use crate::scene::{
    cutter_radii, problem_list as runs, Problem, ProblemKind, SurfaceSpec, ToolSpec,
};
use crate::surface::Surface;

/// The problems of `motion`, the final level of a gliding motion of `moving` on `fixed`, with
/// the relative curvatures of its poses (`glide::relative_curvatures`).
/// `non_cutting_contact` is checked for the `cutter` preset or a scene with a tool block,
/// `collision` only with a tool block.
pub fn problems<F: Surface + ?Sized>(
    fixed: &F,
    moving: &SurfaceSpec,
    tool: Option<ToolSpec>,
    motion: &Gliding,
    curvatures: &[Option<(f64, f64)>],
    closed: bool,
) -> Vec<Problem> {
    let mv = &moving.surface;
    let gouging: Vec<_> = curvatures
        .iter()
        .map(|k| k.and_then(|(lowest, tol)| (lowest < -tol).then_some(lowest)))
        .collect();
    let mut out = runs(ProblemKind::Gouging, &gouging, closed, true, |at, k| {
        format!(
            "local gouging: the moving surface is less curved than the fixed surface and cuts into it beside the contact (relative normal curvature {k:.6} at pose {at})"
        )
    });
    let Some((big_r, r)) = cutter_radii(moving) else {
        return out;
    };
    if moving.preset == "cutter" || tool.is_some() {
        let off: Vec<_> = motion
            .contacts
            .iter()
            .map(|c| {
                let a = Tool::outside_cutting_region(c.moving_uv.y);
                (a > CUTTING_REGION_SLACK).then_some(a)
            })
            .collect();
        out.extend(runs(ProblemKind::NonCuttingContact, &off, closed, false, |at, a| {
            format!(
                "the contact leaves the cutting region (the corner radius, v' in [-pi/2, 0]) by {a:.6} rad at pose {at}: that side of the tool does not cut"
            )
        }));
    }
    if let Some(spec) = tool {
        let tool = Tool::new(big_r, r, Some(spec));
        let hits: Vec<_> = motion
            .poses
            .iter()
            .zip(&motion.contacts)
            .map(|(p, c)| collision(fixed, &tool, p, c, &mv.point(c.moving_uv)))
            .collect();
        let depth: Vec<_> = hits.iter().map(|h| h.map(|h| h.depth)).collect();
        out.extend(runs(
            ProblemKind::Collision,
            &depth,
            closed,
            false,
            |at, d| {
                let part = hits[at].map_or("body", |h| h.part);
                format!(
                    "collision: the tool's {part} lies {d:.6} below the fixed surface at pose {at}"
                )
            },
        ));
    }
    out
}
