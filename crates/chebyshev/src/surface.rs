//! A constant-voltage force surface `F(x, ẋ)` woven from scattered test samples: linear
//! interpolation on a Delaunay triangulation (the `griddata(…, 'linear')` equivalent), with a
//! continuous extension outside the data's convex hull.

use mrdamp_core::{Error, Result};
use serde::{Deserialize, Serialize};
use spade::{DelaunayTriangulation, FloatTriangulation, HasPosition, Point2, Triangulation};

use crate::Range;

/// One sample of a test: displacement (m), velocity (m/s) and force (N).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct SurfacePoint {
    /// Displacement `x` (m).
    pub x: f64,
    /// Velocity `ẋ` (m/s).
    pub xdot: f64,
    /// Force (N).
    pub force: f64,
}

/// Grid of the near-duplicate test (normalised units): 1e-9 of the half-range.
const DEDUP: f64 = 1e-9;

#[derive(Clone, Copy, Debug)]
struct Vertex {
    p: Point2<f64>,
    force: f64,
}

impl HasPosition for Vertex {
    type Scalar = f64;
    fn position(&self) -> Point2<f64> {
        self.p
    }
}

/// A force surface over the `(x, ẋ)` plane.
///
/// The triangulation is built in the coordinates normalised by eq 4.11 with the given ranges,
/// so that its shape does not depend on the units (m against m/s). Inside the convex hull of
/// the samples the surface is the piecewise-linear (barycentric) interpolant of the sample
/// forces; outside it, [`Surface::value`] takes the value at the nearest point of the hull
/// boundary (linear along the boundary edge), a continuous extension.
#[derive(Debug)]
pub struct Surface {
    tri: DelaunayTriangulation<Vertex>,
    x_range: Range,
    v_range: Range,
    hull: Vec<(Point2<f64>, f64, Point2<f64>, f64)>,
}

impl Surface {
    /// Triangulates `points`; a sample within 1e-9 (normalised units, i.e. 1e-9 of the
    /// half-range) of an earlier sample's position is dropped, keeping the first.
    ///
    /// # Errors
    /// When a sample is not finite, or the samples span no triangle (fewer than three, or all
    /// on one line).
    pub fn new(points: &[SurfacePoint], x_range: Range, v_range: Range) -> Result<Self> {
        x_range.validate("displacement")?;
        v_range.validate("velocity")?;
        if let Some(i) =
            points.iter().position(|p| !(p.x.is_finite() && p.xdot.is_finite() && p.force.is_finite()))
        {
            let p = points[i];
            return Err(Error::invalid(
                format!("points[{i}]"),
                format!("{p:?}"),
                "x, v and force must be finite",
            ));
        }
        // Samples closer than DEDUP (normalised units) to an earlier one are dropped: repeated
        // periods of a periodic test land on the same positions up to round-off, and such
        // near-coincident points only slow the exact predicates down.
        let mut seen = std::collections::HashSet::with_capacity(points.len());
        let verts: Vec<Vertex> = points
            .iter()
            .map(|p| Vertex {
                p: Point2::new(x_range.normalise(p.x), v_range.normalise(p.xdot)),
                force: p.force,
            })
            .filter(|v| seen.insert(((v.p.x / DEDUP).round() as i64, (v.p.y / DEDUP).round() as i64)))
            .collect();
        let tri = DelaunayTriangulation::<Vertex>::bulk_load_stable(verts)
            .map_err(|e| Error::data("surface", format!("triangulation failed: {e:?}")))?;
        if tri.num_inner_faces() == 0 {
            return Err(Error::invalid(
                "points",
                points.len(),
                "must hold at least three samples not all on one line (a surface needs a triangle)",
            ));
        }
        let hull = tri
            .convex_hull()
            .map(|e| {
                let [a, b] = e.vertices();
                (a.position(), a.data().force, b.position(), b.data().force)
            })
            .collect();
        Ok(Self { tri, x_range, v_range, hull })
    }

    /// Number of distinct sample positions in the triangulation.
    pub fn len(&self) -> usize {
        self.tri.num_vertices()
    }

