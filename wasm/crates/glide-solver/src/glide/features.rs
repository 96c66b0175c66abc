//! The default feature points of a moving surface: the six inertia points of an area-weighted
//! sampling of the surface (paper Sect. 4.4), so fairness is measured on the whole surface.

use crate::motion::FeatureSet;
use crate::surface::{ParamRange, Surface};
use nalgebra::Point3;

/// Samples per parameter direction of the area-weighted sampling.
pub const SURFACE_SAMPLES: usize = 32;

/// Six weighted points with the mass, barycentre and central inertia of the surface area.
pub fn surface_features<S: Surface + ?Sized>(surface: &S) -> FeatureSet {
    let d = surface.domain();
    let span = |r: ParamRange| match r {
        ParamRange::Bounded { min, max, .. } => (min, max),
        ParamRange::Periodic { start, period } => (start, start + period),
    };
    let (u0, u1) = span(d.u);
    let (v0, v1) = span(d.v);
    let n = SURFACE_SAMPLES;
    let (du, dv) = ((u1 - u0) / n as f64, (v1 - v0) / n as f64);
    // Midpoint rule: never evaluates a pole. First order over the grid, where a surface shares
    // work between grid points.
    let us: Vec<_> = (0..n).map(|i| u0 + (i as f64 + 0.5) * du).collect();
    let vs: Vec<_> = (0..n).map(|j| v0 + (j as f64 + 0.5) * dv).collect();
    let grid = surface.tangents_on_grid(&us, &vs);
    let points = grid.iter().map(|t| Point3::from(t.p)).collect();
    let weights = grid
        .iter()
        .map(|t| t.su.cross(&t.sv).norm() * du * dv)
        .collect();
    FeatureSet { points, weights }.inertia_points()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::surface::Torus;

    #[test]
    fn torus_features_have_its_area_and_symmetry() {
        let t = Torus::preset_cutter();
        let f = surface_features(&t);
        let area = 4.0 * std::f64::consts::PI.powi(2) * t.big_r * t.r;
        assert!((f.mass() - area).abs() < 1e-9 * area);
        assert!(f.barycentre().coords.norm() < 1e-12);
        // Axially symmetric: the two in-plane principal moments agree.
        let m = f.central_moment();
        assert!((m[(0, 0)] - m[(1, 1)]).abs() < 1e-9 && m[(2, 2)] < m[(0, 0)]);
        assert_eq!(f.len(), 6);
    }
}
