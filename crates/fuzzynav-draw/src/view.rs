//! The world → pixel mapping of the scene ([`View`]), and fitting a view to
//! a scenario.

use fuzzynav::Scenario;

/// The world → pixel mapping: the world point (cx, cy) at the middle of a
/// `width` × `height` surface, `scale` pixels per metre, y up.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct View {
    /// World x at the middle.
    pub cx: f64,
    /// World y at the middle.
    pub cy: f64,
    /// Pixels per metre.
    pub scale: f64,
    /// Surface width, CSS pixels.
    pub width: f64,
    /// Surface height, CSS pixels.
    pub height: f64,
}

impl View {
    /// Pixel position of a world point.
    pub fn to_px(&self, x: f64, y: f64) -> (f64, f64) {
        (
            self.width / 2.0 + (x - self.cx) * self.scale,
            self.height / 2.0 - (y - self.cy) * self.scale,
        )
    }

    /// World position of a pixel.
    pub fn to_world(&self, sx: f64, sy: f64) -> (f64, f64) {
        (
            self.cx + (sx - self.width / 2.0) / self.scale,
            self.cy - (sy - self.height / 2.0) / self.scale,
        )
    }

    /// The view that fits the start, the goal, the obstacles at t = 0 and
    /// the given points into a `width` × `height` surface, leaving `top`
    /// pixels free above (a legend or a title), 36 left and 30 below (the
    /// tick labels) and 16 right.
    pub fn fit(s: &Scenario, points: &[(f64, f64)], width: f64, height: f64, top: f64) -> View {
        let mut x0 = s.start.x.min(s.goal.x);
        let mut x1 = s.start.x.max(s.goal.x);
        let mut y0 = s.start.y.min(s.goal.y);
        let mut y1 = s.start.y.max(s.goal.y);
        for o in &s.obstacles {
            x0 = x0.min(o.x - o.radius);
            x1 = x1.max(o.x + o.radius);
            y0 = y0.min(o.y - o.radius);
            y1 = y1.max(o.y + o.radius);
        }
        for &(x, y) in points {
            x0 = x0.min(x);
            x1 = x1.max(x);
            y0 = y0.min(y);
            y1 = y1.max(y);
        }
        let pad = 1.0 + 0.06 * (x1 - x0).max(y1 - y0);
        x0 -= pad;
        x1 += pad;
        y0 -= pad;
        y1 += pad;
        let (left, right, bottom) = (36.0, 16.0, 30.0);
        let aw = (width - left - right).max(50.0);
        let ah = (height - top - bottom).max(50.0);
        let scale = (aw / (x1 - x0)).min(ah / (y1 - y0)).clamp(0.5, 2000.0);
        View {
            cx: (x0 + x1) / 2.0 - (left - right) / 2.0 / scale,
            cy: (y0 + y1) / 2.0 + (top - bottom) / 2.0 / scale,
            scale,
            width,
            height,
        }
    }
}
