//! The renderer's SVG output, natively: golden files of the figures of two
//! presets (every kind), and the properties figures must have whatever the
//! golden files say: a title, axis titles with units, a legend, each
//! controller's own colour and dash, numbered obstacles, and a case badge
//! clear of the scale bar.
//!
//! `UPDATE_GOLDEN=1 cargo test -p fuzzynav-draw --test golden` rewrites the
//! golden files (look at them before committing).

use fuzzynav::scenario::preset;
use fuzzynav::{ControllerKind, Obstacle, Scenario};
use fuzzynav_draw::figure::{figure_svg, FigureKind, FigureOptions};
use fuzzynav_draw::plot::dash_in_time;
use fuzzynav_draw::surface::Seg;
use fuzzynav_draw::theme::{controller_color, controller_dash};
use std::path::PathBuf;

fn golden_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/golden")
}

fn svg(s: &Scenario, kind: FigureKind, w: u32, h: u32, t: Option<f64>) -> String {
    figure_svg(
        s,
        kind,
        &FigureOptions {
            width: w,
            height: h,
            t,
        },
    )
    .expect("figure")
}

#[test]
fn figures_match_their_golden_files() {
    let update = std::env::var_os("UPDATE_GOLDEN").is_some();
    let mut stale = Vec::new();
    for name in ["paper-static", "paper-dynamic"] {
        let s = preset(name).unwrap();
        for kind in FigureKind::ALL {
            let (w, h) = kind.default_size();
            let t = if kind == FigureKind::Scene {
                Some(20.0)
            } else {
                None
            };
            let got = svg(&s, kind, w, h, t);
            let path = golden_dir().join(format!("{name}-{}.svg", kind.name()));
            if update {
                std::fs::write(&path, &got).unwrap();
                continue;
            }
            let want = std::fs::read_to_string(&path)
                .unwrap_or_else(|e| panic!("{}: {e} (UPDATE_GOLDEN=1 writes it)", path.display()));
            if want != got {
                stale.push(path.display().to_string());
            }
        }
    }
    assert!(
        stale.is_empty(),
        "figures differ from: {stale:?} (UPDATE_GOLDEN=1 rewrites them)"
    );
}

#[test]
fn the_same_figure_is_the_same_bytes() {
    let s = preset("paper-dynamic").unwrap();
    let a = svg(&s, FigureKind::Scene, 500, 400, Some(12.3));
    let b = svg(&s, FigureKind::Scene, 500, 400, Some(12.3));
    assert_eq!(a, b);
}

fn dash_attr(d: &[f64]) -> String {
    if d.is_empty() {
        String::new()
    } else {
        let v: Vec<String> = d.iter().map(|x| format!("{x}")).collect();
        format!(" stroke-dasharray=\"{}\"", v.join(" "))
    }
}

#[test]
fn every_trail_has_its_controllers_colour_and_dash() {
    let s = preset("paper-dynamic").unwrap();
    let out = svg(&s, FigureKind::Scene, 720, 540, None);
    for c in ControllerKind::ALL {
        let color = controller_color(c).css_rgb();
        // The trail: a round-joined path in the controller's colour at
        // opacity 0.85, with its own dash (fuzzy solid).
        let found = out.lines().any(|l| {
            l.contains(&format!("stroke=\"{color}\" stroke-opacity=\"0.85\""))
                && l.contains("stroke-linejoin=\"round\"")
                && (if controller_dash(c).is_empty() {
                    !l.contains("stroke-dasharray")
                } else {
                    l.contains(&dash_attr(controller_dash(c)))
                })
        });
        assert!(found, "no {} trail with its dash", c.name());
    }
    // Where sign's and saturation's trails coincide, the one drawn below is
    // wider, so it shows around the one on top.
    let width = |c: ControllerKind| -> f64 {
        let color = controller_color(c).css_rgb();
        let l = out
            .lines()
            .find(|l| l.contains(&format!("stroke=\"{color}\" stroke-opacity=\"0.85\"")))
            .unwrap();
        let w = l.split("stroke-width=\"").nth(1).unwrap();
        w[..w.find('"').unwrap()].parse().unwrap()
    };
    assert!(width(ControllerKind::Saturation) > width(ControllerKind::Sign));
    assert!(width(ControllerKind::Sign) > width(ControllerKind::Fuzzy));
    // The legend shows the same dashes.
    for c in [ControllerKind::Sign, ControllerKind::Saturation] {
        assert!(out.contains(&format!("{} robot and trail", c.name())));
    }
}