    /// Always false for a constructed surface.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The linear interpolant at `(x, ẋ)` (m, m/s), `None` outside the convex hull (as
    /// MATLAB's `griddata` returns `NaN` there).
    pub fn interpolate(&self, x: f64, v: f64) -> Option<f64> {
        let p = Point2::new(self.x_range.normalise(x), self.v_range.normalise(v));
        if !(p.x.is_finite() && p.y.is_finite()) {
            return None;
        }
        self.tri.barycentric().interpolate(|h| h.data().force, p)
    }

    /// The surface at `(x, ẋ)` (m, m/s): [`Surface::interpolate`] inside the hull, the
    /// nearest-boundary value outside it (see the type's documentation). `NaN` for a
    /// non-finite input.
    pub fn value(&self, x: f64, v: f64) -> f64 {
        if let Some(f) = self.interpolate(x, v) {
            return f;
        }
        let p = Point2::new(self.x_range.normalise(x), self.v_range.normalise(v));
        if !(p.x.is_finite() && p.y.is_finite()) {
            return f64::NAN;
        }
        let mut best = (f64::INFINITY, f64::NAN);
        for &(a, fa, b, fb) in &self.hull {
            let (dx, dy) = (b.x - a.x, b.y - a.y);
            let len2 = dx * dx + dy * dy;
            let s =
                if len2 > 0.0 { (((p.x - a.x) * dx + (p.y - a.y) * dy) / len2).clamp(0.0, 1.0) } else { 0.0 };
            let (qx, qy) = (a.x + s * dx, a.y + s * dy);
            let d2 = (p.x - qx).powi(2) + (p.y - qy).powi(2);
            if d2 < best.0 {
                best = (d2, fa + s * (fb - fa));
            }
        }
        best.1
    }

    /// True when `(x, ẋ)` lies inside (or on) the convex hull of the samples.
    pub fn contains(&self, x: f64, v: f64) -> bool {
        self.interpolate(x, v).is_some()
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    fn plane(x: f64, v: f64) -> f64 {
        100.0 + 3.0e4 * x - 2.0e3 * v
    }

    fn ranges() -> (Range, Range) {
        (Range { min: -0.01, max: 0.01 }, Range { min: -0.1, max: 0.1 })
    }

    #[test]
    fn reproduces_a_plane_exactly_inside_the_hull() {
        // Linear interpolation is exact for a linear function, on any triangulation.
        let (xr, vr) = ranges();
        let mut pts = Vec::new();
        for i in 0..200 {
            let t = i as f64 * 0.0314159;
            let (x, v) = (0.008 * t.sin(), 0.09 * t.cos() * (0.5 + 0.5 * (3.0 * t).sin()));
            pts.push(SurfacePoint { x, xdot: v, force: plane(x, v) });
        }
        let s = Surface::new(&pts, xr, vr).unwrap();
        for &(x, v) in &[(0.0, 0.0), (0.003, -0.02), (-0.005, 0.01)] {
            let f = s.interpolate(x, v).unwrap();
            assert!((f - plane(x, v)).abs() < 1e-9, "{f}");
        }
        assert!(s.interpolate(0.0099, 0.099).is_none());
    }

    #[test]
    fn extension_outside_the_hull_is_the_nearest_boundary_value() {
        let (xr, vr) = ranges();
        let sq = [(-0.005, -0.05, 1.0), (0.005, -0.05, 2.0), (0.005, 0.05, 3.0), (-0.005, 0.05, 4.0)];
        let pts: Vec<_> = sq.iter().map(|&(x, v, force)| SurfacePoint { x, xdot: v, force }).collect();
        let s = Surface::new(&pts, xr, vr).unwrap();
        // Straight out of the middle of the right edge (x = 0.005): midway between 2 and 3.
        assert!((s.value(0.009, 0.0) - 2.5).abs() < 1e-12);
        // Beyond a corner: the corner's value.
        assert!((s.value(0.009, 0.09) - 3.0).abs() < 1e-12);
        assert!(s.value(f64::NAN, 0.0).is_nan());
    }

    #[test]
    fn rejects_degenerate_input() {
        let (xr, vr) = ranges();
        let line: Vec<_> =
            (0..5).map(|i| SurfacePoint { x: 0.001 * i as f64, xdot: 0.0, force: 1.0 }).collect();
        assert!(Surface::new(&line, xr, vr).is_err());
        let bad = [SurfacePoint { x: f64::NAN, xdot: 0.0, force: 0.0 }; 3];
        assert!(Surface::new(&bad, xr, vr).is_err());
    }
}
