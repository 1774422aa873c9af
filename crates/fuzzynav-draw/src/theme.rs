//! The palette (the same as the page's web/js/shared/theme.js) and each
//! controller's colour and dash pattern.

use crate::surface::Color;
use fuzzynav::{ControllerEntry, ControllerKind};

/// Text.
pub const INK: Color = Color::hex(0x1b2330);
/// Tick labels and secondary text.
pub const INK_MUTED: Color = Color::hex(0x566173);
/// The scene's background.
pub const SCENE_BG: Color = Color::hex(0xfbfcfd);
/// A plot's background.
pub const PLOT_BG: Color = Color::hex(0xffffff);
/// Minor grid lines.
pub const GRID_MINOR: Color = Color::hex(0xeef1f5);
/// Major grid lines.
pub const GRID_MAJOR: Color = Color::hex(0xdce2ea);
/// Axes and frames.
pub const GRID_AXIS: Color = Color::hex(0xaeb8c6);
/// The goal.
pub const GOAL: Color = Color::hex(0x138a4a);
/// The goal's disc.
pub const GOAL_FILL: Color = Color::hex(0x138a4a).alpha(0.12);
/// The start.
pub const START: Color = Color::hex(0x3d4a5c);
/// A static obstacle.
pub const OBSTACLE_FILL: Color = Color::hex(0xb7c0cc);
/// A moving obstacle.
pub const OBSTACLE_MOVING_FILL: Color = Color::hex(0xc9bfdc);
/// Obstacle outlines, and their lines on the x(t), y(t) plots.
pub const OBSTACLE_STROKE: Color = Color::hex(0x4d5869);
/// Obstacle numbers.
pub const OBSTACLE_LABEL: Color = Color::hex(0x2d3644);
/// The band of many obstacles on the x(t), y(t) plots.
pub const OBSTACLE_BAND: Color = Color::hex(0x4d5869).alpha(0.14);
/// Inflated radii.
pub const INFLATED: Color = Color::hex(0x8793a3);
/// Velocity arrows.
pub const VELOCITY: Color = Color::hex(0xa0520a);
/// Obstacles the planner does not see.
pub const UNSEEN: Color = Color::hex(0xc2185b);
/// The sensing disc.
pub const DISC: Color = Color::hex(0xc98a00);
/// The sensing disc's label.
pub const DISC_INK: Color = Color::hex(0x8a5f00);
/// The sensing disc's fill.
pub const DISC_FILL: Color = Color::rgb_alpha(230, 159, 0, 0.08);
/// The heading ray.
pub const HEADING: Color = Color::hex(0x5b6677);
/// The edges θ_T.
pub const EDGE: Color = Color::hex(0xc62828);
/// The edges' labels.
pub const EDGE_INK: Color = Color::hex(0xa31f1f);
/// Blocked intervals.
pub const BLOCKED_FILL: Color = Color::hex(0xc62828).alpha(0.16);
/// The chosen gap's ray.
pub const GAP: Color = Color::hex(0x2e8b3a);
/// The chosen gap's label.
pub const GAP_INK: Color = Color::hex(0x1f6b2a);
/// The chosen gap.
pub const GAP_FILL: Color = Color::hex(0x2e8b3a).alpha(0.20);
/// The new direction γ.
pub const GAMMA: Color = Color::hex(0x111827);
/// Tangent points.
pub const TANGENT: Color = Color::hex(0x8e24aa);
/// The selection.
pub const SELECT: Color = Color::hex(0x2456d6);
/// White.
pub const WHITE: Color = Color::hex(0xffffff);
/// The time cursor on the plots.
pub const CURSOR: Color = Color::hex(0x1b2330).alpha(0.35);

impl Color {
    /// A colour from its channels and opacity.
    pub const fn rgb_alpha(r: u8, g: u8, b: u8, a: f64) -> Color {
        Color { r, g, b, a }
    }
}

/// A controller's colour (Okabe–Ito, distinguishable with the common
/// colour-vision deficiencies).
pub fn controller_color(kind: ControllerKind) -> Color {
    match kind {
        ControllerKind::Fuzzy => Color::hex(0x0072b2),
        ControllerKind::Sign => Color::hex(0xd55e00),
        ControllerKind::Saturation => Color::hex(0x7b4fa6),
    }
}

/// A controller's dash pattern (CSS pixels, on/off), the same in the scene,
/// the plots and the legends, so the lines stay apart in greyscale print
/// and where two controllers' lines coincide.
pub fn controller_dash(kind: ControllerKind) -> &'static [f64] {
    match kind {
        ControllerKind::Fuzzy => &[],
        ControllerKind::Sign => &[7.0, 3.0],
        ControllerKind::Saturation => &[2.0, 2.0, 7.0, 2.0],
    }
}