#[test]
fn plots_have_a_title_axis_titles_and_a_legend() {
    let s = preset("paper-static").unwrap();
    for (kind, y) in [
        ("omega", "ω [rad/s]"),
        ("x", "x [m]"),
        ("y", "y [m]"),
        ("e", "e [rad]"),
    ] {
        let out = svg(&s, FigureKind::parse(kind).unwrap(), 720, 260, None);
        let label = match kind {
            "omega" => "ω(t)",
            "x" => "x(t)",
            "y" => "y(t)",
            _ => "e(t)",
        };
        assert!(
            out.contains(&format!(">paper-static · {label}</text>")),
            "{kind}: no title"
        );
        assert!(out.contains(&format!(">{y}</text>")), "{kind}: no y title");
        assert!(out.contains(">t [s]</text>"), "{kind}: no t title");
        for c in &s.controllers {
            assert!(
                out.contains(&format!(">{}</text>", c.name())),
                "{kind}: no legend row {}",
                c.name()
            );
        }
    }
    let out = svg(&s, FigureKind::Scene, 720, 540, None);
    assert!(out.contains(">paper-static · scene at t = "));
    assert!(out.contains(">x [m]</text>") && out.contains(">y [m]</text>"));
}

#[test]
fn a_chattering_line_is_dashed_in_time_not_along_its_zigzag() {
    // sign's ω chatters between ±ω_max at every step: dashed along the
    // path, its dashes fall at random heights and read as stripes. Dashed
    // along t, each "on" piece spans the same x interval whatever the line
    // does inside it.
    let pts: Vec<(f64, f64)> = (0..400)
        .map(|k| (k as f64 * 0.25, if k % 2 == 0 { 0.0 } else { 100.0 }))
        .collect();
    let dash = [7.0, 3.0];
    let p = dash_in_time(&pts, &dash, 0.0);
    let mut spans = Vec::new();
    let (mut lo, mut hi) = (f64::NAN, f64::NAN);
    for seg in &p.segs {
        match *seg {
            Seg::Move(x, _) => {
                if lo.is_finite() {
                    spans.push((lo, hi));
                }
                lo = x;
                hi = x;
            }
            Seg::Line(x, _) => hi = x,
            _ => {}
        }
    }
    spans.push((lo, hi));
    assert!(spans.len() >= 9, "{spans:?}");
    for (k, &(a, b)) in spans.iter().enumerate() {
        let start = k as f64 * 10.0;
        assert!((a - start).abs() < 1e-6, "span {k} starts at {a}");
        assert!(b <= start + 7.0 + 1e-6, "span {k} ends at {b}");
    }
}

fn small_obstacles() -> Scenario {
    let mut s = preset("paper-static").unwrap();
    s.obstacles = (0..12)
        .map(|i| Obstacle {
            x: -3.0 + (i % 4) as f64 * 2.0,
            y: 3.0 + (i / 4) as f64 * 2.5,
            radius: 0.15,
            heading: 0.0,
            speed: 0.0,
        })
        .collect();
    s
}

#[test]
fn small_obstacles_that_the_digit_keys_select_are_numbered() {
    let s = small_obstacles();
    let out = svg(&s, FigureKind::Scene, 720, 540, Some(0.0));
    for i in 0..10 {
        assert!(
            out.contains(&format!(">#{i}</text>")),
            "obstacle {i} has no number"
        );
    }
}

