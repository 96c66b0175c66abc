//! A triangle mesh of a surface over its domain, for drawing (positions, normals, uv, indices).

use super::{Domain, ParamRange, Surface};
use nalgebra::Vector2;

/// An indexed triangle mesh in flat arrays (three.js `BufferGeometry` layout).
#[derive(Clone, Debug, Default, PartialEq, serde::Serialize)]
pub struct Mesh {
    pub positions: Vec<f32>,
    pub normals: Vec<f32>,
    pub uvs: Vec<f32>,
    pub indices: Vec<u32>,
}

/// Inset from a singular domain edge (a pole) so that every vertex has a normal.
const POLE_INSET: f64 = 1e-4;

fn range(r: ParamRange) -> (f64, f64) {
    match r {
        ParamRange::Bounded {
            min,
            max,
            open: false,
        } => (min, max),
        ParamRange::Bounded {
            min,
            max,
            open: true,
        } => (min + POLE_INSET, max - POLE_INSET),
        ParamRange::Periodic { start, period } => (start, start + period),
    }
}

/// Tessellates `surface` with an `nu` x `nv` grid of quads over its canonical domain
/// (each at least 1). Seams get duplicated vertices so that `uv` stays continuous.
pub fn tessellate<S: Surface + ?Sized>(surface: &S, nu: usize, nv: usize) -> Mesh {
    let (nu, nv) = (nu.max(1), nv.max(1));
    let d: Domain = surface.domain();
    let (u0, u1) = range(d.u);
    let (v0, v1) = range(d.v);
    let mut mesh = Mesh::default();
    for i in 0..=nu {
        for j in 0..=nv {
            let uv = Vector2::new(
                u0 + (u1 - u0) * i as f64 / nu as f64,
                v0 + (v1 - v0) * j as f64 / nv as f64,
            );
            let jet = surface.jet(uv);
            let n = jet.normal().unwrap_or_else(|| {
                // Singular point of a closed range: take the normal a little inside.
                let inner = Vector2::new(uv.x + POLE_INSET, uv.y * (1.0 - POLE_INSET));
                surface.jet(inner).normal().unwrap_or_default()
            });
            mesh.positions.extend(jet.p.iter().map(|&x| x as f32));
            mesh.normals.extend(n.iter().map(|&x| x as f32));
            mesh.uvs.extend([uv.x as f32, uv.y as f32]);
        }
    }
    let stride = (nv + 1) as u32;
    for i in 0..nu as u32 {
        for j in 0..nv as u32 {
            let a = i * stride + j;
            let b = a + stride;
            mesh.indices.extend([a, b, a + 1, a + 1, b, b + 1]);
        }
    }
    mesh
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::surface::{Ellipsoid, Wave};
    use nalgebra::Vector3;

    #[test]
    fn counts_and_index_range() {
        let m = tessellate(&Wave::default(), 8, 5);
        assert_eq!(m.positions.len(), 9 * 6 * 3);
        assert_eq!(m.uvs.len(), 9 * 6 * 2);
        assert_eq!(m.indices.len(), 8 * 5 * 6);
        assert!(m.indices.iter().all(|&i| (i as usize) < 9 * 6));
    }

    #[test]
    fn triangles_wind_with_the_normal() {
        let e = Ellipsoid::default();
        let m = tessellate(&e, 16, 8);
        let p = |i: u32| {
            let i = i as usize * 3;
            Vector3::new(m.positions[i], m.positions[i + 1], m.positions[i + 2]).cast::<f64>()
        };
        for t in m.indices.chunks(3) {
            let face = (p(t[1]) - p(t[0])).cross(&(p(t[2]) - p(t[0])));
            let i = t[0] as usize * 3;
            let n = Vector3::new(m.normals[i], m.normals[i + 1], m.normals[i + 2]).cast::<f64>();
            if face.norm() > 1e-9 {
                assert!(face.dot(&n) > 0.0);
            }
            assert!((n.norm() - 1.0).abs() < 1e-5);
        }
    }
}