/// The colours and dashes a document's controllers are drawn with, one pair
/// per entry (spec §12, §15): the first three slots are today's `fuzzy`,
/// `sign` and `saturation`, the rest Okabe–Ito's other hues, each with its
/// own dash, so that eight robots stay apart in colour and in greyscale.
const SLOTS: [(Color, &[f64]); 8] = [
    (Color::hex(0x0072b2), &[]),
    (Color::hex(0xd55e00), &[7.0, 3.0]),
    (Color::hex(0x7b4fa6), &[2.0, 2.0, 7.0, 2.0]),
    (Color::hex(0x009e73), &[1.5, 2.5]),
    (Color::hex(0xcc79a7), &[10.0, 3.0, 2.0, 3.0]),
    (Color::hex(0x56b4e9), &[4.0, 4.0]),
    (Color::hex(0xe69f00), &[12.0, 4.0]),
    (Color::hex(0x4d4d4d), &[2.0, 4.0, 2.0, 8.0]),
];

/// One robot's colour and dash pattern.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RobotStyle {
    /// Its colour.
    pub color: Color,
    /// Its dash pattern (CSS pixels, on/off; empty: solid).
    pub dash: &'static [f64],
}

/// The style of every entry of `controllers`, in order, each its own: an
/// entry named after a kind (`"fuzzy"`, `"sign"`, `"saturation"` — every
/// entry of a version-1 or -2 document) keeps that kind's colour and dash,
/// so existing figures keep their bytes; the others take the free slots in
/// list order. Up to eight entries (the document limit) never share one;
/// beyond that the slots repeat.
pub fn controller_styles(controllers: &[ControllerEntry]) -> Vec<RobotStyle> {
    let kind_slot = |e: &ControllerEntry| {
        ControllerKind::ALL
            .iter()
            .position(|k| k.name() == e.name())
    };
    let mut used = [false; SLOTS.len()];
    for e in controllers {
        if let Some(j) = kind_slot(e) {
            used[j] = true;
        }
    }
    let mut next = 0;
    controllers
        .iter()
        .enumerate()
        .map(|(i, e)| {
            let j = kind_slot(e).unwrap_or_else(|| {
                while next < SLOTS.len() && used[next] {
                    next += 1;
                }
                if next < SLOTS.len() {
                    used[next] = true;
                    next
                } else {
                    i % SLOTS.len()
                }
            });
            RobotStyle {
                color: SLOTS[j].0,
                dash: SLOTS[j].1,
            }
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use fuzzynav::NamedController;

    fn named(name: &str, kind: ControllerKind) -> ControllerEntry {
        ControllerEntry::Named(NamedController {
            name: name.into(),
            kind,
            fuzzy: None,
            boundary: None,
            fll: None,
        })
    }

    #[test]
    fn todays_names_keep_todays_styles_in_any_order() {
        use ControllerKind::*;
        let today = |k: ControllerKind| match k {
            Fuzzy => (Color::hex(0x0072b2), &[][..]),
            Sign => (Color::hex(0xd55e00), &[7.0, 3.0][..]),
            Saturation => (Color::hex(0x7b4fa6), &[2.0, 2.0, 7.0, 2.0][..]),
        };
        for list in [
            vec![Fuzzy, Sign, Saturation],
            vec![Sign],
            vec![Saturation, Fuzzy],
        ] {
            let entries: Vec<ControllerEntry> = list.iter().map(|&k| k.into()).collect();
            for (k, st) in list.iter().zip(controller_styles(&entries)) {
                assert_eq!((st.color, st.dash), today(*k), "{k} in {list:?}");
                assert_eq!((controller_color(*k), controller_dash(*k)), today(*k));
            }
        }
    }

    #[test]
    fn eight_entries_get_eight_styles() {
        let mut entries: Vec<ControllerEntry> = vec![ControllerKind::Sign.into()];
        for i in 0..7 {
            entries.push(named(&format!("f{i}"), ControllerKind::Fuzzy));
        }
        let styles = controller_styles(&entries);
        // sign keeps its own; the others fill the remaining slots in order,
        // fuzzy's first.
        assert_eq!(styles[0].color, controller_color(ControllerKind::Sign));
        assert_eq!(styles[1].color, controller_color(ControllerKind::Fuzzy));
        assert_eq!(
            styles[2].color,
            controller_color(ControllerKind::Saturation)
        );
        for i in 0..8 {
            for j in 0..i {
                assert_ne!(styles[i].color, styles[j].color, "{i} vs {j}");
                assert_ne!(styles[i].dash, styles[j].dash, "{i} vs {j}");
            }
        }
        // A named entry called after a kind takes that kind's style.
        let renamed = [
            named("wide", ControllerKind::Fuzzy),
            named("fuzzy", ControllerKind::Fuzzy),
        ];
        let s = controller_styles(&renamed);
        assert_eq!(s[1].color, controller_color(ControllerKind::Fuzzy));
        assert_eq!(s[0].color, controller_color(ControllerKind::Sign));
    }
}
