//! Lines in normalised Plücker coordinates `(l, lbar)`, `|l| = 1`, `lbar = x × l`
//! (paper Sect. 3.2).

use nalgebra::Vector3;

/// An oriented line.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Line {
    /// Unit direction `l`.
    pub dir: Vector3<f64>,
    /// Moment `lbar = x × l` about the origin, for any point `x` on the line.
    pub moment: Vector3<f64>,
}

impl Line {
    /// The line through `point` with unit direction `dir`.
    pub fn through(point: &Vector3<f64>, dir: &Vector3<f64>) -> Line {
        Line {
            dir: *dir,
            moment: point.cross(dir),
        }
    }

    /// The point of the line closest to the origin, `l × lbar`.
    pub fn closest_to_origin(&self) -> Vector3<f64> {
        self.dir.cross(&self.moment)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn moment_is_independent_of_the_point() {
        let d = Vector3::new(1.0, 2.0, 2.0) / 3.0;
        let p = Vector3::new(0.5, -1.0, 2.0);
        let a = Line::through(&p, &d);
        let b = Line::through(&(p + 2.5 * d), &d);
        assert!((a.moment - b.moment).norm() < 1e-14);
        assert!(a.dir.dot(&a.moment).abs() < 1e-14);
        let c = a.closest_to_origin();
        assert!(c.dot(&d).abs() < 1e-14);
        assert!((c - p).cross(&d).norm() < 1e-14);
    }
}