/// The boxes of the texts whose content satisfies `pick`, as (x0, y0, x1, y1)
/// from their x, y, anchor and font size.
fn text_boxes(svg: &str, pick: impl Fn(&str) -> bool) -> Vec<[f64; 4]> {
    let attr = |l: &str, name: &str| -> Option<f64> {
        let i = l.find(&format!(" {name}=\""))? + name.len() + 3;
        l[i..i + l[i..].find('"')?].parse().ok()
    };
    svg.lines()
        .filter(|l| l.starts_with("<text") && !l.contains("fill=\"none\""))
        .filter_map(|l| {
            let text = &l[l.find('>')? + 1..l.find("</text>")?];
            if !pick(text) {
                return None;
            }
            let (x, y, size) = (attr(l, "x")?, attr(l, "y")?, attr(l, "font-size")?);
            let bold = l.contains("font-weight");
            let w = fuzzynav_draw::surface::text_width(text, size, bold);
            let x0 = if l.contains("text-anchor=\"end\"") {
                x - w
            } else if l.contains("text-anchor=\"middle\"") {
                x - w / 2.0
            } else {
                x
            };
            Some([x0, y - 0.8 * size, x0 + w, y + 0.25 * size])
        })
        .collect()
}

#[test]
fn the_case_badge_keeps_off_the_scale_bar_on_a_phone_sized_scene() {
    // A phone's scene is about 390 px wide; the robot ends at the goal near
    // the bottom right, where the scale bar is.
    let mut s = preset("paper-static").unwrap();
    s.obstacles.clear();
    s.start.x = -4.0;
    s.start.y = 8.0;
    s.goal.x = 4.0;
    s.goal.y = 0.0;
    s.start.heading = -0.785;
    let out = svg(&s, FigureKind::Scene, 390, 300, None);
    let badge = text_boxes(&out, |t| t.starts_with("case "));
    let bar = text_boxes(&out, |t| {
        t.ends_with(" m") && t.chars().next().is_some_and(|c| c.is_ascii_digit())
    });
    assert_eq!(badge.len(), 1, "one case badge");
    assert_eq!(bar.len(), 1, "one scale bar label");
    let (a, b) = (badge[0], bar[0]);
    let overlap = a[0] < b[2] && b[0] < a[2] && a[1] < b[3] + 6.0 && b[1] < a[3];
    assert!(!overlap, "badge {a:?} overlaps the scale bar {b:?}");
}

#[test]
fn bad_options_are_refused_naming_the_field() {
    let s = preset("paper-static").unwrap();
    let e = figure_svg(
        &s,
        FigureKind::Scene,
        &FigureOptions {
            width: 10,
            height: 300,
            t: None,
        },
    )
    .unwrap_err();
    assert!(e.starts_with("width must be"), "{e}");
    let e = figure_svg(
        &s,
        FigureKind::Scene,
        &FigureOptions {
            width: 300,
            height: 99999,
            t: None,
        },
    )
    .unwrap_err();
    assert!(e.starts_with("height must be"), "{e}");
    let e = figure_svg(
        &s,
        FigureKind::Scene,
        &FigureOptions {
            width: 300,
            height: 300,
            t: Some(-1.0),
        },
    )
    .unwrap_err();
    assert!(e.starts_with("t must be"), "{e}");
    assert!(FigureKind::parse("bogus")
        .unwrap_err()
        .starts_with("kind must be"));
}

#[test]
fn many_obstacles_are_a_band_on_the_x_and_y_plots() {
    let mut s = preset("paper-static").unwrap();
    s.obstacles = (0..200)
        .map(|i| Obstacle {
            x: -20.0 + (i % 20) as f64 * 2.0,
            y: 20.0 + (i / 20) as f64 * 2.0,
            radius: 0.2,
            heading: 1.0,
            speed: 0.1,
        })
        .collect();
    s.t_max = 30.0;
    let out = svg(&s, FigureKind::parse("x").unwrap(), 720, 260, None);
    assert!(out.contains(">200 obstacles (range)</text>"));
    assert!(
        !out.contains("stroke-dasharray=\"2 3\""),
        "no line per obstacle"
    );
}
